// The uniforms every displacement technique reads, one std140 block (mirrored by
// DisplaceUniforms in src/meso/render/techniques/displace_uniforms.h; keep the two in step).
// Object space throughout: the eye and the light are given in the mesh's own coordinates.
// Attribute locations: 0 position, 1 normal, 2 uv, 3 tangent (xyz, w handedness).

#ifndef MESO_DISPLACE_PARAMS_GLSL
#define MESO_DISPLACE_PARAMS_GLSL

#ifndef MESO_BINDING_DISPLACE_BLOCK
#define MESO_BINDING_DISPLACE_BLOCK 3
#endif

layout(std140, binding = MESO_BINDING_DISPLACE_BLOCK) uniform DisplaceBlock {
    mat4 uModelViewProjection;
    vec4 uEyeObject;         // xyz: eye position, object space
    vec4 uTowardLightObject; // xyz: unit direction towards a directional light
    vec4 uViewport;          // xy: size in pixels
    float uHeightScale;      // layer depth, mesh units
    float uBaseHeight;       // the height that lies on the mesh (1 per-pixel, 0 shells)
    float uMeshUnitsPerTexel;
    float uSoftness;         // the soft-shadow constant c
    int uMinSteps;
    int uMaxSteps;
    int uBinarySteps;
    int uShadowMode; // 0 none, 1 hard, 2 soft
    int uShadowSteps;
    int uCorrectDepth; // 1: write gl_FragDepth at the displaced point
    int uMaxIterations;
    int uUseChecker; // 1: procedural checker albedo, else uAlbedo
    float uLodStart; // eye distance where the fade to bump mapping begins, mesh units
    float uLodEnd;   // where it ends; <= 0 turns the fade off
    float uTessPixelsPerEdge; // target edge length of the tessellation, pixels
    float uPad0;
};

#endif
