// texture-space: lighting in texture space (issue 8). A first pass draws the mesh into its UV
// atlas, one pixel per normal-map texel, and lights every texel with its full-resolution normal
// and the current light and eye; the lit texture is mip-mapped; the second pass draws the mesh
// sampling it. Lighting comes before filtering, so distant bumpy gloss stays bumpy gloss.
// The lecture's caveat: the lighting pass costs the atlas's size whatever the object's size on
// screen, and it needs a unique atlas (overlapping or tiled UVs would share lit texels; texels
// outside the UV islands stay black and bleed into coarse levels at seams).
#include <meso/render/techniques/techniques.h>

#include <meso/render/gl_program.h>
#include <meso/render/gpu_mesh.h>

#include <epoxy/gl.h>

#include <algorithm>

namespace meso::render {

namespace {

class TextureSpaceTechnique : public Technique {
public:
    TextureSpaceTechnique() {
        mInfo.name = "texture-space";
        mInfo.description = "lit into the UV atlas at the normal map's size, mip-mapped, drawn";
        mInfo.needs = {true, true, {MapSlot::kNormal}};
        mInfo.parameters = {lodBiasParameter()};
        mInfo.shaderFiles = {"texture_space/bake.vert", "texture_space/bake.frag",
                             "normal/normal.vert", "texture_space/draw.frag"};
    }
    ~TextureSpaceTechnique() override { release(); }

    const TechniqueInfo& info() const override { return mInfo; }

    Status prepare() override {
        Result<GlProgram> bake = buildProgram({mInfo.shaderFiles[0], mInfo.shaderFiles[1]});
        if (!bake) return bake.error();
        Result<GlProgram> show = buildProgram({mInfo.shaderFiles[2], mInfo.shaderFiles[3]});
        if (!show) return show.error();
        mBake = std::move(*bake);
        mDraw = std::move(*show);
        return {};
    }

    void draw(const DrawContext& context) override {
        GLint source = 0, width = 0, height = 0;
        glActiveTexture(GL_TEXTURE0 + kTextureNormal);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &source);
        glGetTextureLevelParameteriv(GLuint(source), 0, GL_TEXTURE_WIDTH, &width);
        glGetTextureLevelParameteriv(GLuint(source), 0, GL_TEXTURE_HEIGHT, &height);
        width = std::max(width, 1), height = std::max(height, 1);
        if (width != mWidth || height != mHeight) allocate(width, height);

        // Lighting pass into the atlas; the caller's framebuffer, viewport and state come back.
        GLint previousFramebuffer = 0, viewport[4];
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousFramebuffer);
        glGetIntegerv(GL_VIEWPORT, viewport);
        const GLboolean depth = glIsEnabled(GL_DEPTH_TEST), cull = glIsEnabled(GL_CULL_FACE);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, mFramebuffer);
        glViewport(0, 0, mWidth, mHeight);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE); // UV-space triangles may wind either way
        const GLfloat black[4] = {0, 0, 0, 1};
        glClearBufferfv(GL_COLOR, 0, black);
        mBake.use();
        context.gpuMesh.draw();
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previousFramebuffer));
        glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
        if (depth) glEnable(GL_DEPTH_TEST);
        if (cull) glEnable(GL_CULL_FACE);
        glGenerateTextureMipmap(mLit);

        glBindTextureUnit(GLuint(kTextureLit), mLit);
        mDraw.use();
        context.gpuMesh.draw();
    }

private:
    void allocate(int width, int height) {
        release();
        int levels = 1;
        for (int side = std::max(width, height); side > 1; side >>= 1) ++levels;
        glCreateTextures(GL_TEXTURE_2D, 1, &mLit);
        glTextureStorage2D(mLit, levels, GL_RGBA16F, width, height);
        glTextureParameteri(mLit, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTextureParameteri(mLit, GL_TEXTURE_WRAP_T, GL_REPEAT);
        glTextureParameteri(mLit, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTextureParameteri(mLit, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glCreateFramebuffers(1, &mFramebuffer);
        glNamedFramebufferTexture(mFramebuffer, GL_COLOR_ATTACHMENT0, mLit, 0);
        mWidth = width, mHeight = height;
    }

    void release() {
        if (mFramebuffer) glDeleteFramebuffers(1, &mFramebuffer);
        if (mLit) glDeleteTextures(1, &mLit);
        mFramebuffer = 0, mLit = 0, mWidth = 0, mHeight = 0;
    }

    TechniqueInfo mInfo;
    GlProgram mBake, mDraw;
    GLuint mLit = 0, mFramebuffer = 0;
    GLint mWidth = 0, mHeight = 0;
};

} // namespace

std::unique_ptr<Technique> makeTextureSpaceTechnique() {
    return std::make_unique<TextureSpaceTechnique>();
}

} // namespace meso::render
