// Our decal extras (assets/README.md): a node's extras.decal becomes NodeAsset::decal, its textures
// made as a material's are (the albedo sRGB, the normal map linear, one glTF texture used both ways
// made once in each colour space); a mesh node's extras.receiveDecals is its renderer switch.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/assets/gltf_loader.hpp"
#include "engine/assets/image_io.hpp"
#include "gltf_test_files.hpp"

namespace engine::testing::gltf {
namespace {

namespace fs = std::filesystem;

// Textures 0 and 1 show the same image through different samplers. Material 0 samples texture 0 as
// colour; node 0's decal has every field, node 1's only its colour, node 2's uses texture 0 as its
// normal map (texture 0 in both colour spaces) and texture 1 as its albedo.
Json decal_document() {
    Json doc;
    doc["asset"] = {{"version", "2.0"}};
    doc["images"] = {{{"uri", "ring.png"}, {"name", "ring"}}};
    doc["samplers"] = {{{"wrapS", 33071}, {"wrapT", 33071}}};
    doc["textures"] = {{{"source", 0}}, {{"source", 0}, {"sampler", 0}}};
    doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    doc["nodes"] = {
        {{"name", "every field"},
         {"translation", {1, 0, 2}},
         {"scale", {2, 0.5, 2}},
         {"extras",
          {{"decal",
            {{"color", {0.5, 0.25, 1, 0.75}},
             {"texture", 0},
             {"normalTexture", 1},
             {"opacity", 0.5},
             {"angleFade", {30, 60}}}}}}},
        {{"name", "colour only"}, {"extras", {{"decal", {{"color", {1, 0, 0, 1}}}}}}},
        {{"name", "both ways"},
         {"extras", {{"decal", {{"color", {1, 1, 1, 1}}, {"texture", 1}, {"normalTexture", 0}}}}}},
        {{"name", "no decal"}},
    };
    doc["scenes"] = {{{"nodes", {0, 1, 2, 3}}}};
    return doc;
}

class GltfDecals : public ::testing::Test {
protected:
    void SetUp() override {
        const std::string name =
            std::string("decals_") + ::testing::UnitTest::GetInstance()->current_test_info()->name();
        const std::string path = write_gltf_case(name, decal_document());
        assets::RgbaImage ring{2, 2, {255, 255, 255, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 0}};
        assets::write_png((fs::path(path).parent_path() / "ring.png").string(), ring);
        scene_ = assets::load_gltf(path);
    }
    const assets::NodeAsset& node(const std::string& name) const {
        for (const assets::NodeAsset& n : scene_.nodes) {
            if (n.name == name) return n;
        }
        ADD_FAILURE() << "no node " << name;
        return scene_.nodes.front();
    }
    const assets::TextureAsset& texture(scene::TextureHandle handle) const {
        EXPECT_TRUE(handle.valid());
        EXPECT_LT(handle.id, scene_.textures.size());
        return scene_.textures.at(handle.id);
    }

    assets::SceneAsset scene_;
};

TEST_F(GltfDecals, EveryField) {
    const assets::NodeAsset& n = node("every field");
    ASSERT_TRUE(n.decal);
    const scene::Decal& decal = *n.decal;
    EXPECT_EQ(decal.color, glm::vec4(0.5f, 0.25f, 1.0f, 0.75f)) << "linear, as the file has it";
    EXPECT_FLOAT_EQ(decal.opacity, 0.5f);
    EXPECT_EQ(decal.angle_fade, glm::vec2(30.0f, 60.0f));
    EXPECT_TRUE(texture(decal.albedo_texture).srgb) << "the albedo is colour data";
    EXPECT_FALSE(texture(decal.normal_map).srgb) << "the normal map is not";
    EXPECT_EQ(decal.albedo_texture.id, scene_.materials[0].albedo_texture.id)
        << "texture 0 as colour, for the material and the decal alike: one TextureAsset";
    EXPECT_EQ(texture(decal.normal_map).wrap_u, assets::TextureWrap::ClampToEdge) << "texture 1's sampler";
    EXPECT_EQ(texture(decal.albedo_texture).name, "ring");
    EXPECT_EQ(n.translation, glm::vec3(1.0f, 0.0f, 2.0f)) << "the box is the node's";
    EXPECT_EQ(n.scale, glm::vec3(2.0f, 0.5f, 2.0f));
}

TEST_F(GltfDecals, OnlyTheColourTakesTheDefaults) {
    const assets::NodeAsset& n = node("colour only");
    ASSERT_TRUE(n.decal);
    const scene::Decal defaults;
    EXPECT_EQ(n.decal->color, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    EXPECT_FALSE(n.decal->albedo_texture.valid());
    EXPECT_FALSE(n.decal->normal_map.valid());
    EXPECT_EQ(n.decal->opacity, defaults.opacity);
    EXPECT_EQ(n.decal->angle_fade, defaults.angle_fade);
    EXPECT_FALSE(node("no decal").decal);
}

TEST_F(GltfDecals, ATextureUsedInBothColourSpacesIsMadeInEach) {
    ASSERT_EQ(scene_.textures.size(), 4u) << "textures 0 and 1, each as colour and as data";
    const scene::Decal& decal = *node("both ways").decal;
    EXPECT_TRUE(texture(decal.albedo_texture).srgb);
    EXPECT_FALSE(texture(decal.normal_map).srgb);
    EXPECT_NE(decal.normal_map.id, scene_.materials[0].albedo_texture.id) << "texture 0, but linear";
    EXPECT_NE(decal.albedo_texture.id, node("every field").decal->normal_map.id) << "texture 1, but sRGB";
    EXPECT_EQ(texture(decal.normal_map).mips.front().pixels, texture(decal.albedo_texture).mips.front().pixels)
        << "the one image";
}

} // namespace
} // namespace engine::testing::gltf
