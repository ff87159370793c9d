#include <meso/render/bindings.h>

#include <fmt/format.h>

namespace meso::render {

const std::vector<BlockLayout>& blockLayouts() {
#define MESO_MEMBER(type, member)                                                                  \
    BlockMember { #member, offsetof(type, member) }
    static const std::vector<BlockLayout> layouts = {
        {"FrameBlock",
         kBlockFrame,
         sizeof(FrameBlock),
         {MESO_MEMBER(FrameBlock, model), MESO_MEMBER(FrameBlock, view),
          MESO_MEMBER(FrameBlock, projection), MESO_MEMBER(FrameBlock, modelView),
          MESO_MEMBER(FrameBlock, normalModel), MESO_MEMBER(FrameBlock, normalModelView),
          MESO_MEMBER(FrameBlock, cameraWorld), MESO_MEMBER(FrameBlock, lightWorld),
          MESO_MEMBER(FrameBlock, lightColor), MESO_MEMBER(FrameBlock, lightAttenuation),
          MESO_MEMBER(FrameBlock, viewport), MESO_MEMBER(FrameBlock, cameraObject),
          MESO_MEMBER(FrameBlock, lightObject)}},
        {"MaterialBlock",
         kBlockMaterial,
         sizeof(MaterialBlock),
         {MESO_MEMBER(MaterialBlock, albedo), MESO_MEMBER(MaterialBlock, specular),
          MESO_MEMBER(MaterialBlock, ambient), MESO_MEMBER(MaterialBlock, shininess),
          MESO_MEMBER(MaterialBlock, heightScale), MESO_MEMBER(MaterialBlock, specularModel),
          MESO_MEMBER(MaterialBlock, mapTopRowFirst)}},
        {"TechniqueBlock",
         kBlockTechnique,
         sizeof(TechniqueBlock),
         {BlockMember{"values", offsetof(TechniqueBlock, values)}}},
    };
#undef MESO_MEMBER
    return layouts;
}

const std::vector<SamplerBinding>& samplerBindings() {
    static const std::vector<SamplerBinding> samplers = {
        {"uAlbedoMap", kTextureAlbedo},        {"uNormalMap", kTextureNormal},
        {"uHeightMap", kTextureHeight},        {"uGlossMap", kTextureGloss},
        {"uPresentLeft", kTexturePresentLeft}, {"uPresentRight", kTexturePresentRight},
        {"uMaxMip", kTextureMaxMip},           {"uLitTexture", kTextureLit},
        {"uFiltered0", kTextureFiltered0 + 0}, {"uFiltered1", kTextureFiltered0 + 1},
        {"uFiltered2", kTextureFiltered0 + 2}, {"uFiltered3", kTextureFiltered0 + 3}};
    return samplers;
}

const std::vector<AttributeBinding>& attributeBindings() {
    static const std::vector<AttributeBinding> attributes = {{"aPosition", kAttributePosition},
                                                             {"aNormal", kAttributeNormal},
                                                             {"aUv", kAttributeUv},
                                                             {"aTangent", kAttributeTangent}};
    return attributes;
}

std::string glslPreamble() {
    std::string s;
    auto define = [&s](const char* name, int value) {
        s += fmt::format("#define {} {}\n", name, value);
    };
    define("MESO_ATTRIBUTE_POSITION", kAttributePosition);
    define("MESO_ATTRIBUTE_NORMAL", kAttributeNormal);
    define("MESO_ATTRIBUTE_UV", kAttributeUv);
    define("MESO_ATTRIBUTE_TANGENT", kAttributeTangent);
    define("MESO_BLOCK_FRAME", kBlockFrame);
    define("MESO_BLOCK_MATERIAL", kBlockMaterial);
    define("MESO_BLOCK_TECHNIQUE", kBlockTechnique);
    define("MESO_TEXTURE_ALBEDO", kTextureAlbedo);
    define("MESO_TEXTURE_NORMAL", kTextureNormal);
    define("MESO_TEXTURE_HEIGHT", kTextureHeight);
    define("MESO_TEXTURE_GLOSS", kTextureGloss);
    define("MESO_TEXTURE_PRESENT_LEFT", kTexturePresentLeft);
    define("MESO_TEXTURE_PRESENT_RIGHT", kTexturePresentRight);
    define("MESO_TEXTURE_MAX_MIP", kTextureMaxMip);
    define("MESO_TEXTURE_HEIGHT_GRADIENT", kTextureHeightGradient);
    define("MESO_TEXTURE_LIT", kTextureLit);
    for (int i = 0; i < kTextureFilteredCount; ++i)
        define(fmt::format("MESO_TEXTURE_FILTERED_{}", i).c_str(), kTextureFiltered0 + i);
    define("MESO_COUNTER_FETCHES", kCounterFetches);
    define("MESO_OUTPUT_COLOR", kOutputColor);
    define("MESO_SPECULAR_BLINN_PHONG", kSpecularBlinnPhong);
    define("MESO_SPECULAR_PHONG", kSpecularPhong);
    return s;
}

} // namespace meso::render
