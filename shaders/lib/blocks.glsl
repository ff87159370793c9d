// The uniform blocks, member for member as src/meso/render/bindings.h declares them (std140);
// The Bindings tests (src/meso/render/shader_test.cpp) check every offset against the C++ side.
layout(std140, binding = MESO_BLOCK_FRAME) uniform FrameBlock {
    mat4 model;            // object -> world
    mat4 view;             // world -> camera
    mat4 projection;       // camera -> clip
    mat4 modelView;        // object -> camera
    mat4 normalModel;      // inverse transpose of model
    mat4 normalModelView;  // inverse transpose of modelView
    vec4 cameraWorld;      // eye, world space
    vec4 lightWorld;       // point light, world space
    vec4 lightColor;       // linear RGB x intensity
    vec4 lightAttenuation; // 1 / (x + y d + z d^2)
    vec4 viewport;         // width, height, 1 / width, 1 / height
    vec4 cameraObject;     // eye, object space
    vec4 lightObject;      // point light, object space
} frame;

layout(std140, binding = MESO_BLOCK_MATERIAL) uniform MaterialBlock {
    vec4 albedo;       // linear RGB, multiplies the albedo map
    vec4 specular;     // linear RGB
    float ambient;     // share of albedo lit without the light
    float shininess;   // exponent; the gloss map multiplies it
    float heightScale; // bump strength: mesh units per height unit
    int specularModel; // MESO_SPECULAR_BLINN_PHONG or MESO_SPECULAR_PHONG
    ivec4 mapTopRowFirst; // per map slot: 1 where the texture's rows are the file's, top first
} material;

layout(std140, binding = MESO_BLOCK_TECHNIQUE) uniform TechniqueBlock {
    vec4 values[4]; // each technique's parameters (see its C++ file)
} technique;

// A technique parameter by its slot: MESO_PARAM_<NAME> (the technique's C++ table numbers its
// parameters; technique.h's parameterDefines puts one #define per parameter into each stage).
float techniqueParameter(int slot) { return technique.values[slot / 4][slot % 4]; }
