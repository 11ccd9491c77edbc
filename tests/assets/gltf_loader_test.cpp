// What load_gltf makes of each glTF feature it reads, on one hand-made file: attribute encodings,
// primitive modes, generated normals and tangents, materials and our extras, textures and their
// mips, lights, cameras, the node hierarchy and the scene's environment.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <glm/geometric.hpp>

#include "engine/assets/gltf_loader.hpp"
#include "engine/assets/image_io.hpp"
#include "gltf_test_files.hpp"

namespace engine::testing::gltf {
namespace {

namespace fs = std::filesystem;

// Byte offsets of the parts of the one buffer.
constexpr int kQuadPositions = 0; // 4 x vec3 float: (0,0,0) (1,0,0) (0,1,0) (1,1,0)
constexpr int kQuadNormals = 48;  // 4 x vec3 float: +Z
constexpr int kQuadUvs = 96;      // 4 x vec2 normalized u16
constexpr int kQuadIndices = 112; // 6 x u8, padded to 8
constexpr int kInterleaved = 120; // 3 x (vec3 position, vec3 normal), stride 24
constexpr int kSparseIndex = 192; // 1 x u8, padded to 4
constexpr int kSparseValue = 196; // 1 x vec3 float
constexpr int kByteNormals = 208; // 4 x (3 x i8 normalized + 1 pad), stride 4
constexpr int kBufferLength = 224;

std::vector<std::uint8_t> buffer_bytes() {
    std::vector<std::uint8_t> b;
    append<float>(b, {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
    append<float>(b, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
    append<std::uint16_t>(b, {0, 65535, 65535, 65535, 0, 0, 65535, 0}); // v runs down the image
    append<std::uint8_t>(b, {0, 1, 2, 2, 1, 3, 0, 0});
    append<float>(b, {0, 0, 0, 0, 0, 1, 2, 0, 0, 0, 0, 1, 0, 2, 0, 0, 0, 1});
    append<std::uint8_t>(b, {1, 0, 0, 0});
    append<float>(b, {3, 0, 0});
    append<std::int8_t>(b, {0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0});
    EXPECT_EQ(b.size(), std::size_t(kBufferLength));
    return b;
}

Json view(int offset, int length, int stride = 0) {
    Json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
    if (stride) v["byteStride"] = stride;
    return v;
}

Json accessor(int view, int component, int count, const char* type, bool normalized = false, int offset = 0) {
    Json a = {{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}};
    if (normalized) a["normalized"] = true;
    if (offset) a["byteOffset"] = offset;
    return a;
}

Json feature_document() {
    const std::vector<std::uint8_t> bytes = buffer_bytes();
    Json doc;
    doc["asset"] = {{"version", "2.0"}, {"extras", {{"ambient", {9, 9, 9}}, {"sky", {{"horizon", {0.5, 0.5, 0.5}}}}}}};
    doc["extensionsUsed"] = {"KHR_lights_punctual", "KHR_materials_emissive_strength"};
    doc["buffers"] = {{{"byteLength", bytes.size()}, {"uri", "features.bin"}}};
    doc["bufferViews"] = {view(kQuadPositions, 48), view(kQuadNormals, 48),     view(kQuadUvs, 16),
                          view(kQuadIndices, 6),    view(kInterleaved, 72, 24), view(kSparseIndex, 1),
                          view(kSparseValue, 12),   view(kByteNormals, 16, 4)};
    doc["accessors"] = {
        accessor(0, 5126, 4, "VEC3"),            // 0 quad positions
        accessor(1, 5126, 4, "VEC3"),            // 1 quad normals
        accessor(2, 5123, 4, "VEC2", true),      // 2 quad uvs (normalized u16)
        accessor(3, 5121, 6, "SCALAR"),          // 3 u8 indices
        accessor(4, 5126, 3, "VEC3"),            // 4 interleaved positions
        accessor(4, 5126, 3, "VEC3", false, 12), // 5 interleaved normals
        accessor(7, 5120, 4, "VEC3", true),      // 6 i8 normalized normals
    };
    // 7: the interleaved positions with vertex 1 replaced by (3,0,0) (sparse).
    Json sparse = accessor(4, 5126, 3, "VEC3");
    sparse["sparse"] = {
        {"count", 1}, {"indices", {{"bufferView", 5}, {"componentType", 5121}}}, {"values", {{"bufferView", 6}}}};
    doc["accessors"].push_back(sparse);

    const Json quad = {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}};
    doc["meshes"] = {
        {{"name", "quad"}, {"primitives", {{{"attributes", quad}, {"indices", 3}, {"material", 0}}}}},
        {{"name", "modes"},
         {"primitives",
          {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"mode", 5}, {"material", 1}},
           {{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"mode", 6}, {"material", 2}},
           {{"attributes", {{"POSITION", 0}}}, {"mode", 0}}}}},
        {{"name", "interleaved"},
         {"primitives", {{{"attributes", {{"POSITION", 7}, {"NORMAL", 5}}}, {"material", 3}}}}},
        {{"name", "flat"}, {"primitives", {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 2}}}, {"indices", 3}}}}},
        {{"name", "bytes"}, {"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 6}}}, {"indices", 3}}}}},
    };
    doc["materials"] = {
        {{"pbrMetallicRoughness",
          {{"baseColorFactor", {0.5, 0.25, 1, 1}},
           {"baseColorTexture", {{"index", 0}}},
           {"metallicFactor", 0.25},
           {"roughnessFactor", 0.125}}},
         {"normalTexture", {{"index", 1}, {"scale", 0.5}}},
         {"occlusionTexture", {{"index", 1}, {"strength", 0.75}}},
         {"emissiveFactor", {1, 0.5, 0}},
         {"emissiveTexture", {{"index", 0}}},
         {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}},
         {"alphaMode", "MASK"},
         {"alphaCutoff", 0.25}},
        {{"alphaMode", "BLEND"}},
        {{"alphaMode", "BLEND"}, {"extras", {{"renderingMode", "transparent"}, {"deferred", false}}}},
        {{"doubleSided", true}, {"extras", {{"deferred", false}}}},
    };
    doc["samplers"] = {{{"wrapS", 33071}, {"wrapT", 33648}, {"magFilter", 9728}, {"minFilter", 9987}}};
    doc["textures"] = {{{"source", 0}, {"sampler", 0}}, {{"source", 0}}};
    doc["images"] = {{{"uri", "checker.png"}, {"name", "checker"}}};
    doc["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "point"}, {"intensity", 4}},
        {{"type", "spot"}, {"range", 7}, {"spot", {{"outerConeAngle", 0.5}}}},
        {{"type", "directional"},
         {"color", {1, 0.9, 0.8}},
         {"intensity", 3},
         {"extras", {{"shadows", "soft"}, {"shadowStrength", 0.75}, {"shadowBias", 0.1}, {"shadowNormalBias", 0.2}}}},
        {{"type", "area"}},
    };
    doc["cameras"] = {
        {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 50}}}},
        {{"type", "orthographic"}, {"orthographic", {{"xmag", 4}, {"ymag", 3}, {"znear", 0.5}, {"zfar", 20}}}},
        {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.1}}}}};
    auto light = [](int i) { return Json{{"KHR_lights_punctual", {{"light", i}}}}; };
    // The child (node 0) comes before its parent (node 1) in the file.
    doc["nodes"] = {
        {{"name", "child"},
         {"mesh", 0},
         {"translation", {1, 2, 3}},
         {"extras", {{"castShadows", false}, {"receiveShadows", false}, {"receiveDecals", false}}}},
        {{"name", "root"},
         {"children", {0, 2, 3, 4, 5, 6, 7}},
         {"rotation", {0, 0.7071068, 0, 0.7071068}},
         {"scale", {2, 2, 2}}},
        {{"matrix", {1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 4, 5, 6, 1}}, {"extensions", light(0)}, {"camera", 0}},
        {{"extensions", light(1)},
         {"camera", 1},
         {"extras",
          {{"reflectionProbe",
            {{"boxSize", {4, 5, 6}},
             {"centerOffset", {0, 1, 0}},
             {"importance", 3},
             {"blendDistance", 0.5},
             {"boxProjection", true}}}}}},
        {{"extensions", light(2)}, {"mesh", 1}, {"camera", 2}},
        {{"extensions", light(3)}, {"mesh", 2}},
        {{"mesh", 3}},
        {{"mesh", 4}},
    };
    doc["scenes"] = {{{"nodes", Json::array()}},
                     {{"nodes", {1}},
                      {"extras",
                       {{"ambient", {0.1, 0.2, 0.3}},
                        {"ambientIntensity", 2},
                        {"reflectionIntensity", 0.25},
                        {"sky", {{"zenith", {0, 0, 1}}}}}}}};
    doc["scene"] = 1;
    return doc;
}

// Each test writes and loads its own copy, so tests run in parallel (ctest -j) never share files.
class GltfFeatures : public ::testing::Test {
protected:
    void SetUp() override {
        const std::string name =
            std::string("features_") + ::testing::UnitTest::GetInstance()->current_test_info()->name();
        const std::string path = write_gltf_case(name, feature_document());
        const fs::path folder = fs::path(path).parent_path();
        write_bytes(folder / "features.bin", buffer_bytes());
        // 2x2 checker: black and white on the diagonal, so the 1x1 mip is their average.
        assets::RgbaImage checker{2, 2, {0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 255}};
        assets::write_png((folder / "checker.png").string(), checker);
        scene_ = assets::load_gltf(path);
    }
    const assets::SceneAsset& scene() const { return scene_; }
    bool has_note(const std::string& text) const {
        for (const std::string& note : scene_.notes) {
            if (note.find(text) != std::string::npos) return true;
        }
        return false;
    }

    assets::SceneAsset scene_;
};

void expect_vec(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

TEST_F(GltfFeatures, IndexedQuadWithNormalizedUvsAndGeneratedTangents) {
    ASSERT_EQ(scene().meshes.size(), 6u); // quad, strip, fan, interleaved, flat, bytes (the points are skipped)
    const geometry::MeshData& quad = scene().meshes[0].data;
    EXPECT_EQ(quad.name, "quad/0");
    EXPECT_EQ(scene().meshes[0].material, 0u);
    ASSERT_EQ(quad.vertices.size(), 4u);
    EXPECT_EQ(quad.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
    EXPECT_EQ(quad.vertices[1].uv, glm::vec2(1.0f, 1.0f));
    EXPECT_EQ(quad.vertices[2].uv, glm::vec2(0.0f, 0.0f));
    expect_vec(quad.bounds_min, {0, 0, 0});
    expect_vec(quad.bounds_max, {1, 1, 0});
    for (const geometry::Vertex& v : quad.vertices) {
        // u grows along +X and v down the image (towards -Y): tangent +X, bitangent +Y, so w = +1.
        expect_vec(glm::vec3(v.tangent), {1, 0, 0});
        EXPECT_EQ(v.tangent.w, 1.0f);
        const glm::vec3 bitangent = glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w;
        expect_vec(bitangent, {0, 1, 0});
    }
}

TEST_F(GltfFeatures, StripsAndFansBecomeTriangleListsAndPointsAreSkipped) {
    EXPECT_EQ(scene().meshes[1].data.indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2}));
    EXPECT_EQ(scene().meshes[2].data.indices, (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0}));
    EXPECT_TRUE(has_note("mesh 1 primitive 2: points and lines are not drawn (mode 0); skipped"));
}

TEST_F(GltfFeatures, InterleavedViewsAndSparseSubstitution) {
    const geometry::MeshData& mesh = scene().meshes[3].data;
    ASSERT_EQ(mesh.vertices.size(), 3u);
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
    expect_vec(mesh.vertices[0].position, {0, 0, 0});
    expect_vec(mesh.vertices[1].position, {3, 0, 0}); // the sparse value, not the view's (2,0,0)
    expect_vec(mesh.vertices[2].position, {0, 2, 0});
    for (const geometry::Vertex& v : mesh.vertices) {
        expect_vec(v.normal, {0, 0, 1});
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f) << "no UVs: any tangent across the normal";
    }
}

TEST_F(GltfFeatures, MissingNormalsAreFlat) {
    const geometry::MeshData& mesh = scene().meshes[4].data;
    ASSERT_EQ(mesh.vertices.size(), 6u) << "flat normals give every triangle its own vertices";
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
    for (const geometry::Vertex& v : mesh.vertices) expect_vec(v.normal, {0, 0, 1});
    expect_vec(mesh.vertices[3].position, {0, 1, 0});
    EXPECT_EQ(scene().meshes[4].material, assets::kNone);
}

TEST_F(GltfFeatures, NormalizedByteNormals) {
    for (const geometry::Vertex& v : scene().meshes[5].data.vertices) expect_vec(v.normal, {0, 0, 1});
}

TEST_F(GltfFeatures, MaterialsFromPbrMetallicRoughnessAndOurExtras) {
    ASSERT_EQ(scene().materials.size(), 4u);
    const scene::Material& m = scene().materials[0];
    EXPECT_EQ(m.albedo, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    EXPECT_EQ(m.albedo_texture.id, 0u);
    EXPECT_FLOAT_EQ(m.metallic, 0.25f);
    EXPECT_FLOAT_EQ(m.smoothness, 0.875f);
    EXPECT_EQ(m.normal_map.id, 1u);
    EXPECT_FLOAT_EQ(m.normal_scale, 0.5f);
    EXPECT_EQ(m.occlusion_map.id, 1u);
    EXPECT_FLOAT_EQ(m.occlusion_strength, 0.75f);
    expect_vec(m.emission, {4, 2, 0});
    EXPECT_EQ(m.emission_map.id, 0u);
    EXPECT_EQ(m.mode, scene::RenderingMode::Cutout);
    EXPECT_FLOAT_EQ(m.alpha_cutoff, 0.25f);
    EXPECT_TRUE(m.supports_deferred);
    EXPECT_EQ(scene().materials[1].mode, scene::RenderingMode::Fade);
    EXPECT_EQ(scene().materials[2].mode, scene::RenderingMode::Transparent);
    EXPECT_FALSE(scene().materials[2].supports_deferred);
    EXPECT_EQ(scene().materials[3].mode, scene::RenderingMode::Opaque);
    EXPECT_FALSE(scene().materials[3].supports_deferred);
    EXPECT_TRUE(has_note("double-sided"));
}

TEST_F(GltfFeatures, TexturesWithSamplersColourSpacesAndMips) {
    ASSERT_EQ(scene().textures.size(), 2u);
    const assets::TextureAsset& albedo = scene().textures[0];
    EXPECT_EQ(albedo.name, "checker");
    EXPECT_TRUE(albedo.srgb);
    EXPECT_EQ(albedo.wrap_u, assets::TextureWrap::ClampToEdge);
    EXPECT_EQ(albedo.wrap_v, assets::TextureWrap::MirroredRepeat);
    EXPECT_EQ(albedo.mag_filter, assets::TextureFilter::Nearest);
    EXPECT_EQ(albedo.min_filter, assets::TextureFilter::Linear);
    EXPECT_TRUE(albedo.mipmaps);
    ASSERT_EQ(albedo.mips.size(), 2u);
    EXPECT_EQ(albedo.mips[0].pixels[4], 255u);
    // Half black, half white is 0.5 in linear light: sRGB code 188, not the 128 of averaging codes.
    EXPECT_NEAR(albedo.mips[1].pixels[0], 188, 1);
    EXPECT_EQ(albedo.mips[1].pixels[3], 255u);

    const assets::TextureAsset& data = scene().textures[1];
    EXPECT_FALSE(data.srgb);
    EXPECT_EQ(data.wrap_u, assets::TextureWrap::Repeat);
    ASSERT_EQ(data.mips.size(), 2u);
    EXPECT_EQ(data.mips[1].pixels[0], 128u);
}

TEST_F(GltfFeatures, NodesComeParentsFirstWithTheirTransforms) {
    const auto& nodes = scene().nodes;
    ASSERT_EQ(nodes.size(), 8u);
    EXPECT_EQ(nodes[0].name, "root");
    EXPECT_EQ(nodes[0].parent, assets::kNone);
    EXPECT_NEAR(nodes[0].rotation.y, 0.7071068f, 1e-6f);
    EXPECT_NEAR(nodes[0].rotation.w, 0.7071068f, 1e-6f);
    expect_vec(nodes[0].scale, {2, 2, 2});
    EXPECT_EQ(nodes[1].name, "child");
    EXPECT_EQ(nodes[1].parent, 0u);
    expect_vec(nodes[1].translation, {1, 2, 3});
    EXPECT_EQ(nodes[1].meshes, (std::vector<std::uint32_t>{0}));
    EXPECT_EQ(nodes[4].meshes, (std::vector<std::uint32_t>{1, 2})) << "the points primitive was skipped";
    for (std::size_t i = 1; i < nodes.size(); ++i) EXPECT_EQ(nodes[i].parent, 0u);
    // The matrix node: translation (4,5,6), scale (1,2,3), no rotation.
    expect_vec(nodes[2].translation, {4, 5, 6});
    expect_vec(nodes[2].scale, {1, 2, 3});
    EXPECT_NEAR(nodes[2].rotation.w, 1.0f, 1e-6f);
}

TEST_F(GltfFeatures, LightsFromKhrLightsPunctual) {
    const auto& nodes = scene().nodes;
    ASSERT_TRUE(nodes[2].light);
    EXPECT_EQ(nodes[2].light->type, scene::LightType::Point);
    EXPECT_FLOAT_EQ(nodes[2].light->intensity, 4.0f);
    EXPECT_FLOAT_EQ(nodes[2].light->range, 32.0f) << "no range: where 4 cd / d^2 falls to 1/256";
    ASSERT_TRUE(nodes[3].light);
    EXPECT_EQ(nodes[3].light->type, scene::LightType::Spot);
    EXPECT_FLOAT_EQ(nodes[3].light->range, 7.0f);
    EXPECT_NEAR(nodes[3].light->spot_angle_degrees, 2.0 * 0.5 * 180.0 / std::numbers::pi, 1e-4);
    ASSERT_TRUE(nodes[4].light);
    EXPECT_EQ(nodes[4].light->type, scene::LightType::Directional);
    expect_vec(nodes[4].light->color, {1, 0.9f, 0.8f});
    EXPECT_FALSE(nodes[5].light) << "an unknown light type is left out";
    // Shadows from our extras; a light without them keeps Unity's defaults (none, 1, 0.05, 0.4).
    EXPECT_EQ(nodes[4].light->shadows, scene::ShadowMode::Soft);
    EXPECT_FLOAT_EQ(nodes[4].light->shadow_strength, 0.75f);
    EXPECT_FLOAT_EQ(nodes[4].light->shadow_bias, 0.1f);
    EXPECT_FLOAT_EQ(nodes[4].light->shadow_normal_bias, 0.2f);
    EXPECT_EQ(nodes[2].light->shadows, scene::ShadowMode::None);
    EXPECT_FLOAT_EQ(nodes[2].light->shadow_strength, 1.0f);
    EXPECT_FLOAT_EQ(nodes[2].light->shadow_bias, 0.05f);
    EXPECT_FLOAT_EQ(nodes[2].light->shadow_normal_bias, 0.4f);
    EXPECT_TRUE(has_note("type 'area' is not directional, point or spot"));
}

TEST_F(GltfFeatures, Cameras) {
    const auto& nodes = scene().nodes;
    ASSERT_TRUE(nodes[2].camera);
    EXPECT_NEAR(nodes[2].camera->fov_y_degrees, 0.8 * 180.0 / std::numbers::pi, 1e-4);
    EXPECT_FLOAT_EQ(nodes[2].camera->near_plane, 0.1f);
    EXPECT_FLOAT_EQ(nodes[2].camera->far_plane, 50.0f);
    ASSERT_TRUE(nodes[3].camera);
    EXPECT_TRUE(nodes[3].camera->orthographic);
    EXPECT_FLOAT_EQ(nodes[3].camera->ortho_size, 3.0f);
    EXPECT_FLOAT_EQ(nodes[3].camera->far_plane, 20.0f);
    ASSERT_TRUE(nodes[4].camera);
    EXPECT_GT(nodes[4].camera->far_plane, 1000.0f - 1e-3f) << "an infinite far plane becomes a far one";
}

TEST_F(GltfFeatures, ShadowAndDecalSwitchesFromMeshNodeExtras) {
    const auto& nodes = scene().nodes;
    EXPECT_FALSE(nodes[1].cast_shadows);
    EXPECT_FALSE(nodes[1].receive_shadows);
    EXPECT_FALSE(nodes[1].receive_decals);
    EXPECT_TRUE(nodes[6].cast_shadows) << "all default to true";
    EXPECT_TRUE(nodes[6].receive_shadows);
    EXPECT_TRUE(nodes[6].receive_decals);
}

TEST_F(GltfFeatures, ReflectionProbeFromNodeExtras) {
    const auto& probe = scene().nodes[3].probe;
    ASSERT_TRUE(probe);
    expect_vec(probe->box_size, {4, 5, 6});
    expect_vec(probe->center_offset, {0, 1, 0});
    EXPECT_EQ(probe->importance, 3);
    EXPECT_FLOAT_EQ(probe->blend_distance, 0.5f);
    EXPECT_TRUE(probe->box_projection);
}

TEST_F(GltfFeatures, EnvironmentFromTheSceneOverridesTheAsset) {
    const assets::EnvironmentAsset& e = scene().environment;
    expect_vec(e.ambient, {0.2f, 0.4f, 0.6f}); // the scene's colour times its intensity
    expect_vec(e.sky_zenith, {0, 0, 1});
    expect_vec(e.sky_horizon, {0.5f, 0.5f, 0.5f}); // from the asset's extras
    expect_vec(e.ground, assets::EnvironmentAsset{}.ground);
    EXPECT_FLOAT_EQ(e.reflection_intensity, 0.25f);
    EXPECT_FALSE(e.ambient_from_sky) << "Unity's \"Color\" source unless the file says \"skybox\"";
}

} // namespace
} // namespace engine::testing::gltf
