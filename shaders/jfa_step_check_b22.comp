#version 460
// The last step of a verified cap, 2x2 pixels per invocation (see common/jfa_step.glsl).
#extension GL_GOOGLE_include_directive : require
#define BX 2
#define BY 2
#define RAMUS_JFA_CHECK_CAP
#include "common/jfa_step.glsl"
