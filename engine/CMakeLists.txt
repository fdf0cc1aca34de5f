# ramus::engine — Vulkan context, memory, RAII resources, pipelines, render graph, timing.
# Never includes passes/ or geometry/.

ramus_module_library(ramus_engine ${CMAKE_CURRENT_SOURCE_DIR})
add_library(ramus::engine ALIAS ramus_engine)
target_link_libraries(ramus_engine PUBLIC ramus_common Vulkan::Vulkan glm::glm ramus::shaders
    PRIVATE PkgConfig::STB)
# Vulkan create-info structs are value-initialised as `VkX info{VK_STRUCTURE_TYPE_X}`.
target_compile_options(ramus_engine PRIVATE -Wno-missing-field-initializers)
