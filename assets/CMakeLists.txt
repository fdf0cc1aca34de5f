# ramus::assets — small built-in data the project made (textures), embedded in the binaries.
# Depends on engine/core only (image types).

ramus_module_library(ramus_assets ${CMAKE_CURRENT_SOURCE_DIR})
add_library(ramus::assets ALIAS ramus_assets)
target_link_libraries(ramus_assets PUBLIC ramus_common)
