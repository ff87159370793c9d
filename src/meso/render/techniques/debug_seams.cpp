// debug-seams: the mesh shaded as `phong`, with its UV seams and open boundaries drawn over it
// as lines (render/seams.h finds them on the CPU).
#include <meso/render/techniques/techniques.h>

#include <meso/render/bindings.h>
#include <meso/render/gl_program.h>
#include <meso/render/gpu_mesh.h>
#include <meso/render/seams.h>

#include <epoxy/gl.h>

namespace meso::render {

namespace {

class DebugSeamsTechnique : public Technique {
public:
    DebugSeamsTechnique() {
        mInfo.name = "debug-seams";
        mInfo.description = "debug: phong shading with UV seams and open boundaries as lines";
        mInfo.needs = {true, false, {}};
        mInfo.parameters = {{"seam-red", "seam colour, red (linear)", 1, 0, 1},
                            {"seam-green", "seam colour, green (linear)", 0.05f, 0, 1},
                            {"seam-blue", "seam colour, blue (linear)", 0.02f, 0, 1}};
        mInfo.shaderFiles = {"phong/phong.vert", "phong/phong.frag", "debug/seams.vert",
                             "debug/seams.frag"};
    }
    ~DebugSeamsTechnique() override { release(); }

    const TechniqueInfo& info() const override { return mInfo; }

    Status compile() override {
        const std::string defines = parameterDefines(mInfo);
        Result<GlProgram> shade =
            buildProgram({mInfo.shaderFiles[0], mInfo.shaderFiles[1]}, defines);
        if (!shade) return shade.error();
        Result<GlProgram> lines =
            buildProgram({mInfo.shaderFiles[2], mInfo.shaderFiles[3]}, defines);
        if (!lines) return lines.error();
        mShade = std::move(*shade);
        mLines = std::move(*lines);
        return {};
    }

    void draw(const DrawContext& c) override {
        mShade.use();
        c.gpuMesh.draw();
        mLines.use();
        glBindVertexArray(mVertexArray);
        glDrawArrays(GL_LINES, 0, mVertexCount);
    }

    // The seam lines of the scene's mesh, as a vertex buffer of line end points.
    Status prepare(const TechniqueScene& scene) override {
        const Mesh& mesh = *scene.mesh;
        std::vector<glm::vec3> points;
        for (uint32_t v : uvSeamEdges(mesh)) points.push_back(mesh.positions[v]);
        release();
        glCreateVertexArrays(1, &mVertexArray);
        glEnableVertexArrayAttrib(mVertexArray, kAttributePosition);
        glVertexArrayAttribFormat(mVertexArray, kAttributePosition, 3, GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(mVertexArray, kAttributePosition, 0);
        glCreateBuffers(1, &mBuffer);
        glNamedBufferStorage(mBuffer, GLsizeiptr(std::max<size_t>(points.size(), 1) * 12),
                             points.empty() ? nullptr : points.data(), 0);
        glVertexArrayVertexBuffer(mVertexArray, 0, mBuffer, 0, sizeof(glm::vec3));
        mVertexCount = GLsizei(points.size());
        return {};
    }

private:
    void release() {
        if (mVertexArray) glDeleteVertexArrays(1, &mVertexArray);
        if (mBuffer) glDeleteBuffers(1, &mBuffer);
        mVertexArray = mBuffer = 0;
    }

    TechniqueInfo mInfo;
    GlProgram mShade, mLines;
    GLuint mVertexArray = 0, mBuffer = 0;
    GLsizei mVertexCount = 0;
};

} // namespace

std::unique_ptr<Technique> makeDebugSeamsTechnique() {
    return std::make_unique<DebugSeamsTechnique>();
}

} // namespace meso::render
