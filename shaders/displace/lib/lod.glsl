// Level of detail for the per-pixel methods: past a distance, the layer's height scale is faded
// to zero, which turns every march into plain bump mapping (the normal still comes from the
// height map). The fade is a smoothstep of the eye distance, continuous in the camera
// position, so a dolly changes the image gradually instead of popping at a threshold; a
// mip-level criterion would do the same with textureQueryLod in place of the distance.

#ifndef MESO_DISPLACE_LOD_GLSL
#define MESO_DISPLACE_LOD_GLSL

// 1 up to fadeStart, 0 from fadeEnd on; fadeEnd <= 0 turns the fade off.
float displacementLodFactor(float eyeDistance, float fadeStart, float fadeEnd) {
    if (fadeEnd <= 0.0) return 1.0;
    return 1.0 - smoothstep(fadeStart, fadeEnd, eyeDistance);
}

#endif
