// The displacement and inverse-displacement techniques (issue 7): ground-truth and
// tessellation (real vertices displaced in a tessellation evaluation shader), the per-pixel
// marchers parallax, steep, pom, relief and maxmip (shaders/displace/lib/march.glsl, whose CPU
// twin is src/meso/displace/height_march.h), and shell (prisms extruded in a geometry shader,
// marched per pixel). Papers and method notes: docs/ALGORITHMS.md, "Displacement and inverse
// displacement". All read the height map (unit MESO_TEXTURE_HEIGHT) and material.heightScale
// (mesh units of layer depth) and share one parameter list, slots as shaders/displace/lib/
// params.glsl reads them.
#include <meso/render/techniques/techniques.h>

#include <meso/displace/max_mipmap.h>
#include <meso/render/gpu_mesh.h>
#include <meso/render/shader_technique.h>

#include <epoxy/gl.h>

#include <vector>

namespace meso::render {
namespace {

std::vector<TechniqueParameter> displacementParameters() {
    // Step counts accept any value here; `meso render` clamps them to [1, 1024] with a warning
    // (displace/displace_options.h) and the shaders clamp again.
    return {
        {"min-steps", "fewest linear-search steps (frontal views)", 32, 0, 1e9f, 0},
        {"max-steps", "most linear-search steps (grazing views)", 128, 0, 1e9f, 1},
        {"binary-steps", "relief and shell: binary-search halvings", 6, 0, 1e9f, 2},
        {"shadows", "self-shadowing: 0 none, 1 hard, 2 soft", 0, 0, 2, 3},
        {"shadow-steps", "steps of the march towards the light", 32, 0, 1e9f, 4},
        {"softness", "soft shadows: the constant c of max_i (h_i - h_0) / (i + 1) c", 8, 0, 1000,
         5},
        {"lod-start", "eye distance where the fade to bump mapping starts, mesh units", 0, 0, 1e9f,
         6},
        {"lod-end", "eye distance where it ends (0: no fade), mesh units", 0, 0, 1e9f, 7},
        {"correct-depth", "1: write the displaced point's depth (gl_FragDepth)", 1, 0, 1, 8},
        {"max-iterations", "maxmip: loop bound", 512, 1, 4096, 9},
        {"checker", "1: an 8-texel checker instead of the albedo map", 0, 0, 1, 10},
        {"base-height", "height on the mesh: 1 puts the layer below it, 0 above", 1, 0, 1, 11},
        {"pixels-per-edge", "tessellation: target edge length on screen, pixels", 8, 0.5f, 1000,
         12},
        {"output", "0: shaded colour; 1: the hit (texel / map size, layer depth) as RGB", 0, 0, 1,
         13},
    };
}

TechniqueInfo displacementInfo(const char* name, const char* description,
                               std::vector<std::string> files) {
    TechniqueInfo info;
    info.name = name;
    info.description = description;
    info.needs.uvs = true;
    info.needs.maps = {MapSlot::kHeight};
    info.parameters = displacementParameters();
    info.shaderFiles = std::move(files);
    return info;
}

// Draws the mesh as 3-vertex patches for the tessellation stages.
class TessellatedTechnique : public ShaderTechnique {
public:
    using ShaderTechnique::ShaderTechnique;
    void draw(const DrawContext& context) override {
        program().use();
        context.gpuMesh.bind();
        glPatchParameteri(GL_PATCH_VERTICES, 3);
        glDrawElements(GL_PATCHES, GLsizei(context.gpuMesh.indexCount()), GL_UNSIGNED_INT, nullptr);
    }
};

// Builds the maximum mipmap of the height texture bound at MESO_TEXTURE_HEIGHT (read back once
// per texture) and binds it at MESO_TEXTURE_MAX_MIP. Power-of-two height maps only (GL's mip
// sizes round down, the max mipmap's up; `meso render` checks).
class MaxMipTechnique : public ShaderTechnique {
public:
    using ShaderTechnique::ShaderTechnique;
    ~MaxMipTechnique() override {
        if (mTexture) glDeleteTextures(1, &mTexture);
    }
    void draw(const DrawContext& context) override {
        GLint height = 0;
        glActiveTexture(GL_TEXTURE0 + kTextureHeight);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &height);
        if (GLuint(height) != mSource) build(GLuint(height));
        glBindTextureUnit(kTextureMaxMip, mTexture);
        ShaderTechnique::draw(context);
    }

private:
    void build(GLuint source) {
        GLint w = 0, h = 0;
        glGetTextureLevelParameteriv(source, 0, GL_TEXTURE_WIDTH, &w);
        glGetTextureLevelParameteriv(source, 0, GL_TEXTURE_HEIGHT, &h);
        std::vector<float> glRows(size_t(w) * size_t(h));
        glGetTextureImage(source, 0, GL_RED, GL_FLOAT, GLsizei(glRows.size() * sizeof(float)),
                          glRows.data());
        // GL row 0 is the image's bottom row (texture.h flips on upload).
        Image image(w, h, 1);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) image.at(x, h - 1 - y, 0) = glRows[size_t(y * w + x)];
        MaxMipmap mips = buildMaxMipmap(HeightField{&image, HeightWrap::kRepeat});
        if (mTexture) glDeleteTextures(1, &mTexture);
        glCreateTextures(GL_TEXTURE_2D, 1, &mTexture);
        glTextureStorage2D(mTexture, mips.levelCount(), GL_R32F, w, h);
        for (int level = 0; level < mips.levelCount(); ++level) {
            const Image& m = mips.levels[size_t(level)];
            std::vector<float> flipped(m.pixelCount());
            for (int y = 0; y < m.height(); ++y)
                for (int x = 0; x < m.width(); ++x)
                    flipped[size_t((m.height() - 1 - y) * m.width() + x)] = m.at(x, y, 0);
            glTextureSubImage2D(mTexture, level, 0, 0, m.width(), m.height(), GL_RED, GL_FLOAT,
                                flipped.data());
        }
        glTextureParameteri(mTexture, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        glTextureParameteri(mTexture, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        mSource = source;
    }

    GLuint mSource = 0;
    GLuint mTexture = 0;
};

} // namespace

std::unique_ptr<Technique> makeGroundTruthTechnique() {
    return std::make_unique<TessellatedTechnique>(displacementInfo(
        "ground-truth", "the height field as real geometry, two vertices per texel",
        {"displace/tessellation.vert", "displace/ground_truth.tesc", "displace/tessellation.tese",
         "displace/tessellation.frag"}));
}

std::unique_ptr<Technique> makeTessellationTechnique() {
    return std::make_unique<TessellatedTechnique>(displacementInfo(
        "tessellation", "hardware tessellation, edge factors from screen-space edge lengths",
        {"displace/tessellation.vert", "displace/tessellation.tesc", "displace/tessellation.tese",
         "displace/tessellation.frag"}));
}

std::unique_ptr<Technique> makeParallaxTechnique() {
    return std::make_unique<ShaderTechnique>(
        displacementInfo("parallax", "parallax mapping with offset limiting: one fetch",
                         {"displace/per_pixel.vert", "displace/parallax.frag"}));
}

std::unique_ptr<Technique> makeSteepTechnique() {
    return std::make_unique<ShaderTechnique>(
        displacementInfo("steep", "steep parallax: linear march through layers",
                         {"displace/per_pixel.vert", "displace/steep.frag"}));
}

std::unique_ptr<Technique> makePomTechnique() {
    return std::make_unique<ShaderTechnique>(displacementInfo(
        "pom", "parallax occlusion mapping: linear search, then the piecewise-linear profile",
        {"displace/per_pixel.vert", "displace/pom.frag"}));
}

std::unique_ptr<Technique> makeReliefTechnique() {
    return std::make_unique<ShaderTechnique>(
        displacementInfo("relief", "relief mapping: linear search, then binary search",
                         {"displace/per_pixel.vert", "displace/relief.frag"}));
}

std::unique_ptr<Technique> makeMaxMipTechnique() {
    return std::make_unique<MaxMipTechnique>(displacementInfo(
        "maxmip", "exact hierarchical march over a maximum mipmap (Tevs et al. 2008)",
        {"displace/per_pixel.vert", "displace/maxmip.frag"}));
}

std::unique_ptr<Technique> makeFetchCountingTechnique(const std::string& name) {
    for (const char* method : {"parallax", "steep", "pom", "relief", "maxmip"}) {
        if (name != method) continue;
        TechniqueInfo info = displacementInfo(
            method, "instrumented: counts texture fetches at MESO_COUNTER_FETCHES",
            {"displace/per_pixel.vert", std::string("displace/counting/") + method + ".frag"});
        if (name == "maxmip") return std::make_unique<MaxMipTechnique>(std::move(info));
        return std::make_unique<ShaderTechnique>(std::move(info));
    }
    return nullptr;
}

std::unique_ptr<Technique> makeShellTechnique() {
    return std::make_unique<ShaderTechnique>(displacementInfo(
        "shell", "prisms extruded along the normals, marched per pixel; true silhouettes",
        {"displace/shell.vert", "displace/shell.geom", "displace/shell.frag"}));
}

} // namespace meso::render
