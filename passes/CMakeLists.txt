# ramus::passes — one <name>_pass.{h,cpp} per pass; depends on engine (and the embedded shaders)
# only, never on geometry/ and never on another pass.

ramus_module_library(ramus_passes ${CMAKE_CURRENT_SOURCE_DIR})
add_library(ramus::passes ALIAS ramus_passes)
target_link_libraries(ramus_passes PUBLIC ramus::engine ramus::shaders)
