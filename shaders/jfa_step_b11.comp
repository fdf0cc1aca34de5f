#version 460
// JFA step, 1x1 pixels per invocation (see common/jfa_step.glsl).
#extension GL_GOOGLE_include_directive : require
#define BX 1
#define BY 1
#include "common/jfa_step.glsl"
