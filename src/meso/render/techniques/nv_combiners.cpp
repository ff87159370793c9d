// nv-combiners: bump mapping with NVIDIA's register combiners as in Kilgard 2000, "A practical
// and robust bump-mapping technique for today's GPUs" (GL_NV_register_combiners, GeForce 256
// era, compatibility profile only). An ARB
// vertex program (shaders/nv_combiners/bump.arbvp) puts the tangent-space light direction into
// the primary colour; general combiner 0 computes spare0 = expand(normal texel) · expand(light),
// and the final combiner spare0 · albedo + ambient · albedo: diffuse dot3 bump mapping, no
// specular lobe and no attenuation (the hardware of the time had neither to spare). Mesa has no
// GL_NV_register_combiners, so there the technique reports a missing feature (exit code 5).
#include <meso/render/techniques/techniques.h>

#include <meso/render/gpu_mesh.h>
#include <meso/render/shader_library.h>

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>

namespace meso::render {

namespace {

class NvCombinersTechnique : public Technique {
public:
    NvCombinersTechnique() {
        mInfo.name = "nv-combiners";
        mInfo.description = "diffuse bump mapping with NV register combiners (NVIDIA "
                            "compatibility profile only)";
        mInfo.needs = {true, true, {MapSlot::kNormal}};
        mInfo.profile = GlProfile::kCompatibility45;
        mInfo.shaderFiles = {"nv_combiners/bump.arbvp"};
    }
    ~NvCombinersTechnique() override {
        if (mProgram) glDeleteProgramsARB(1, &mProgram);
    }

    const TechniqueInfo& info() const override { return mInfo; }

    Status compile() override {
        for (const char* extension : {"GL_NV_register_combiners", "GL_ARB_vertex_program"})
            if (!epoxy_has_gl_extension(extension)) {
                Error e;
                e.kind = ErrorKind::kMissingFeature;
                e.problem =
                    fmt::format("technique 'nv-combiners' needs {} (NVIDIA's "
                                "compatibility profile), which this driver ({}) lacks",
                                extension, reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
                return e;
            }
        if (mProgram) return {};
        Result<std::string_view> text = shaderText(mInfo.shaderFiles[0]);
        if (!text) return text.error();
        glGenProgramsARB(1, &mProgram);
        glBindProgramARB(GL_VERTEX_PROGRAM_ARB, mProgram);
        while (glGetError() != GL_NO_ERROR) {
        }
        glProgramStringARB(GL_VERTEX_PROGRAM_ARB, GL_PROGRAM_FORMAT_ASCII_ARB,
                           GLsizei(text->size()), text->data());
        GLint position = -1;
        glGetIntegerv(GL_PROGRAM_ERROR_POSITION_ARB, &position);
        if (glGetError() != GL_NO_ERROR || position != -1) {
            const char* message =
                reinterpret_cast<const char*>(glGetString(GL_PROGRAM_ERROR_STRING_ARB));
            const size_t at = std::min(size_t(std::max(position, 0)), text->size());
            const long line = 1 + std::count(text->begin(), text->begin() + long(at), '\n');
            glDeleteProgramsARB(1, &mProgram);
            mProgram = 0;
            return inputError("shaders/" + mInfo.shaderFiles[0],
                              fmt::format("ARB program error: {}", message ? message : "?"),
                              fmt::format("line {}", line));
        }
        return {};
    }

    void draw(const DrawContext& c) override {
        const glm::mat4 mvp = c.frame.projection * c.frame.modelView;
        glUseProgram(0);
        glBindProgramARB(GL_VERTEX_PROGRAM_ARB, mProgram);
        for (int row = 0; row < 4; ++row)
            glProgramLocalParameter4fARB(GL_VERTEX_PROGRAM_ARB, GLuint(row), mvp[0][row],
                                         mvp[1][row], mvp[2][row], mvp[3][row]);
        glProgramLocalParameter4fvARB(GL_VERTEX_PROGRAM_ARB, 4, &c.frame.lightObject.x);
        // The normal map is bound at unit kTextureNormal; fixed-function texturing reads it.
        glActiveTexture(GL_TEXTURE0 + kTextureNormal);
        glEnable(GL_TEXTURE_2D);
        const GLfloat albedo[4] = {c.material.albedo.x, c.material.albedo.y, c.material.albedo.z,
                                   1};
        const GLfloat ambient[4] = {c.material.ambient * albedo[0], c.material.ambient * albedo[1],
                                    c.material.ambient * albedo[2], 1};
        glCombinerParameterfvNV(GL_CONSTANT_COLOR0_NV, albedo);
        glCombinerParameterfvNV(GL_CONSTANT_COLOR1_NV, ambient);
        glCombinerParameteriNV(GL_NUM_GENERAL_COMBINERS_NV, 1);
        const GLenum normalTexture = GL_TEXTURE0_ARB + kTextureNormal;
        glCombinerInputNV(GL_COMBINER0_NV, GL_RGB, GL_VARIABLE_A_NV, normalTexture,
                          GL_EXPAND_NORMAL_NV, GL_RGB);
        glCombinerInputNV(GL_COMBINER0_NV, GL_RGB, GL_VARIABLE_B_NV, GL_PRIMARY_COLOR_NV,
                          GL_EXPAND_NORMAL_NV, GL_RGB);
        glCombinerOutputNV(GL_COMBINER0_NV, GL_RGB, GL_SPARE0_NV, GL_DISCARD_NV, GL_DISCARD_NV,
                           GL_NONE, GL_NONE, GL_TRUE, GL_FALSE, GL_FALSE);
        // Final combiner: A·B + (1 − A)·C + D with A = spare0 (clamped N·L), B = albedo,
        // C = 0, D = ambient · albedo.
        glFinalCombinerInputNV(GL_VARIABLE_A_NV, GL_SPARE0_NV, GL_UNSIGNED_IDENTITY_NV, GL_RGB);
        glFinalCombinerInputNV(GL_VARIABLE_B_NV, GL_CONSTANT_COLOR0_NV, GL_UNSIGNED_IDENTITY_NV,
                               GL_RGB);
        glFinalCombinerInputNV(GL_VARIABLE_C_NV, GL_ZERO, GL_UNSIGNED_IDENTITY_NV, GL_RGB);
        glFinalCombinerInputNV(GL_VARIABLE_D_NV, GL_CONSTANT_COLOR1_NV, GL_UNSIGNED_IDENTITY_NV,
                               GL_RGB);
        glEnable(GL_VERTEX_PROGRAM_ARB);
        glEnable(GL_REGISTER_COMBINERS_NV);
        c.gpuMesh.draw();
        glDisable(GL_REGISTER_COMBINERS_NV);
        glDisable(GL_VERTEX_PROGRAM_ARB);
        glDisable(GL_TEXTURE_2D);
    }

private:
    TechniqueInfo mInfo;
    GLuint mProgram = 0;
};

} // namespace

std::unique_ptr<Technique> makeNvCombinersTechnique() {
    return std::make_unique<NvCombinersTechnique>();
}

} // namespace meso::render
