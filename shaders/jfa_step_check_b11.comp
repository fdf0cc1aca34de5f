#version 460
// The last step of a verified cap, 1x1 pixels per invocation (see common/jfa_step.glsl).
#extension GL_GOOGLE_include_directive : require
#define BX 1
#define BY 1
#define RAMUS_JFA_CHECK_CAP
#include "common/jfa_step.glsl"
