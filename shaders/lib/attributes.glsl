// Vertex inputs at the locations of src/meso/render/bindings.h. Object space; the tangent's w is
// the MikkTSpace handedness (bitangent = w * cross(N, T)).
layout(location = MESO_ATTRIBUTE_POSITION) in vec3 aPosition;
layout(location = MESO_ATTRIBUTE_NORMAL) in vec3 aNormal;
layout(location = MESO_ATTRIBUTE_UV) in vec2 aUv;
layout(location = MESO_ATTRIBUTE_TANGENT) in vec4 aTangent;
