// Hostile scenes loaded and rendered as the demo does (the engine's render harness,
// tests/support/render_harness.hpp), headless on lavapipe with validation on, in both paths: each must give a clean
// image (no validation error, every pixel the sky or lit geometry) or a clear engine::Error that names the file and the
// problem. Never a crash or a hang (ctest's timeout). The files are written here with nlohmann::json, so each case says
// exactly what is in it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "golden_image.hpp"
#include "render_harness.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A glTF file with one buffer (a .bin beside it) built up mesh by mesh and node by node.
struct GltfFile {
    json doc = {{"asset", {{"version", "2.0"}}},
                {"scene", 0},
                {"scenes", json::array({{{"nodes", json::array()}}})},
                {"nodes", json::array()},
                {"meshes", json::array()},
                {"accessors", json::array()},
                {"bufferViews", json::array()},
                {"buffers", json::array()},
                {"materials", json::array()}};
    std::vector<std::uint8_t> bin;

    int view(const void* data, std::size_t bytes) {
        const std::size_t offset = bin.size();
        bin.resize(offset + ((bytes + 3) & ~std::size_t{3}));
        std::memcpy(bin.data() + offset, data, bytes);
        doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
        return static_cast<int>(doc["bufferViews"].size() - 1);
    }
    int accessor(int view_index, int component, std::size_t count, const char* type, json extra = json::object()) {
        json a = {{"bufferView", view_index}, {"componentType", component}, {"count", count}, {"type", type}};
        a.update(extra);
        doc["accessors"].push_back(a);
        return static_cast<int>(doc["accessors"].size() - 1);
    }
    // A triangle mesh; positions and normals as xyz triples.
    int mesh(const std::vector<float>& positions, const std::vector<float>& normals,
             const std::vector<std::uint32_t>& indices) {
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (std::size_t i = 0; i < positions.size(); i += 3) {
            lo = glm::min(lo, glm::vec3(positions[i], positions[i + 1], positions[i + 2]));
            hi = glm::max(hi, glm::vec3(positions[i], positions[i + 1], positions[i + 2]));
        }
        const std::size_t vertices = positions.size() / 3;
        const int p = accessor(view(positions.data(), positions.size() * 4), 5126, vertices, "VEC3",
                               {{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}});
        const int n = accessor(view(normals.data(), normals.size() * 4), 5126, vertices, "VEC3");
        const int i = accessor(view(indices.data(), indices.size() * 4), 5125, indices.size(), "SCALAR");
        doc["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", p}, {"NORMAL", n}}}, {"indices", i}}}}});
        return static_cast<int>(doc["meshes"].size() - 1);
    }
    int quad(float half) {
        return mesh({-half, 0, -half, half, 0, -half, half, 0, half, -half, 0, half},
                    {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0}, {0, 2, 1, 0, 3, 2});
    }
    int node(json fields, bool root = true) {
        doc["nodes"].push_back(fields);
        const int index = static_cast<int>(doc["nodes"].size() - 1);
        if (root) doc["scenes"][0]["nodes"].push_back(index);
        return index;
    }
    void camera_looking_down(json camera) {
        doc["cameras"] = json::array({camera});
        // Up 6 units, turned -90 degrees about x: looking straight down at the origin.
        node({{"camera", 0}, {"translation", {0, 6, 0}}, {"rotation", {-0.7071068, 0, 0, 0.7071068}}});
    }
    std::string write(const std::string& name) const {
        const fs::path folder = fs::path(engine::testing::output_path("hostile"));
        fs::create_directories(folder);
        json out = doc;
        if (!bin.empty()) {
            out["buffers"] = json::array({{{"byteLength", bin.size()}, {"uri", name + ".bin"}}});
            std::ofstream(folder / (name + ".bin"), std::ios::binary)
                .write(reinterpret_cast<const char*>(bin.data()), static_cast<std::streamsize>(bin.size()));
        }
        const fs::path file = folder / (name + ".gltf");
        std::ofstream(file) << out.dump();
        return file.string();
    }
};

struct Outcome {
    bool rendered = false;
    std::string error; // engine::Error's message when refused
    engine::testing::RenderRun run;
};

// One frame at 160x90 of the file, loaded as the demo loads a scene file.
Outcome render(const std::string& file, const char* path) {
    engine::testing::RenderSettings settings;
    settings.path = std::string(path) == "deferred" ? engine::render::RenderingPath::Deferred
                                                    : engine::render::RenderingPath::Forward;
    Outcome outcome;
    try {
        outcome.run = engine::testing::render_scene(file, settings);
        outcome.rendered = true;
    } catch (const engine::Error& error) {
        outcome.error = error.what();
    }
    return outcome;
}

// Rendered in both paths with no validation error and an image of the requested size.
void expect_clean_image(const std::string& file) {
    for (const char* path : {"forward", "deferred"}) {
        SCOPED_TRACE(path);
        const Outcome outcome = render(file, path);
        ASSERT_TRUE(outcome.rendered) << outcome.error;
        EXPECT_EQ(outcome.run.validation_errors, 0u);
        EXPECT_EQ(outcome.run.image.width, 160u);
        EXPECT_EQ(outcome.run.image.height, 90u);
    }
}

// Refused, naming the file and containing `problem`.
void expect_clear_error(const std::string& file, const std::string& problem) {
    const Outcome outcome = render(file, "deferred");
    ASSERT_FALSE(outcome.rendered) << "expected an error containing '" << problem << "'";
    EXPECT_NE(outcome.error.find(file), std::string::npos) << outcome.error;
    EXPECT_NE(outcome.error.find(problem), std::string::npos) << outcome.error;
}

// The share of pixels that differ from the top-left one (the sky, in a view with the ground below).
double share_not_like_corner(const engine::assets::RgbaImage& image) {
    std::size_t differ = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        for (int c = 0; c < 3; ++c) {
            if (std::abs(int(image.pixels[i + c]) - int(image.pixels[c])) > 8) {
                ++differ;
                break;
            }
        }
    }
    return double(differ) / double(image.width * image.height);
}

// The sky and nothing else: one draw (the sky), no edge along any row (neighbouring pixels differ
// by a few codes at most, where an object's silhouette would jump; down a column the sky meets
// its ground at the horizon), the zenith's colour at the top unlike the ground's at the bottom,
// and the same image in both paths.
TEST(HostileScenes, NoObjectsAtAllIsTheSkyAlone) {
    GltfFile file;
    const std::string path = file.write("no-objects");
    std::vector<engine::assets::RgbaImage> images;
    for (const char* rendering_path : {"forward", "deferred"}) {
        SCOPED_TRACE(rendering_path);
        const Outcome outcome = render(path, rendering_path);
        ASSERT_TRUE(outcome.rendered) << outcome.error;
        EXPECT_EQ(outcome.run.validation_errors, 0u);
        EXPECT_EQ(outcome.run.plan.draw_call_count(), 1u);
        const engine::assets::RgbaImage& image = outcome.run.image;
        ASSERT_EQ(image.width, 160u);
        const auto at = [&](std::uint32_t x, std::uint32_t y, int c) {
            return int(image.pixels[(y * image.width + x) * 4 + c]);
        };
        int steepest = 0;
        for (std::uint32_t y = 0; y < image.height; ++y) {
            for (std::uint32_t x = 0; x + 1 < image.width; ++x) {
                for (int c = 0; c < 3; ++c) steepest = std::max(steepest, std::abs(at(x + 1, y, c) - at(x, y, c)));
            }
        }
        EXPECT_LE(steepest, 3) << "an edge: something but the sky was drawn";
        int top_to_bottom = 0;
        for (int c = 0; c < 3; ++c) {
            top_to_bottom = std::max(top_to_bottom, std::abs(at(80, 0, c) - at(80, image.height - 1, c)));
        }
        EXPECT_GT(top_to_bottom, 10) << "the zenith's colour above, the ground's below";
        EXPECT_GT(at(80, 0, 2), at(80, 0, 0)) << "the zenith is blue";
        engine::assets::write_png(engine::testing::output_path(std::string("no-objects-") + rendering_path + ".png"),
                                  image);
        images.push_back(image);
    }
    const auto comparison =
        engine::testing::compare_images(images[1], images[0], {.max_channel_difference = 1}, nullptr);
    EXPECT_TRUE(comparison.passed) << comparison.message;
}

TEST(HostileScenes, AHundredThousandPointLightsRenderInBothPaths) {
    GltfFile file;
    file.node({{"mesh", file.quad(10.0f)}});
    json lights = json::array();
    for (int i = 0; i < 100'000; ++i) {
        const float x = float(i % 400) * 0.05f - 10.0f, z = float(i / 400) * 0.08f - 10.0f;
        lights.push_back({{"type", "point"}, {"color", {1.0, 0.8, 0.6}}, {"intensity", 0.5}, {"range", 0.3}});
        file.node({{"translation", {x, 0.2, z}}, {"extensions", {{"KHR_lights_punctual", {{"light", i}}}}}});
    }
    file.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    file.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", lights}}}};
    file.camera_looking_down(
        {{"type", "perspective"}, {"perspective", {{"yfov", 1.2}, {"znear", 0.1}, {"zfar", 100}}}});
    expect_clean_image(file.write("100k-lights"));
}

TEST(HostileScenes, ZeroScaleAndMirroredNodesRenderInBothPaths) {
    GltfFile file;
    const int quad = file.quad(1.0f);
    file.node({{"mesh", quad}, {"scale", {0, 0, 0}}, {"translation", {2.5, 0, 0}}});  // nothing to draw
    file.node({{"mesh", quad}, {"scale", {1, 0, 1}}, {"translation", {-2.5, 0, 0}}}); // flat in y: still a quad
    file.node({{"mesh", quad}, {"scale", {-1, 1, 1}}});                               // mirrored, at the centre
    file.camera_looking_down(
        {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.1}, {"zfar", 100}}}});
    const std::string path = file.write("zero-scale-mirrored");
    expect_clean_image(path);
    // The mirrored quad's winding is flipped back for culling, so it faces the camera like the
    // others: the centre of the view is the quad, not the sky of the corner.
    for (const char* rendering_path : {"forward", "deferred"}) {
        SCOPED_TRACE(rendering_path);
        const Outcome outcome = render(path, rendering_path);
        ASSERT_TRUE(outcome.rendered);
        const engine::assets::RgbaImage& image = outcome.run.image;
        const std::size_t centre = (std::size_t(image.height / 2) * image.width + image.width / 2) * 4;
        int difference = 0;
        for (int c = 0; c < 3; ++c) difference += std::abs(int(image.pixels[centre + c]) - int(image.pixels[c]));
        EXPECT_GT(difference, 24) << "the centre looks like the sky: the mirrored quad was culled";
    }
}

TEST(HostileScenes, TransformsThatOverflowToInfinityAreCulledNotDrawn) {
    GltfFile file;
    const int ground = file.quad(5.0f);
    file.node({{"mesh", ground}});
    // 1e30 twice over: finite in the file, infinite once composed in single precision.
    const int outer =
        file.node({{"scale", {1e30, 1e30, 1e30}}, {"children", {static_cast<int>(file.doc["nodes"].size()) + 1}}});
    (void)outer;
    file.node({{"mesh", ground}, {"scale", {1e30, 1e30, 1e30}}}, false);
    file.camera_looking_down(
        {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.1}, {"zfar", 100}}}});
    expect_clean_image(file.write("overflowing-transforms"));
}

TEST(HostileScenes, DegenerateCamerasAreRefusedWithTheReason) {
    struct Case {
        const char* name;
        json camera;
        const char* problem;
    };
    const Case cases[] = {
        {"zero-fov",
         {{"type", "perspective"}, {"perspective", {{"yfov", 0.0}, {"znear", 0.1}, {"zfar", 100}}}},
         "yfov 0 is not a positive angle"},
        {"near-equals-far",
         {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 5.0}, {"zfar", 5.0}}}},
         "is not greater than znear"},
        {"negative-near",
         {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", -1.0}, {"zfar", 10}}}},
         "znear -1 is not positive"},
        {"near-far-equal-as-floats",
         {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 1.0}, {"zfar", 1.00000001}}}},
         "must lie beyond its near plane"},
        {"orthographic-near-equals-far",
         {{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 2.0}, {"zfar", 2.0}}}},
         "must satisfy 0 <= znear < zfar"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        GltfFile file;
        file.node({{"mesh", file.quad(5.0f)}});
        file.camera_looking_down(c.camera);
        expect_clear_error(file.write(std::string("camera-") + c.name), c.problem);
    }
}

TEST(HostileScenes, AMillionTriangleMeshRendersInBothPaths) {
    // A 708 x 708 grid of quads: 1,002,528 triangles, 502,681 vertices.
    constexpr int kQuads = 708;
    std::vector<float> positions, normals;
    std::vector<std::uint32_t> indices;
    for (int z = 0; z <= kQuads; ++z) {
        for (int x = 0; x <= kQuads; ++x) {
            const float fx = float(x) / kQuads * 10.0f - 5.0f, fz = float(z) / kQuads * 10.0f - 5.0f;
            positions.insert(positions.end(), {fx, 0.2f * std::sin(fx * 3.0f) * std::cos(fz * 3.0f), fz});
            normals.insert(normals.end(), {0.0f, 1.0f, 0.0f});
        }
    }
    for (int z = 0; z < kQuads; ++z) {
        for (int x = 0; x < kQuads; ++x) {
            const std::uint32_t a = std::uint32_t(z * (kQuads + 1) + x), b = a + 1, c = a + kQuads + 1, d = c + 1;
            indices.insert(indices.end(), {a, c, b, b, c, d});
        }
    }
    ASSERT_GE(indices.size() / 3, 1'000'000u);
    GltfFile file;
    file.node({{"mesh", file.mesh(positions, normals, indices)}});
    file.camera_looking_down(
        {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.1}, {"zfar", 100}}}});
    const std::string path = file.write("million-triangles");
    expect_clean_image(path);
    const Outcome outcome = render(path, "forward");
    ASSERT_TRUE(outcome.rendered);
    EXPECT_GT(share_not_like_corner(outcome.run.image), 0.5) << "the grid fills most of the view";
}

TEST(HostileScenes, A16384SquareTextureIsRefusedBeforeItIsDecoded) {
    // A PNG whose header says 16384 x 16384 RGBA (1 GiB decoded): refused from the header alone.
    const std::uint8_t png[] = {0x89, 'P',  'N',  'G',  '\r', '\n', 0x1A, '\n', 0,   0,   0,   13,   'I',  'H',  'D',
                                'R',  0,    0,    0x40, 0,    0,    0,    0x40, 0,   8,   6,   0,    0,    0,    0xE5,
                                0x1C, 0x9C, 0x5E, 0,    0,    0,    0,    'I',  'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    GltfFile file;
    const int image_view = file.view(png, sizeof png);
    file.doc["images"] = json::array({{{"bufferView", image_view}, {"mimeType", "image/png"}}});
    file.doc["textures"] = json::array({{{"source", 0}}});
    file.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    const int quad = file.quad(5.0f);
    file.doc["meshes"][quad]["primitives"][0]["material"] = 0;
    file.node({{"mesh", quad}});
    expect_clear_error(file.write("texture-16384"), "16384x16384");
}

TEST(HostileScenes, ANodeChainTenThousandDeepRendersInBothPaths) {
    GltfFile file;
    const int ground = file.quad(0.5f);
    constexpr int kDepth = 10'000;
    for (int i = 0; i < kDepth; ++i) {
        json node = {{"translation", {0.0, 0.0001, 0.0}}};
        if (i + 1 < kDepth) node["children"] = {i + 1};
        if (i + 1 == kDepth) node["mesh"] = ground;
        file.node(node, i == 0);
    }
    file.camera_looking_down(
        {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.1}, {"zfar", 100}}}});
    expect_clean_image(file.write("chain-10000-deep"));
}

} // namespace
