// The real models in tests/data/models load with the counts their files describe, and the Draco
// versions match their uncompressed originals up to quantization.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "engine/assets/gltf_loader.hpp"
#include "gltf_test_files.hpp"

namespace engine::testing::gltf {
namespace {

struct Expected {
    const char* path; // see engine::testing::model_path
    std::size_t meshes, vertices, triangles, textures, nodes;
};

// Vertex counts are the POSITION counts of the files, except where the loader makes flat normals
// (BoxMetaDraco and Fox have none: three vertices a triangle) and where Draco reorders vertices
// (CesiumMilkTruck_Draco keeps more of them). Triangles are the index counts / 3.
const Expected kModels[] = {
    {"Box/glTF/Box.gltf", 1, 24, 12, 0, 2},
    {"Box/glTF_Binary/Box.glb", 1, 24, 12, 0, 2},
    {"Box/glTF_Binary/Box_Draco.glb", 1, 24, 12, 0, 2},
    {"BoxMetaDraco/glTF/BoxMetaDraco.gltf", 1, 36, 12, 0, 2},
    {"CesiumMan/glTF_Binary/CesiumMan.glb", 1, 3273, 4672, 1, 22},
    {"CesiumMilkTruck/glTF/CesiumMilkTruck.gltf", 4, 2978, 2856, 1, 5},
    {"CubeScaledInstances/glTF/cube_att.gltf", 1, 24, 12, 0, 9}, // node 5 is shared by 4 parents: 4 copies
    {"Duck/glTF/Duck.gltf", 1, 2399, 4212, 1, 3},
    {"Duck/glTF_Binary/Duck.glb", 1, 2399, 4212, 1, 3},
    {"Fox/glTF/Fox.gltf", 1, 1728, 576, 1, 26},
    {"draco-compressed/CesiumMilkTruck_Draco.glb", 4, 3008, 2856, 1, 5},
    {"draco-compressed/Duck_Draco.glb", 1, 2399, 4212, 1, 3},
    {"draco-compressed/Fox_Draco.glb", 1, 1728, 576, 1, 26},
    {"assets/models/armor/armor.gltf", 2, 15843, 19217, 0, 6}, // its README: 19,217 triangles, 15,843 vertices
};

// Names the case in ctest's list instead of printing the struct's bytes.
void PrintTo(const Expected& expected, std::ostream* out) { *out << expected.path; }

std::string model(const std::string& path) { return model_path(path); }

class GltfModels : public ::testing::TestWithParam<Expected> {};

TEST_P(GltfModels, LoadWithPlausibleData) {
    const Expected& expected = GetParam();
    const assets::SceneAsset scene = assets::load_gltf(model(expected.path));
    std::size_t vertices = 0, triangles = 0;
    for (const assets::MeshAsset& mesh : scene.meshes) {
        const geometry::MeshData& data = mesh.data;
        vertices += data.vertices.size();
        triangles += data.indices.size() / 3;
        ASSERT_EQ(data.indices.size() % 3, 0u) << data.name;
        for (const std::uint32_t index : data.indices) ASSERT_LT(index, data.vertices.size()) << data.name;
        for (const geometry::Vertex& v : data.vertices) {
            ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f) << data.name;
            ASSERT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-3f) << data.name;
            ASSERT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f) << data.name;
            ASSERT_TRUE(glm::all(glm::lessThanEqual(data.bounds_min, v.position)) &&
                        glm::all(glm::lessThanEqual(v.position, data.bounds_max)))
                << data.name;
        }
        if (mesh.material != assets::kNone) {
            ASSERT_LT(mesh.material, scene.materials.size());
        }
    }
    EXPECT_EQ(scene.meshes.size(), expected.meshes);
    EXPECT_EQ(vertices, expected.vertices);
    EXPECT_EQ(triangles, expected.triangles);
    EXPECT_EQ(scene.textures.size(), expected.textures);
    EXPECT_EQ(scene.nodes.size(), expected.nodes);
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        const assets::NodeAsset& node = scene.nodes[i];
        if (node.parent != assets::kNone) {
            EXPECT_LT(node.parent, i) << "parents come before children";
        }
        for (const std::uint32_t mesh : node.meshes) EXPECT_LT(mesh, scene.meshes.size());
    }
    for (const scene::Material& material : scene.materials) {
        for (const scene::TextureHandle t :
             {material.albedo_texture, material.normal_map, material.occlusion_map, material.emission_map}) {
            if (t.valid()) {
                EXPECT_LT(t.id, scene.textures.size());
            }
        }
    }
    for (const assets::TextureAsset& texture : scene.textures) {
        ASSERT_FALSE(texture.mips.empty());
        EXPECT_EQ(texture.mips.back().width, 1u);
        EXPECT_EQ(texture.mips.back().height, 1u);
        EXPECT_TRUE(texture.srgb) << "every texture of these models is a base colour";
    }
}

INSTANTIATE_TEST_SUITE_P(RealModels, GltfModels, ::testing::ValuesIn(kModels),
                         [](const ::testing::TestParamInfo<Expected>& info) {
                             std::string name = info.param.path;
                             name = name.substr(name.find_last_of('/') + 1);
                             std::replace_if(
                                 name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
                             return name;
                         });

TEST(GltfModelsDuck, HasItsTextureAndCamera) {
    const assets::SceneAsset scene = assets::load_gltf(model("Duck/glTF/Duck.gltf"));
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(scene.textures[0].mips[0].width, 512u);
    EXPECT_EQ(scene.textures[0].mips.size(), 10u);
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].albedo_texture.id, 0u);
    const auto camera =
        std::find_if(scene.nodes.begin(), scene.nodes.end(), [](const auto& n) { return n.camera.has_value(); });
    ASSERT_NE(camera, scene.nodes.end());
    EXPECT_GT(camera->camera->fov_y_degrees, 10.0f);
}

// Draco quantizes positions (gltf-pipeline: 11 bits by default over the mesh's extent); two steps of
// tolerance per axis.
void expect_same_geometry(const std::string& original_path, const std::string& draco_path) {
    const assets::SceneAsset original = assets::load_gltf(model(original_path));
    const assets::SceneAsset draco = assets::load_gltf(model(draco_path));
    ASSERT_EQ(original.meshes.size(), draco.meshes.size());
    for (std::size_t m = 0; m < original.meshes.size(); ++m) {
        const geometry::MeshData& a = original.meshes[m].data;
        const geometry::MeshData& b = draco.meshes[m].data;
        EXPECT_EQ(a.indices.size(), b.indices.size()) << "mesh " << m << ": triangle counts differ";
        const glm::vec3 extent = a.bounds_max - a.bounds_min;
        const float tolerance = 2.0f * std::max({extent.x, extent.y, extent.z}) / 2048.0f;
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_NEAR(a.bounds_min[axis], b.bounds_min[axis], tolerance) << "mesh " << m;
            EXPECT_NEAR(a.bounds_max[axis], b.bounds_max[axis], tolerance) << "mesh " << m;
        }
        for (std::size_t i = 0; i < a.vertices.size(); i += 7) {
            float nearest = std::numeric_limits<float>::max();
            for (const geometry::Vertex& v : b.vertices) {
                nearest = std::min(nearest, glm::length(v.position - a.vertices[i].position));
            }
            ASSERT_LE(nearest, tolerance * 1.7320508f)
                << "mesh " << m << " vertex " << i << " has no Draco counterpart";
        }
    }
}

TEST(GltfModelsDraco, DuckMatchesItsOriginal) {
    expect_same_geometry("Duck/glTF/Duck.gltf", "draco-compressed/Duck_Draco.glb");
}

TEST(GltfModelsDraco, BoxMatchesItsOriginal) {
    expect_same_geometry("Box/glTF/Box.gltf", "Box/glTF_Binary/Box_Draco.glb");
}

TEST(GltfModelsDraco, CesiumMilkTruckMatchesItsOriginal) {
    expect_same_geometry("CesiumMilkTruck/glTF/CesiumMilkTruck.gltf", "draco-compressed/CesiumMilkTruck_Draco.glb");
}

TEST(GltfModelForms, GlbAndGltfAreIdentical) {
    const assets::SceneAsset gltf = assets::load_gltf(model("Duck/glTF/Duck.gltf"));
    const assets::SceneAsset glb = assets::load_gltf(model("Duck/glTF_Binary/Duck.glb"));
    ASSERT_EQ(gltf.meshes.size(), glb.meshes.size());
    const auto& a = gltf.meshes[0].data;
    const auto& b = glb.meshes[0].data;
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    EXPECT_EQ(a.indices, b.indices);
    for (std::size_t i = 0; i < a.vertices.size(); ++i) ASSERT_EQ(a.vertices[i].position, b.vertices[i].position);
    EXPECT_EQ(gltf.textures[0].mips[0].pixels, glb.textures[0].mips[0].pixels);
}

} // namespace
} // namespace engine::testing::gltf
