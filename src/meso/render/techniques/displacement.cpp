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
#include <meso/render/bindings.h>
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

// The height map bound at MESO_TEXTURE_HEIGHT, read back (GL row 0 is the image's bottom row:
// texture.h flips on upload) into image rows.
Image readBoundHeightMap(GLuint source) {
    GLint w = 0, h = 0;
    glGetTextureLevelParameteriv(source, 0, GL_TEXTURE_WIDTH, &w);
    glGetTextureLevelParameteriv(source, 0, GL_TEXTURE_HEIGHT, &h);
    std::vector<float> glRows(size_t(w) * size_t(h));
    glGetTextureImage(source, 0, GL_RED, GL_FLOAT, GLsizei(glRows.size() * sizeof(float)),
                      glRows.data());
    Image image(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) image.at(x, h - 1 - y, 0) = glRows[size_t(y * w + x)];
    return image;
}

int roundUpToPowerOfTwo(int n) {
    int p = 1;
    while (p < n) p *= 2;
    return p;
}

// Textures every displacement technique derives from its height map, rebuilt when the bound
// height texture changes:
//  - the height gradient (RG32F, linear, repeat): per texel the central differences
//    (h(i+1, j) - h(i-1, j)) / 2 and (h(i, j+1) - h(i, j-1)) / 2 along image x and y. Bilinear
//    filtering is linear, so one filtered fetch of it equals the central difference of four
//    bilinear height samples one texel apart (what shading.glsl computed before): the shading
//    normal costs one fetch instead of four.
//  - for maxmip, the maximum mipmap (max_mipmap.h), R32F, nearest, stored in image rows (level
//    k's node (i, j) at texel (i, j)). Any size: the texture is allocated at the next power of
//    two in each dimension, so GL's halving mip sizes hold every node of the ceil-halving
//    pyramid; texels past the pyramid's nodes are never read (the march clips nodes to the map).
class HeightDerivedTextures {
public:
    ~HeightDerivedTextures() {
        for (GLuint t : {mGradient, mMaxMip})
            if (t) glDeleteTextures(1, &t);
    }
    void bind(bool maxMip) {
        GLint bound = 0;
        glActiveTexture(GL_TEXTURE0 + kTextureHeight);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
        const GLuint source = GLuint(bound);
        if (source != mSource || (maxMip && !mMaxMip)) {
            const Image heights = readBoundHeightMap(source);
            buildGradient(heights);
            if (maxMip) buildMaxMip(heights);
            mSource = source;
        }
        glBindTextureUnit(kTextureHeightGradient, mGradient);
        if (maxMip) glBindTextureUnit(kTextureMaxMip, mMaxMip);
    }

private:
    void buildGradient(const Image& heights) {
        const int w = heights.width(), h = heights.height();
        const HeightField field{&heights, HeightWrap::kRepeat};
        // GL rows: row 0 is the image's bottom row; the y difference stays along image y.
        std::vector<float> rg(size_t(w) * size_t(h) * 2);
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const size_t at = (size_t(h - 1 - y) * size_t(w) + size_t(x)) * 2;
                rg[at] = 0.5f * (field.texel(x + 1, y) - field.texel(x - 1, y));
                rg[at + 1] = 0.5f * (field.texel(x, y + 1) - field.texel(x, y - 1));
            }
        }
        if (mGradient) glDeleteTextures(1, &mGradient);
        glCreateTextures(GL_TEXTURE_2D, 1, &mGradient);
        glTextureStorage2D(mGradient, 1, GL_RG32F, w, h);
        glTextureSubImage2D(mGradient, 0, 0, 0, w, h, GL_RG, GL_FLOAT, rg.data());
        glTextureParameteri(mGradient, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(mGradient, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(mGradient, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTextureParameteri(mGradient, GL_TEXTURE_WRAP_T, GL_REPEAT);
    }

    void buildMaxMip(const Image& heights) {
        const MaxMipmap mips = buildMaxMipmap(HeightField{&heights, HeightWrap::kRepeat});
        const int pw = roundUpToPowerOfTwo(heights.width());
        const int ph = roundUpToPowerOfTwo(heights.height());
        if (mMaxMip) glDeleteTextures(1, &mMaxMip);
        glCreateTextures(GL_TEXTURE_2D, 1, &mMaxMip);
        glTextureStorage2D(mMaxMip, mips.levelCount(), GL_R32F, pw, ph);
        for (int level = 0; level < mips.levelCount(); ++level) {
            const Image& m = mips.levels[size_t(level)];
            glTextureSubImage2D(mMaxMip, level, 0, 0, m.width(), m.height(), GL_RED, GL_FLOAT,
                                m.values().data());
        }
        glTextureParameteri(mMaxMip, GL_TEXTURE_MAX_LEVEL, mips.levelCount() - 1);
        glTextureParameteri(mMaxMip, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        glTextureParameteri(mMaxMip, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }

    GLuint mSource = 0;
    GLuint mGradient = 0;
    GLuint mMaxMip = 0;
};

// A displacement technique: binds the textures derived from the height map, then draws the
// mesh as triangles or, for the tessellation stages, as 3-vertex patches.
class DisplacementTechnique : public ShaderTechnique {
public:
    enum class Draw { kTriangles, kPatches };
    DisplacementTechnique(TechniqueInfo info, Draw mode, bool maxMip)
        : ShaderTechnique(std::move(info)), mMode(mode), mMaxMip(maxMip) {}
    void draw(const DrawContext& context) override {
        mTextures.bind(mMaxMip);
        if (mMode == Draw::kTriangles) return ShaderTechnique::draw(context);
        program().use();
        context.gpuMesh.bind();
        glPatchParameteri(GL_PATCH_VERTICES, 3);
        glDrawElements(GL_PATCHES, GLsizei(context.gpuMesh.indexCount()), GL_UNSIGNED_INT, nullptr);
    }

private:
    Draw mMode;
    bool mMaxMip;
    HeightDerivedTextures mTextures;
};

std::unique_ptr<Technique>
makeDisplacement(TechniqueInfo info,
                 DisplacementTechnique::Draw mode = DisplacementTechnique::Draw::kTriangles,
                 bool maxMip = false) {
    return std::make_unique<DisplacementTechnique>(std::move(info), mode, maxMip);
}

} // namespace

std::unique_ptr<Technique> makeGroundTruthTechnique() {
    return makeDisplacement(
        displacementInfo("ground-truth",
                         "the height field as real geometry, two vertices per texel",
                         {"displace/tessellation.vert", "displace/ground_truth.tesc",
                          "displace/tessellation.tese", "displace/tessellation.frag"}),
        DisplacementTechnique::Draw::kPatches);
}

std::unique_ptr<Technique> makeTessellationTechnique() {
    return makeDisplacement(
        displacementInfo("tessellation",
                         "hardware tessellation, edge factors from screen-space edge lengths",
                         {"displace/tessellation.vert", "displace/tessellation.tesc",
                          "displace/tessellation.tese", "displace/tessellation.frag"}),
        DisplacementTechnique::Draw::kPatches);
}

std::unique_ptr<Technique> makeParallaxTechnique() {
    return makeDisplacement(
        displacementInfo("parallax", "parallax mapping with offset limiting: one fetch",
                         {"displace/per_pixel.vert", "displace/parallax.frag"}));
}

std::unique_ptr<Technique> makeSteepTechnique() {
    return makeDisplacement(displacementInfo("steep", "steep parallax: linear march through layers",
                                             {"displace/per_pixel.vert", "displace/steep.frag"}));
}

std::unique_ptr<Technique> makePomTechnique() {
    return makeDisplacement(displacementInfo(
        "pom", "parallax occlusion mapping: linear search, then the piecewise-linear profile",
        {"displace/per_pixel.vert", "displace/pom.frag"}));
}

std::unique_ptr<Technique> makeReliefTechnique() {
    return makeDisplacement(displacementInfo("relief",
                                             "relief mapping: linear search, then binary search",
                                             {"displace/per_pixel.vert", "displace/relief.frag"}));
}

std::unique_ptr<Technique> makeMaxMipTechnique() {
    return makeDisplacement(
        displacementInfo("maxmip",
                         "exact hierarchical march over a maximum mipmap (Tevs et al. 2008)",
                         {"displace/per_pixel.vert", "displace/maxmip.frag"}),
        DisplacementTechnique::Draw::kTriangles, true);
}

std::unique_ptr<Technique> makeFetchCountingTechnique(const std::string& name) {
    for (const char* method : {"parallax", "steep", "pom", "relief", "maxmip"}) {
        if (name != method) continue;
        TechniqueInfo info = displacementInfo(
            method, "instrumented: counts texture fetches at MESO_COUNTER_FETCHES",
            {"displace/per_pixel.vert", std::string("displace/counting/") + method + ".frag"});
        return makeDisplacement(std::move(info), DisplacementTechnique::Draw::kTriangles,
                                name == "maxmip");
    }
    return nullptr;
}

std::unique_ptr<Technique> makeShellTechnique() {
    return makeDisplacement(displacementInfo(
        "shell", "prisms extruded along the normals, marched per pixel; true silhouettes",
        {"displace/shell.vert", "displace/shell.geom", "displace/shell.frag"}));
}

} // namespace meso::render
