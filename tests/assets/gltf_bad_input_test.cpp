// Hand-made broken glTF files: each is refused with an engine::Error that names the file and the
// specific problem, and none crashes, hangs or allocates what the file merely claims.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/assets/gltf_loader.hpp"
#include "gltf_test_files.hpp"

namespace engine::testing::gltf {
namespace {

namespace fs = std::filesystem;

// A triangle in the XY plane: positions in bufferView 0 (36 bytes), u16 indices in bufferView 1.
std::vector<std::uint8_t> triangle_bytes(std::initializer_list<std::uint16_t> indices = {0, 1, 2}) {
    std::vector<std::uint8_t> bytes;
    append<float>(bytes, {0, 0, 0, 1, 0, 0, 0, 1, 0});
    append<std::uint16_t>(bytes, indices);
    append<std::uint16_t>(bytes, {0});
    return bytes;
}

Json triangle(const std::vector<std::uint8_t>& bytes = triangle_bytes()) {
    return {
        {"asset", {{"version", "2.0"}}},
        {"buffers", {{{"byteLength", bytes.size()}, {"uri", data_uri(bytes)}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
          {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}}},
        {"accessors",
         {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
          {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
        {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"scenes", {{{"nodes", {0}}}}},
    };
}

// The file is refused, and the message names it and contains `problem`.
void expect_refused(const std::string& path, const std::string& problem, const assets::GltfLimits& limits = {}) {
    const std::string message = load_error(path, limits);
    const std::string file = fs::path(path).filename().string();
    EXPECT_NE(message.find(file), std::string::npos) << "the message does not name " << file << ": " << message;
    EXPECT_NE(message.find(problem), std::string::npos) << "expected \"" << problem << "\" in: " << message;
}

TEST(GltfBadInput, TheUntouchedTriangleLoads) {
    const assets::SceneAsset scene = assets::load_gltf(write_gltf_case("triangle", triangle()));
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].data.indices.size(), 3u);
}

TEST(GltfBadInput, AccessorPastItsBufferView) {
    Json doc = triangle();
    doc["accessors"][0]["count"] = 4;
    expect_refused(write_gltf_case("accessor_past_view", doc),
                   "accessor 0 (POSITION of mesh 0 primitive 0) reads past the end of bufferView 0 (needs 48 bytes, "
                   "the view has 36)");
}

TEST(GltfBadInput, NegativeEnvironmentIntensities) {
    for (const char* key : {"ambientIntensity", "reflectionIntensity"}) {
        Json doc = triangle();
        doc["scenes"][0]["extras"] = {{key, -1}};
        expect_refused(write_gltf_case(std::string("negative_") + key, doc),
                       std::string(".") + key + " must be a number >= 0");
    }
}

TEST(GltfBadInput, AnUnknownAmbientSource) {
    for (const Json& source : {Json("sun"), Json(3)}) {
        Json doc = triangle();
        doc["scenes"][0]["extras"] = {{"ambientSource", source}};
        expect_refused(write_gltf_case("ambient_source_" + source.dump(), doc),
                       "scene 0 extras.ambientSource must be \"color\" or \"skybox\"");
    }
}

TEST(GltfBadInput, BadShadowExtras) {
    const auto with_light = [](const Json& extras) {
        Json doc = triangle();
        doc["extensionsUsed"] = {"KHR_lights_punctual"};
        doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "directional"}, {"extras", extras}}};
        doc["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
        doc["scenes"][0]["nodes"].push_back(1);
        return doc;
    };
    expect_refused(write_gltf_case("bad_shadow_mode", with_light({{"shadows", "blurry"}})),
                   "KHR_lights_punctual light 0: extras.shadows must be \"none\", \"hard\" or \"soft\"");
    expect_refused(write_gltf_case("bad_shadow_mode_type", with_light({{"shadows", 1}})), "extras.shadows must be");
    expect_refused(write_gltf_case("bad_shadow_strength", with_light({{"shadowStrength", 1.5}})),
                   "extras.shadowStrength must be a number in 0..1");
    expect_refused(write_gltf_case("bad_shadow_bias", with_light({{"shadowBias", -1}})),
                   "extras.shadowBias must be a number in 0..10");
    expect_refused(write_gltf_case("bad_shadow_normal_bias", with_light({{"shadowNormalBias", "a lot"}})),
                   "extras.shadowNormalBias must be a number in 0..10");
    Json doc = triangle();
    doc["nodes"][0]["extras"] = {{"castShadows", "yes"}};
    expect_refused(write_gltf_case("bad_cast_shadows", doc), "node 0: extras.castShadows must be true or false");
    doc["nodes"][0]["extras"] = {{"receiveShadows", 0}};
    expect_refused(write_gltf_case("bad_receive_shadows", doc), "extras.receiveShadows must be true or false");
}

TEST(GltfBadInput, BadDecalExtras) {
    // Node 1 holds the decal; the file has one texture.
    const auto with_decal = [](const Json& decal) {
        Json doc = triangle();
        doc["textures"] = {{{"source", 0}}};
        doc["images"] = {{{"uri", "unused.png"}}};
        doc["nodes"].push_back({{"extras", {{"decal", decal}}}});
        doc["scenes"][0]["nodes"].push_back(1);
        return doc;
    };
    const Json white = {1, 1, 1, 1};
    expect_refused(write_gltf_case("decal_opacity", with_decal({{"color", white}, {"opacity", 2}})),
                   "node 1: extras.decal: opacity must be within 0..1");
    expect_refused(write_gltf_case("decal_opacity_type", with_decal({{"color", white}, {"opacity", "half"}})),
                   "node 1: extras.decal.opacity must be a number in 0..1");
    expect_refused(write_gltf_case("decal_angle_fade", with_decal({{"color", white}, {"angleFade", {90, 10}}})),
                   "node 1: extras.decal: angleFade must be [start, end] in degrees with 0 <= start <= end <= 180");
    expect_refused(write_gltf_case("decal_angle_fade_past", with_decal({{"color", white}, {"angleFade", {0, 200}}})),
                   "node 1: extras.decal: angleFade must be");
    expect_refused(write_gltf_case("decal_angle_fade_type", with_decal({{"color", white}, {"angleFade", {10}}})),
                   "node 1: extras.decal.angleFade must be 2 numbers ([start, end] in degrees)");
    expect_refused(write_gltf_case("decal_texture", with_decal({{"color", white}, {"texture", 1}})),
                   "node 1: extras.decal.texture: texture 1 does not exist");
    expect_refused(write_gltf_case("decal_normal_texture", with_decal({{"color", white}, {"normalTexture", 7}})),
                   "node 1: extras.decal.normalTexture: texture 7 does not exist");
    expect_refused(write_gltf_case("decal_texture_negative", with_decal({{"color", white}, {"texture", -1}})),
                   "node 1: extras.decal.texture must be a texture index (an integer >= 0)");
    expect_refused(write_gltf_case("decal_texture_type", with_decal({{"color", white}, {"normalTexture", 0.5}})),
                   "node 1: extras.decal.normalTexture must be a texture index");
    int case_number = 0;
    for (const Json& color : {Json{1, 1, 1}, Json{1, 1, 1, 1, 1}, Json{1, "1", 1, 1}, Json("white"), Json(1)}) {
        expect_refused(write_gltf_case("decal_color_" + std::to_string(case_number++), with_decal({{"color", color}})),
                       "node 1: extras.decal.color must be 4 numbers (linear RGBA)");
    }
    expect_refused(write_gltf_case("decal_color_negative", with_decal({{"color", {1, -1, 1, 1}}})),
                   "node 1: extras.decal: color must be four finite values of at least 0");
    expect_refused(write_gltf_case("decal_no_color", with_decal({{"opacity", 0.5}})),
                   "node 1: extras.decal.color is missing");
    expect_refused(write_gltf_case("decal_not_an_object", with_decal(true)), "node 1: extras.decal is not an object");
    Json doc = triangle();
    doc["nodes"][0]["extras"] = {{"receiveDecals", "no"}};
    expect_refused(write_gltf_case("bad_receive_decals", doc), "node 0: extras.receiveDecals must be true or false");
}

TEST(GltfBadInput, AccessorOffsetPastItsBufferView) {
    Json doc = triangle();
    doc["accessors"][0]["byteOffset"] = 4;
    expect_refused(write_gltf_case("accessor_offset_past_view", doc), "reads past the end of bufferView 0");
}

TEST(GltfBadInput, BufferViewPastItsBuffer) {
    Json doc = triangle();
    doc["bufferViews"][0]["byteLength"] = 100;
    expect_refused(write_gltf_case("view_past_buffer", doc), "bufferView 0 reads past the end of buffer 0");
}

TEST(GltfBadInput, StrideSmallerThanTheElement) {
    Json doc = triangle();
    doc["bufferViews"][0]["byteStride"] = 8;
    expect_refused(write_gltf_case("stride_too_small", doc),
                   "bufferView 0 has byteStride 8, smaller than the accessor's 12-byte elements");
}

TEST(GltfBadInput, StrideNotAMultipleOfFourOrTooLarge) {
    Json doc = triangle();
    doc["bufferViews"][0]["byteStride"] = 14;
    expect_refused(write_gltf_case("stride_unaligned", doc),
                   "bufferView 0: byteStride 14 is not a multiple of 4 between 4 and 252");
    doc["bufferViews"][0]["byteStride"] = 256;
    expect_refused(write_gltf_case("stride_too_large", doc), "byteStride 256 is not a multiple of 4 between 4 and 252");
}

TEST(GltfBadInput, MisalignedAccessorOffset) {
    Json doc = triangle();
    doc["bufferViews"][0]["byteLength"] = 40;
    doc["accessors"][0]["byteOffset"] = 2;
    expect_refused(write_gltf_case("misaligned_offset", doc),
                   "its data starts at byte 2 of its buffer, which is not a multiple of its 4-byte components");
}

TEST(GltfBadInput, IndexPastTheVertices) {
    expect_refused(
        write_gltf_case("index_out_of_range", triangle(triangle_bytes({0, 1, 7}))),
        "accessor 1 (indices of mesh 0 primitive 0): element 2 is vertex 7, but the primitive has 3 vertices");
}

TEST(GltfBadInput, IndicesThatAreNotUnsignedIntegers) {
    Json doc = triangle();
    doc["accessors"][1]["componentType"] = 5126;
    expect_refused(write_gltf_case("float_indices", doc), "must be SCALAR unsigned bytes, shorts or ints");
}

TEST(GltfBadInput, AttributeOfTheWrongType) {
    Json doc = triangle();
    doc["accessors"][0]["type"] = "VEC2";
    expect_refused(write_gltf_case("position_vec2", doc), "is VEC2; POSITION must be VEC3");
}

TEST(GltfBadInput, NodeLoop) {
    Json doc = triangle();
    doc["nodes"] = {{{"children", {1}}}, {{"children", {2}}}, {{"children", {0}}, {"mesh", 0}}};
    doc["scenes"] = {{{"nodes", Json::array()}}};
    expect_refused(write_gltf_case("node_loop", doc),
                   "node loop: node 0 -> node 1 -> node 2 -> node 0 (each is the parent of the next)");
}

TEST(GltfBadInput, NodeThatIsItsOwnChild) {
    Json doc = triangle();
    doc["nodes"] = {{{"children", {0}}, {"mesh", 0}}};
    expect_refused(write_gltf_case("self_child", doc), "node loop: node 0 -> node 0");
}

// Shared children are instances (the CubeScaledInstances sample relies on it): each parent gets its
// own copy. Refusing them is what happens when the copies would multiply past GltfLimits::max_nodes.
TEST(GltfBadInput, ANodeWithTwoParentsIsCopiedUnderEach) {
    Json doc = triangle();
    doc["nodes"] = {{{"children", {2}}, {"translation", {1, 0, 0}}},
                    {{"children", {2}}, {"translation", {-1, 0, 0}}},
                    {{"mesh", 0}}};
    doc["scenes"] = {{{"nodes", {0, 1}}}};
    const assets::SceneAsset scene = assets::load_gltf(write_gltf_case("two_parents", doc));
    ASSERT_EQ(scene.nodes.size(), 4u);
    EXPECT_EQ(scene.nodes[1].parent, 0u);
    EXPECT_EQ(scene.nodes[3].parent, 2u);
    EXPECT_EQ(scene.nodes[1].meshes, scene.nodes[3].meshes);
    ASSERT_FALSE(scene.notes.empty());
    EXPECT_NE(scene.notes[0].find("node 2 has 2 parents"), std::string::npos) << scene.notes[0];
}

TEST(GltfBadInput, SharedNodesThatWouldMultiplyWithoutBoundAreRefused) {
    // Each level lists the next twice: 2^40 copies if they were all made.
    Json doc = triangle();
    doc["nodes"] = Json::array();
    for (int i = 0; i < 40; ++i) doc["nodes"].push_back({{"children", {i + 1, i + 1}}});
    doc["nodes"].push_back({{"mesh", 0}});
    doc["scenes"] = {{{"nodes", {0}}}};
    expect_refused(write_gltf_case("node_bomb", doc),
                   "the node hierarchy has more than 262144 nodes once nodes shared by several parents are copied");
}

TEST(GltfBadInput, SceneRootThatIsAChild) {
    Json doc = triangle();
    doc["nodes"] = {{{"children", {1}}}, {{"mesh", 0}}};
    doc["scenes"] = {{{"nodes", {0, 1}}}};
    expect_refused(write_gltf_case("root_is_child", doc),
                   "scene 0 lists node 1 as a root, but it is a child of node 0");
}

TEST(GltfBadInput, UriEscapingTheAssetFolder) {
    Json doc = triangle();
    for (const char* uri : {"../../etc/passwd", "sub/../../x.bin", "%2e%2e/x.bin", "..\\x.bin"}) {
        doc["buffers"][0]["uri"] = uri;
        expect_refused(write_gltf_case("uri_escapes", doc),
                       "buffer 0: uri '" + std::string(uri) + "' leaves the asset's folder");
    }
}

TEST(GltfBadInput, AbsoluteUri) {
    Json doc = triangle();
    doc["buffers"][0]["uri"] = "/etc/passwd";
    expect_refused(
        write_gltf_case("uri_absolute", doc),
        "buffer 0: uri '/etc/passwd' is an absolute path; only paths relative to the asset's folder are read");
    doc["buffers"][0]["uri"] = "file:///etc/passwd";
    expect_refused(write_gltf_case("uri_scheme", doc), "buffer 0: uri 'file:///etc/passwd' uses the scheme 'file:'");
}

TEST(GltfBadInput, UriIsNeverShellExpanded) {
    // The default file hooks of older tinygltf versions ran wordexp on URIs.
    Json doc = triangle();
    doc["buffers"][0]["uri"] = "$(touch pwned).bin";
    const std::string path = write_gltf_case("uri_shell", doc);
    expect_refused(path, "buffer 0: file '$(touch pwned).bin' does not exist");
    EXPECT_FALSE(fs::exists("pwned"));
    EXPECT_FALSE(fs::exists(fs::path(path).parent_path() / "pwned"));
}

TEST(GltfBadInput, SymbolicLinkOutOfTheFolder) {
    Json doc = triangle();
    doc["buffers"][0]["uri"] = "link.bin";
    const std::string path = write_gltf_case("uri_symlink", doc);
    const fs::path outside = fs::path(path).parent_path().parent_path() / "outside.bin";
    write_bytes(outside, triangle_bytes());
    fs::create_symlink(outside, fs::path(path).parent_path() / "link.bin");
    expect_refused(path, "buffer 0: uri 'link.bin' resolves outside the asset's folder");
}

TEST(GltfBadInput, MissingBufferFileIsNamed) {
    Json doc = triangle();
    doc["buffers"][0]["uri"] = "missing.bin";
    expect_refused(write_gltf_case("missing_file", doc), "buffer 0: file 'missing.bin' does not exist");
}

TEST(GltfBadInput, BufferFileShorterThanItsByteLength) {
    Json doc = triangle();
    doc["buffers"][0]["uri"] = "short.bin";
    doc["buffers"][0]["byteLength"] = 4000;
    const std::string path = write_gltf_case("short_file", doc);
    write_bytes(fs::path(path).parent_path() / "short.bin", triangle_bytes());
    expect_refused(path, "buffer 0: byteLength is 4000, but its data has only 44 bytes");
}

TEST(GltfBadInput, InvalidBase64) {
    Json doc = triangle();
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAA@AAA";
    expect_refused(write_gltf_case("bad_base64", doc), "buffer 0: the data: URI is not valid base64");
}

TEST(GltfBadInput, GlbChunkLongerThanTheFile) {
    const std::string json = triangle().dump();
    std::vector<std::uint8_t> bytes = glb_bytes(json, {});
    bytes[12] = 0xE8; // JSON chunk length 1000 (0x3E8)
    bytes[13] = 0x03;
    bytes[14] = bytes[15] = 0;
    const fs::path path = case_folder("glb_chunk_length") / "glb_chunk_length.glb";
    write_bytes(path, bytes);
    expect_refused(path.string(), "GLB chunk 0 length 1000 runs past the end of the file");
}

TEST(GltfBadInput, GlbBinChunkLongerThanTheFile) {
    const std::vector<std::uint8_t> bin = triangle_bytes();
    Json doc = triangle();
    doc["buffers"][0].erase("uri");
    std::vector<std::uint8_t> bytes = glb_bytes(doc.dump(), bin);
    const std::size_t bin_header = bytes.size() - bin.size() - 8;
    bytes[bin_header] = 52; // 8 bytes more than there are: the length tinygltf 2.7 would read past
    const fs::path path = case_folder("glb_bin_length") / "glb_bin_length.glb";
    write_bytes(path, bytes);
    expect_refused(path.string(), "GLB chunk 1 length 52 runs past the end of the file (44 bytes left)");
}

TEST(GltfBadInput, GlbLengthFieldLargerThanTheFile) {
    std::vector<std::uint8_t> bytes = glb_bytes(triangle().dump(), {});
    bytes[9] = 0x7F;
    const fs::path path = case_folder("glb_length") / "glb_length.glb";
    write_bytes(path, bytes);
    expect_refused(path.string(), "GLB header says the file is");
}

TEST(GltfBadInput, GlbWithoutTheMagic) {
    const fs::path path = case_folder("glb_magic") / "glb_magic.glb";
    write_bytes(path, std::vector<std::uint8_t>(64, 'x'));
    expect_refused(path.string(), "not a GLB file: it does not start with the magic 'glTF'");
}

class DracoBox : public ::testing::Test {
protected:
    void SetUp() override {
        std::tie(json_, bin_) = read_glb(source_path("tests/data/models/Box/glTF_Binary/Box_Draco.glb"));
    }

    std::string write(const std::string& name) {
        const fs::path path = case_folder(name) / (name + ".glb");
        write_bytes(path, glb_bytes(json_.dump(), bin_));
        return path.string();
    }

    Json& draco() { return json_["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]; }

    Json json_;
    std::vector<std::uint8_t> bin_;
};

TEST_F(DracoBox, LoadsWhenRewritten) {
    const assets::SceneAsset scene = assets::load_gltf(write("draco_box"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].data.indices.size(), 36u);
}

TEST_F(DracoBox, AttributeIdNotInTheCompressedData) {
    draco()["attributes"]["NORMAL"] = 7;
    expect_refused(write("draco_bad_id"),
                   "mesh 0 primitive 0: KHR_draco_mesh_compression: attribute NORMAL has Draco id 7, "
                   "which the compressed data does not contain");
}

TEST_F(DracoBox, BufferViewThatDoesNotExist) {
    draco()["bufferView"] = 9;
    expect_refused(write("draco_bad_view"), "KHR_draco_mesh_compression: bufferView 9 does not exist");
}

TEST_F(DracoBox, AccessorCountsThatDisagreeWithTheDecodedMesh) {
    json_["accessors"][1]["count"] = 25;
    expect_refused(write("draco_bad_count"),
                   "the Draco data has 24 points, but accessor 1 (POSITION of mesh 0 primitive 0) "
                   "says 25");
    json_["accessors"][1]["count"] = 24;
    json_["accessors"][0]["count"] = 30;
    expect_refused(write("draco_bad_index_count"), "the Draco data has 12 triangles (36 indices), but accessor 0");
}

TEST_F(DracoBox, AttributeWithTheWrongComponentCount) {
    json_["accessors"][2]["type"] = "VEC2";
    expect_refused(write("draco_bad_type"), "is VEC2; NORMAL must be VEC3");
}

TEST_F(DracoBox, CorruptCompressedData) {
    for (std::size_t i = 16; i < 152; ++i) bin_[i] = static_cast<std::uint8_t>(i * 37);
    const std::string message = load_error(write("draco_corrupt"));
    EXPECT_NE(message.find("draco_corrupt.glb"), std::string::npos) << message;
    EXPECT_NE(message.find("KHR_draco_mesh_compression"), std::string::npos) << message;
}

TEST(GltfBadInput, HugeCountOverflowsTheByteArithmetic) {
    Json doc = triangle();
    doc["accessors"][0]["count"] = std::uint64_t{1} << 62; // times 48 bytes a vertex wraps 64 bits
    expect_refused(
        write_gltf_case("count_overflow", doc),
        "accessor 0 (POSITION of mesh 0 primitive 0): count 4611686018427387904 would decode to more than the "
        "512 MiB of vertex and index data");
    // Without the vertex cap, the wrap is still caught, and so is a count the view cannot hold.
    assets::GltfLimits unlimited;
    unlimited.max_vertex_bytes = ~std::uint64_t{0};
    expect_refused(write_gltf_case("count_overflow_unlimited", doc), "count 4611686018427387904 would decode to more",
                   unlimited);
    doc["accessors"][0]["count"] = std::uint64_t{1} << 40;
    expect_refused(
        write_gltf_case("count_past_view", doc),
        "accessor 0 (POSITION of mesh 0 primitive 0) reads past the end of bufferView 0 (needs 13194139533312 "
        "bytes, the view has 36)",
        unlimited);
}

TEST(GltfBadInput, HugeCountWithoutDataIsNotAllocated) {
    // An accessor without a bufferView is all zeros: a billion of them costs the file nothing.
    Json doc = triangle();
    doc["accessors"][0].erase("bufferView");
    doc["accessors"][0]["count"] = 1000000000;
    doc["meshes"][0]["primitives"][0].erase("indices");
    expect_refused(write_gltf_case("count_without_data", doc), "MiB of vertex and index data this loader accepts");
}

TEST(GltfBadInput, VertexDataPastTheLimit) {
    assets::GltfLimits limits;
    limits.max_vertex_bytes = 100;
    expect_refused(write_gltf_case("vertex_limit", triangle()), "more than the 100 bytes of vertex and index data",
                   limits);
}

TEST(GltfBadInput, SparseIndicesOutOfOrder) {
    std::vector<std::uint8_t> bytes = triangle_bytes();
    append<std::uint16_t>(bytes, {2, 1});
    append<float>(bytes, {5, 5, 5, 6, 6, 6});
    Json doc = triangle(bytes);
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 44}, {"byteLength", 4}});
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 24}});
    doc["accessors"][0]["sparse"] = {
        {"count", 2}, {"indices", {{"bufferView", 2}, {"componentType", 5123}}}, {"values", {{"bufferView", 3}}}};
    expect_refused(write_gltf_case("sparse_order", doc),
                   "accessor 0 (POSITION of mesh 0 primitive 0): sparse indices are not strictly increasing");
    doc["accessors"][0]["sparse"]["count"] = 3;
    expect_refused(write_gltf_case("sparse_past_view", doc), "sparse indices read past the end of bufferView 2");
}

TEST(GltfBadInput, JsonNestedTooDeep) {
    std::string extras;
    for (int i = 0; i < 100000; ++i) extras += "[";
    for (int i = 0; i < 100000; ++i) extras += "]";
    const fs::path path = case_folder("json_depth") / "json_depth.gltf";
    std::ofstream(path) << R"({"asset": {"version": "2.0", "extras": )" << extras << "}}";
    expect_refused(path.string(), "the JSON nests deeper than 64 levels");
}

TEST(GltfBadInput, JsonWithMoreValuesThanTheLimit) {
    assets::GltfLimits limits;
    limits.max_json_values = 10;
    expect_refused(write_gltf_case("json_values", triangle()), "the JSON holds more than 10 values", limits);
}

TEST(GltfBadInput, MalformedJson) {
    const fs::path path = case_folder("json_syntax") / "json_syntax.gltf";
    std::ofstream(path) << R"({"asset": {"version": "2.0"}, )";
    expect_refused(path.string(), "invalid JSON");
}

TEST(GltfBadInput, RequiredExtensionThatIsNotSupported) {
    Json doc = triangle();
    doc["extensionsRequired"] = {"EXT_meshopt_compression"};
    expect_refused(write_gltf_case("required_extension", doc),
                   "requires the extension 'EXT_meshopt_compression', which this loader does not support");
}

TEST(GltfBadInput, MissingTextureImageIsNamed) {
    Json doc = triangle();
    doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    doc["textures"] = {{{"source", 0}}};
    doc["images"] = {{{"uri", "nope.png"}}};
    doc["meshes"][0]["primitives"][0]["material"] = 0;
    expect_refused(write_gltf_case("missing_image", doc), "image 0: file 'nope.png' does not exist");
}

TEST(GltfBadInput, ImageClaimingHugeDimensionsIsNotDecoded) {
    // A PNG signature and an IHDR chunk for 17000 x 100 pixels, and nothing else.
    std::vector<std::uint8_t> png = {0x89, 'P',  'N',  'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R', 0,
                                     0,    0x42, 0x68, 0,   0,    0,    100,  8,    6, 0, 0, 0,  0,   0,   0,   0};
    Json doc = triangle();
    doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    doc["textures"] = {{{"source", 0}}};
    doc["images"] = {{{"uri", "data:image/png;base64," + base64(png)}}};
    doc["meshes"][0]["primitives"][0]["material"] = 0;
    expect_refused(write_gltf_case("image_huge", doc),
                   "image 0: the image is 17000x100, more than the 16384 pixels a side");
}

TEST(GltfBadInput, ImageThatIsNotAnImage) {
    Json doc = triangle();
    doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    doc["textures"] = {{{"source", 0}}};
    doc["images"] = {{{"uri", "data:image/png;base64," + base64(triangle_bytes())}}};
    doc["meshes"][0]["primitives"][0]["material"] = 0;
    expect_refused(write_gltf_case("image_garbage", doc), "image 0: not a PNG or JPEG image stb can read");
}

TEST(GltfBadInput, ReferencesThatDoNotExist) {
    Json doc = triangle();
    doc["meshes"][0]["primitives"][0]["material"] = 3;
    expect_refused(write_gltf_case("bad_material", doc), "mesh 0 primitive 0: material 3 does not exist");
    doc = triangle();
    doc["nodes"][0]["mesh"] = 2;
    expect_refused(write_gltf_case("bad_mesh", doc), "node 0: mesh 2 does not exist");
    doc = triangle();
    doc["accessors"][0]["bufferView"] = 5;
    expect_refused(write_gltf_case("bad_view", doc),
                   "accessor 0 (POSITION of mesh 0 primitive 0): bufferView 5 does not exist");
    doc = triangle();
    doc["bufferViews"][0]["buffer"] = 4;
    expect_refused(write_gltf_case("bad_buffer", doc), "bufferView 0: buffer 4 does not exist");
}

TEST(GltfBadInput, MissingAndEmptyFiles) {
    expect_refused(output_path("gltf/no-such-file.gltf"), "the file does not exist");
    const fs::path path = case_folder("empty") / "empty.gltf";
    std::ofstream{path};
    expect_refused(path.string(), "the file is empty");
}

} // namespace
} // namespace engine::testing::gltf
