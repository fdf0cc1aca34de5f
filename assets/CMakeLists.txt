# ramus::assets — small built-in data the project made, embedded in the binaries at build time
# (cmake/RamusEmbed.cmake): nothing is looked up on disk at run time. assets/README.md lists each
# file and the style that uses it. Depends on engine/core's image types only.
include(RamusEmbed)

ramus_embed_files(TARGET ramus_assets_data NAMESPACE ramus::assets ROOT ${CMAKE_CURRENT_SOURCE_DIR}
    FILES textures/brick.png)

ramus_module_library(ramus_assets ${CMAKE_CURRENT_SOURCE_DIR})
add_library(ramus::assets ALIAS ramus_assets)
target_link_libraries(ramus_assets PUBLIC ramus_common ramus_assets_data)
