# Every shader stage file directly under shaders/ is compiled; shared code lives in common/*.glsl.
file(GLOB RAMUS_SHADER_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
    ${CMAKE_CURRENT_SOURCE_DIR}/*.comp ${CMAKE_CURRENT_SOURCE_DIR}/*.geom)
ramus_add_shaders(TARGET ramus_shaders SOURCES ${RAMUS_SHADER_SOURCES})
add_library(ramus::shaders ALIAS ramus_shaders)
