// Materials for tests, built field by field (MeshMaterial has many).
#pragma once

#include <meso/mesh/mesh.h>

#include <string>

namespace meso {

// A material of a name, base-colour factor and base-colour texture path.
inline MeshMaterial namedMaterial(const std::string& name, glm::vec4 factor,
                                  const std::string& texture) {
    MeshMaterial m;
    m.name = name;
    m.baseColorFactor = factor;
    m.baseColorTexture.path = texture;
    return m;
}

} // namespace meso
