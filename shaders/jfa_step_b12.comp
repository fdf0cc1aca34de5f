#version 460
// JFA step, 1x2 pixels per invocation (see common/jfa_step.glsl).
#extension GL_GOOGLE_include_directive : require
#define BX 1
#define BY 2
#include "common/jfa_step.glsl"
