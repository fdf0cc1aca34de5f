# ramus::frame — the illustrative frame assembled from the passes, the frame renderer (frames in
# flight, headless or into a swapchain image), typed style settings and their one parameter
# table, feature markers. Links geometry (meshes, parameterization), passes, engine and the
# built-in assets; never tools/ or CLI11 (cmake/RamusModuleCheck.cmake checks it).

ramus_module_library(ramus_frame ${CMAKE_CURRENT_SOURCE_DIR})
add_library(ramus::frame ALIAS ramus_frame)
target_link_libraries(ramus_frame
    PUBLIC ramus::passes ramus::engine ramus::geometry ramus::assets nlohmann_json::nlohmann_json)
