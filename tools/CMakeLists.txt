# The `ramus` command line: the only code that links geometry and engine together.
# tools/app/ holds the command implementations (a library, so tests/tools can drive them).
file(GLOB_RECURSE RAMUS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
if(NOT RAMUS_BUILD_VIEWER)
    # The windowed viewer (GLFW, ImGui) is left out; `ramus view` then says it was not built.
    list(FILTER RAMUS_APP_SOURCES EXCLUDE REGEX "/app/viewer/")
endif()
add_library(ramus_app STATIC ${RAMUS_APP_SOURCES})
target_link_libraries(ramus_app PUBLIC ramus::frame ramus::geometry ramus::passes ramus::engine
    CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::STB Threads::Threads)
if(RAMUS_BUILD_VIEWER)
    target_link_libraries(ramus_app PUBLIC glfw)
    # Dear ImGui (Debian libimgui-dev: libimgui.a with the GLFW and Vulkan backends) for the viewer UI.
    pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
    target_link_libraries(ramus_app PUBLIC PkgConfig::IMGUI)
    target_compile_definitions(ramus_app PUBLIC RAMUS_HAVE_VIEWER=1)
endif()

add_executable(ramus main.cpp)
target_link_libraries(ramus PRIVATE ramus_app)
# The binary sits at build/ramus so the README's commands stay short.
set_target_properties(ramus PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
