// The displacement techniques' parameters, read from the renderer's TechniqueBlock at the slots
// src/meso/render/techniques/displacement.cpp's table gives them (MESO_PARAM_*), and the
// frame's matrices.
// Object space throughout: the eye (frame.cameraObject) and the point light
// (frame.lightObject) are given in the mesh's own coordinates.

#ifndef MESO_DISPLACE_PARAMS_GLSL
#define MESO_DISPLACE_PARAMS_GLSL

#include "lib/common.glsl"

// Step budgets are clamped here too, so no value can hang the GPU.
int minSteps() { return clamp(int(techniqueParameter(MESO_PARAM_MIN_STEPS)), 1, 1024); }
int maxSteps() { return clamp(int(techniqueParameter(MESO_PARAM_MAX_STEPS)), minSteps(), 1024); }
int binarySteps() { return clamp(int(techniqueParameter(MESO_PARAM_BINARY_STEPS)), 0, 32); }
int shadowMode() { return int(techniqueParameter(MESO_PARAM_SHADOWS)); } // 0 none, 1 hard, 2 soft
int shadowSteps() { return clamp(int(techniqueParameter(MESO_PARAM_SHADOW_STEPS)), 1, 1024); }
float softness() { return techniqueParameter(MESO_PARAM_SOFTNESS); }
float lodStart() { return techniqueParameter(MESO_PARAM_LOD_START); }
float lodEnd() { return techniqueParameter(MESO_PARAM_LOD_END); }
bool correctDepth() { return techniqueParameter(MESO_PARAM_CORRECT_DEPTH) != 0.0; }
int maxIterations() { return clamp(int(techniqueParameter(MESO_PARAM_MAX_ITERATIONS)), 1, 4096); }
bool useChecker() { return techniqueParameter(MESO_PARAM_CHECKER) != 0.0; }
float baseHeight() { return techniqueParameter(MESO_PARAM_BASE_HEIGHT); }
float pixelsPerEdge() { return max(techniqueParameter(MESO_PARAM_PIXELS_PER_EDGE), 0.5); }
// 0: shaded colour; 1: the hit (texel.xy / map size, layer depth), for the tests and benchmark.
int outputMode() { return int(techniqueParameter(MESO_PARAM_OUTPUT)); }

float heightScale() { return material.heightScale; }
mat4 modelViewProjection() { return frame.projection * frame.modelView; }
vec3 eyeObject() { return frame.cameraObject.xyz; }

#endif
