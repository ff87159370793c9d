// A Mesh on the GPU: one vertex array object with a buffer per attribute at the locations of
// bindings.h (position, normal, UV set 0, tangent) and a 32-bit index buffer. Attributes the
// mesh lacks are left disabled with a constant value: normal (0, 0, 1), UV (0, 0), tangent
// (1, 0, 0, 1). Works in core and compatibility contexts (the ARB programs read the same
// generic attributes). Needs a current context to create, draw and destroy.
#pragma once

#include <meso/mesh/mesh.h>

#include <cstdint>

namespace meso::render {

class GpuMesh {
public:
    explicit GpuMesh(const Mesh& mesh);
    ~GpuMesh();
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    // Binds the vertex array and draws every triangle.
    void draw() const;
    // Binds the vertex array (for techniques that issue their own draws).
    void bind() const;
    uint32_t indexCount() const { return mIndexCount; }

private:
    unsigned mVertexArray = 0;
    unsigned mBuffers[5] = {};
    uint32_t mIndexCount = 0;
};

} // namespace meso::render
