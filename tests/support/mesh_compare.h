// Exact comparison of two meshes for the reader tests: every array, byte for byte.
#pragma once

#include <meso/mesh/mesh.h>

#include <gtest/gtest.h>

#include <cstring>

namespace meso::test {

template <class T>
::testing::AssertionResult sameBytes(const std::vector<T>& a, const std::vector<T>& b,
                                     const char* what) {
    if (a.size() != b.size())
        return ::testing::AssertionFailure()
               << what << ": " << a.size() << " against " << b.size() << " entries";
    if (!a.empty() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) != 0)
        return ::testing::AssertionFailure() << what << " differ";
    return ::testing::AssertionSuccess();
}

// The geometry every consumer reads (positions, normals, UVs, tangents, indices).
inline void expectSameGeometry(const Mesh& a, const Mesh& b) {
    EXPECT_TRUE(sameBytes(a.positions, b.positions, "positions"));
    EXPECT_TRUE(sameBytes(a.normals, b.normals, "normals"));
    EXPECT_TRUE(sameBytes(a.tangents, b.tangents, "tangents"));
    EXPECT_TRUE(sameBytes(a.indices, b.indices, "indices"));
    ASSERT_EQ(a.uvSets.size(), b.uvSets.size());
    for (size_t s = 0; s < a.uvSets.size(); ++s)
        EXPECT_TRUE(sameBytes(a.uvSets[s], b.uvSets[s], "uvs"));
}

// Geometry plus parts, materials and colours.
inline void expectSameMesh(const Mesh& a, const Mesh& b) {
    expectSameGeometry(a, b);
    EXPECT_EQ(a.partNames, b.partNames);
    EXPECT_TRUE(sameBytes(a.trianglePart, b.trianglePart, "triangle parts"));
    ASSERT_EQ(a.materials.size(), b.materials.size());
    for (size_t m = 0; m < a.materials.size(); ++m) {
        EXPECT_EQ(a.materials[m].name, b.materials[m].name);
        EXPECT_EQ(a.materials[m].baseColorFactor, b.materials[m].baseColorFactor);
        EXPECT_EQ(a.materials[m].baseColorTexture.path, b.materials[m].baseColorTexture.path);
    }
    EXPECT_TRUE(sameBytes(a.triangleMaterial, b.triangleMaterial, "triangle materials"));
    ASSERT_EQ(a.colorSets.size(), b.colorSets.size());
    for (size_t s = 0; s < a.colorSets.size(); ++s)
        EXPECT_TRUE(sameBytes(a.colorSets[s], b.colorSets[s], "colours"));
}

} // namespace meso::test
