# ThreadSanitizer target (RAMUS_TSAN=ON; tools/tsan.sh builds and runs it): the viewer's
# background parameterization and re-rooting, built with everything it links under TSan.
add_executable(param_worker_tsan param_worker_tsan.cpp
    ${PROJECT_SOURCE_DIR}/tools/app/viewer/param_worker.cpp)
target_link_libraries(param_worker_tsan PRIVATE ramus::geometry Threads::Threads)
