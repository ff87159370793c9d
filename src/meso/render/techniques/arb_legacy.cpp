// arb-legacy: a museum piece, tangent-space normal mapping (Peercy et al. 1997) written as
// ARB_vertex_program / ARB_fragment_program assembly (shaders/arb_legacy/bump.arbvp,
// bump.arbfp) in a compatibility-profile context. It computes what `normal` computes with the
// Phong specular lobe (--specular-model phong), so the two images must agree.
#include <meso/render/techniques/techniques.h>

#include <meso/render/gpu_mesh.h>
#include <meso/render/shader_library.h>

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>

namespace meso::render {

namespace {

class ArbLegacyTechnique : public Technique {
public:
    ArbLegacyTechnique() {
        mInfo.name = "arb-legacy";
        mInfo.description = "normal mapping as ARB vertex/fragment programs (compatibility "
                            "profile), Phong reflection lobe";
        mInfo.needs = {true, true, {MapSlot::kNormal}};
        mInfo.profile = GlProfile::kCompatibility45;
        mInfo.shaderFiles = {"arb_legacy/bump.arbvp", "arb_legacy/bump.arbfp"};
    }
    ~ArbLegacyTechnique() override {
        if (mPrograms[0]) glDeleteProgramsARB(2, mPrograms);
    }

    const TechniqueInfo& info() const override { return mInfo; }

    Status compile() override {
        if (!epoxy_has_gl_extension("GL_ARB_vertex_program") ||
            !epoxy_has_gl_extension("GL_ARB_fragment_program")) {
            Error e;
            e.kind = ErrorKind::kMissingFeature;
            e.problem = "technique 'arb-legacy' needs GL_ARB_vertex_program and "
                        "GL_ARB_fragment_program, which this driver lacks";
            return e;
        }
        if (mPrograms[0]) return {};
        glGenProgramsARB(2, mPrograms);
        const GLenum targets[2] = {GL_VERTEX_PROGRAM_ARB, GL_FRAGMENT_PROGRAM_ARB};
        for (int i = 0; i < 2; ++i) {
            Result<std::string_view> text = shaderText(mInfo.shaderFiles[size_t(i)]);
            if (!text) return text.error();
            glBindProgramARB(targets[i], mPrograms[i]);
            while (glGetError() != GL_NO_ERROR) {
            }
            glProgramStringARB(targets[i], GL_PROGRAM_FORMAT_ASCII_ARB, GLsizei(text->size()),
                               text->data());
            GLint position = -1;
            glGetIntegerv(GL_PROGRAM_ERROR_POSITION_ARB, &position);
            if (glGetError() != GL_NO_ERROR || position != -1) {
                const char* message =
                    reinterpret_cast<const char*>(glGetString(GL_PROGRAM_ERROR_STRING_ARB));
                const size_t at = std::min(size_t(std::max(position, 0)), text->size());
                const long line = 1 + std::count(text->begin(), text->begin() + long(at), '\n');
                glDeleteProgramsARB(2, mPrograms);
                mPrograms[0] = mPrograms[1] = 0;
                return inputError("shaders/" + mInfo.shaderFiles[size_t(i)],
                                  fmt::format("ARB program error: {}", message ? message : "?"),
                                  fmt::format("line {}", line));
            }
        }
        return {};
    }

    void draw(const DrawContext& c) override {
        const glm::mat4 mvp = c.frame.projection * c.frame.modelView;
        glBindProgramARB(GL_VERTEX_PROGRAM_ARB, mPrograms[0]);
        for (int row = 0; row < 4; ++row)
            glProgramLocalParameter4fARB(GL_VERTEX_PROGRAM_ARB, GLuint(row), mvp[0][row],
                                         mvp[1][row], mvp[2][row], mvp[3][row]);
        glProgramLocalParameter4fvARB(GL_VERTEX_PROGRAM_ARB, 4, &c.frame.lightObject.x);
        glProgramLocalParameter4fvARB(GL_VERTEX_PROGRAM_ARB, 5, &c.frame.cameraObject.x);
        glBindProgramARB(GL_FRAGMENT_PROGRAM_ARB, mPrograms[1]);
        glProgramLocalParameter4fvARB(GL_FRAGMENT_PROGRAM_ARB, 0, &c.frame.lightColor.x);
        glProgramLocalParameter4fvARB(GL_FRAGMENT_PROGRAM_ARB, 1, &c.frame.lightAttenuation.x);
        glProgramLocalParameter4fvARB(GL_FRAGMENT_PROGRAM_ARB, 2, &c.material.albedo.x);
        glProgramLocalParameter4fvARB(GL_FRAGMENT_PROGRAM_ARB, 3, &c.material.specular.x);
        glProgramLocalParameter4fARB(GL_FRAGMENT_PROGRAM_ARB, 4, c.material.ambient,
                                     c.material.shininess, 0, 0);
        glUseProgram(0);
        glEnable(GL_VERTEX_PROGRAM_ARB);
        glEnable(GL_FRAGMENT_PROGRAM_ARB);
        c.gpuMesh.draw();
        glDisable(GL_VERTEX_PROGRAM_ARB);
        glDisable(GL_FRAGMENT_PROGRAM_ARB);
    }

private:
    TechniqueInfo mInfo;
    GLuint mPrograms[2] = {0, 0};
};

} // namespace

std::unique_ptr<Technique> makeArbLegacyTechnique() {
    return std::make_unique<ArbLegacyTechnique>();
}

} // namespace meso::render
