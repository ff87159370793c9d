#include <meso/render/gpu_mesh.h>

#include <meso/render/bindings.h>

#include <epoxy/gl.h>

namespace meso::render {

namespace {

template <class T>
void attribute(unsigned vao, unsigned buffer, int location, const std::vector<T>& data,
               int components) {
    glNamedBufferStorage(buffer, GLsizeiptr(data.size() * sizeof(T)), data.data(), 0);
    glVertexArrayVertexBuffer(vao, GLuint(location), buffer, 0, GLsizei(sizeof(T)));
    glVertexArrayAttribFormat(vao, GLuint(location), components, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, GLuint(location), GLuint(location));
    glEnableVertexArrayAttrib(vao, GLuint(location));
}

} // namespace

GpuMesh::GpuMesh(const Mesh& mesh) {
    glCreateVertexArrays(1, &mVertexArray);
    glCreateBuffers(5, mBuffers);
    attribute(mVertexArray, mBuffers[0], kAttributePosition, mesh.positions, 3);
    if (mesh.hasNormals()) attribute(mVertexArray, mBuffers[1], kAttributeNormal, mesh.normals, 3);
    if (mesh.hasUvs()) attribute(mVertexArray, mBuffers[2], kAttributeUv, mesh.uvSets[0], 2);
    if (mesh.hasTangents())
        attribute(mVertexArray, mBuffers[3], kAttributeTangent, mesh.tangents, 4);
    glNamedBufferStorage(mBuffers[4], GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)),
                         mesh.indices.data(), 0);
    glVertexArrayElementBuffer(mVertexArray, mBuffers[4]);
    mIndexCount = uint32_t(mesh.indices.size());
}

GpuMesh::~GpuMesh() {
    glDeleteVertexArrays(1, &mVertexArray);
    glDeleteBuffers(5, mBuffers);
}

void GpuMesh::bind() const {
    glBindVertexArray(mVertexArray);
    // Constant values of disabled attributes are context state, not VAO state: set them here.
    glVertexAttrib3f(kAttributeNormal, 0, 0, 1);
    glVertexAttrib2f(kAttributeUv, 0, 0);
    glVertexAttrib4f(kAttributeTangent, 1, 0, 0, 1);
}

void GpuMesh::draw() const {
    bind();
    glDrawElements(GL_TRIANGLES, GLsizei(mIndexCount), GL_UNSIGNED_INT, nullptr);
}

} // namespace meso::render
