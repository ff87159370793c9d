// Normal-map filtering techniques (issue 8): the normal map's distribution of normals per texel
// and level, as built by src/meso/filter/normal_mips.h, shaded with the lobes of
// shaders/normal_filtering/filtered_lobes.glsl:
//   toksvig       Toksvig 2005: the unnormalized average's length widens the lobe.
//   lean          Olano & Baker 2010: slope moments, an anisotropic Gaussian (two textures).
//   vmf           Han et al. 2007: four von Mises-Fisher lobes per texel fitted by EM.
//   box           conventional mip-mapping (the baseline): the box chain, renormalized.
//   supersampled  the truth: full-resolution normals over each pixel's footprint, each lit.
// All but supersampled sample through shaders/normal_filtering/footprint.glsl (16x anisotropic
// trilinear taps), so they differ only in what their texels store and how that is shaded.
// The chains are built on the CPU from the normal map the scene bound (read back from its
// texture on the first draw, rebuilt when the map changes) and uploaded as RGBA32F textures with
// explicit levels at units kTextureFiltered0.. of bindings.h.
#include <meso/render/techniques/techniques.h>

#include <meso/filter/normal_mips.h>
#include <meso/render/gl_program.h>
#include <meso/render/gpu_mesh.h>
#include <meso/render/shader_technique.h>

#include <epoxy/gl.h>

#include <vector>

namespace meso::render {

namespace {

class FilteredNormalTechnique : public Technique {
public:
    FilteredNormalTechnique(TechniqueInfo info, MipMethod method, int lobes)
        : mInfo(std::move(info)), mMethod(method), mLobes(lobes) {}
    ~FilteredNormalTechnique() override { release(); }

    const TechniqueInfo& info() const override { return mInfo; }

    Status prepare() override {
        Result<GlProgram> program = buildProgram(mInfo.shaderFiles);
        if (!program) return program.error();
        mProgram = std::move(*program);
        return {};
    }

    void draw(const DrawContext& context) override {
        updateChains();
        for (size_t i = 0; i < mTextures.size(); ++i)
            glBindTextureUnit(GLuint(kTextureFiltered0 + int(i)), mTextures[i]);
        mProgram.use();
        context.gpuMesh.draw();
    }

private:
    void release() {
        if (!mTextures.empty()) glDeleteTextures(GLsizei(mTextures.size()), mTextures.data());
        mTextures.clear();
    }

    // Reads back the normal map bound at kTextureNormal and rebuilds the chains if it changed.
    void updateChains() {
        GLint source = 0;
        glActiveTexture(GL_TEXTURE0 + kTextureNormal);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &source);
        GLint width = 0, height = 0;
        glGetTextureLevelParameteriv(GLuint(source), 0, GL_TEXTURE_WIDTH, &width);
        glGetTextureLevelParameteriv(GLuint(source), 0, GL_TEXTURE_HEIGHT, &height);
        if (GLuint(source) == mSource && width == mWidth && height == mHeight && !mTextures.empty())
            return;
        mSource = GLuint(source), mWidth = width, mHeight = height;
        Image map(std::max(width, 1), std::max(height, 1), 4);
        glGetTextureImage(mSource, 0, GL_RGBA, GL_FLOAT,
                          GLsizei(map.values().size() * sizeof(float)), map.data());
        Result<DecodedNormals> normals = decodeNormalMap(map, "normal map");
        if (!normals) return;
        NormalMipOptions options;
        options.method = mMethod;
        options.lobes = mLobes;
        const NormalMipChain chain = buildNormalMips(*normals, options);
        release();
        for (const MipTexture& texture : chain.textures) {
            GLuint id = 0;
            glCreateTextures(GL_TEXTURE_2D, 1, &id);
            const Image& base = texture.levels[0];
            glTextureStorage2D(id, GLsizei(texture.levels.size()), GL_RGBA32F, base.width(),
                               base.height());
            const GLenum formats[] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            for (size_t l = 0; l < texture.levels.size(); ++l) {
                const Image& level = texture.levels[l];
                glTextureSubImage2D(id, GLint(l), 0, 0, level.width(), level.height(),
                                    formats[level.channels() - 1], GL_FLOAT, level.data());
            }
            glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_REPEAT);
            glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_REPEAT);
            glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
            glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            mTextures.push_back(id);
        }
    }

    TechniqueInfo mInfo;
    MipMethod mMethod;
    int mLobes;
    GlProgram mProgram;
    std::vector<GLuint> mTextures;
    GLuint mSource = 0;
    GLint mWidth = 0, mHeight = 0;
};

TechniqueInfo filteredInfo(const std::string& name, const std::string& description,
                           const std::string& fragment) {
    TechniqueInfo info;
    info.name = name;
    info.description = description;
    info.needs = {true, true, {MapSlot::kNormal}};
    info.parameters = {lodBiasParameter()};
    info.shaderFiles = {"normal/normal.vert", "normal_filtering/" + fragment};
    return info;
}

} // namespace

std::unique_ptr<Technique> makeDebugFootprintTechnique() {
    TechniqueInfo info = filteredInfo(
        "debug-footprint",
        "debug: normal-map texels per pixel (R), anisotropic probes (G), level of detail (B)",
        "footprint_debug.frag");
    info.parameters.clear();
    return std::make_unique<ShaderTechnique>(std::move(info));
}

TechniqueParameter lodBiasParameter() {
    return {"lod-bias", "levels added to the mip level of detail OpenGL would pick", 0, -4, 4, 0};
}

std::unique_ptr<Technique> makeBoxTechnique() {
    return std::make_unique<FilteredNormalTechnique>(
        filteredInfo("box",
                     "conventional mip-mapping: box-filtered normals, renormalized (the baseline)",
                     "box.frag"),
        MipMethod::kBox, 1);
}

std::unique_ptr<Technique> makeToksvigTechnique() {
    return std::make_unique<FilteredNormalTechnique>(
        filteredInfo("toksvig", "normal map filtered by Toksvig's factor (Toksvig 2005)",
                     "toksvig.frag"),
        MipMethod::kToksvig, 1);
}

std::unique_ptr<Technique> makeLeanTechnique() {
    return std::make_unique<FilteredNormalTechnique>(
        filteredInfo("lean", "LEAN mapping: slope moments, anisotropic lobe (Olano & Baker 2010)",
                     "lean.frag"),
        MipMethod::kLean, 1);
}

std::unique_ptr<Technique> makeVmfTechnique() {
    return std::make_unique<FilteredNormalTechnique>(
        filteredInfo("vmf", "four vMF lobes per texel fitted by EM (Han et al. 2007)", "vmf.frag"),
        MipMethod::kVmf, 4);
}

std::unique_ptr<Technique> makeSupersampledTechnique() {
    TechniqueInfo info = filteredInfo(
        "supersampled", "ground truth: full-resolution normals over each pixel, lit, averaged",
        "supersampled.frag");
    info.parameters = {{"samples",
                        "most normal-map samples per pixel along each axis (2 per texel)", 64, 1,
                        256, 0}};
    return std::make_unique<ShaderTechnique>(std::move(info));
}

} // namespace meso::render
