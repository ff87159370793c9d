// The displacement techniques' parameters, read from the renderer's TechniqueBlock (slots as
// src/meso/render/techniques/displacement.cpp declares them), and the frame's matrices.
// Object space throughout: the eye (frame.cameraObject) and the point light
// (frame.lightObject) are given in the mesh's own coordinates.

#ifndef MESO_DISPLACE_PARAMS_GLSL
#define MESO_DISPLACE_PARAMS_GLSL

#include "lib/common.glsl"

float displaceParam(int slot) { return technique.values[slot / 4][slot % 4]; }

// Step budgets are clamped here too, so no value can hang the GPU.
int minSteps() { return clamp(int(displaceParam(0)), 1, 1024); }
int maxSteps() { return clamp(int(displaceParam(1)), minSteps(), 1024); }
int binarySteps() { return clamp(int(displaceParam(2)), 0, 32); }
int shadowMode() { return int(displaceParam(3)); } // 0 none, 1 hard, 2 soft
int shadowSteps() { return clamp(int(displaceParam(4)), 1, 1024); }
float softness() { return displaceParam(5); }
float lodStart() { return displaceParam(6); }
float lodEnd() { return displaceParam(7); }
bool correctDepth() { return displaceParam(8) != 0.0; }
int maxIterations() { return clamp(int(displaceParam(9)), 1, 4096); }
bool useChecker() { return displaceParam(10) != 0.0; }
float baseHeight() { return displaceParam(11); }
float pixelsPerEdge() { return max(displaceParam(12), 0.5); }
// 0: shaded colour; 1: the hit (texel.xy / map size, layer depth), for the tests and benchmark.
int outputMode() { return int(displaceParam(13)); }

float heightScale() { return material.heightScale; }
mat4 modelViewProjection() { return frame.projection * frame.modelView; }
vec3 eyeObject() { return frame.cameraObject.xyz; }

#endif
