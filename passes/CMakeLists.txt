# ramus::passes — one <name>_pass.{h,cpp} per pass; depends on engine (and the embedded shaders)
# only, never on geometry/ and never on another pass. passes/frame/ is its own library.

file(GLOB RAMUS_PASS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ramus_passes STATIC ${RAMUS_PASS_SOURCES})
add_library(ramus::passes ALIAS ramus_passes)
target_link_libraries(ramus_passes PUBLIC ramus::engine ramus::shaders)

add_subdirectory(frame)
