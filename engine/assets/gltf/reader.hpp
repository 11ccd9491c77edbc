#pragma once
// The glTF reader's internals, shared by its files (engine/assets/gltf/*.cpp); not part of the
// engine's interface (load_gltf in engine/assets/gltf_loader.hpp is). One Reader reads one
// file: container and document (container.cpp), buffers and accessors (accessors.cpp), meshes and
// Draco (meshes.cpp), textures and materials (materials.cpp), cameras, lights, nodes, probes, decals
// and the environment (nodes.cpp); the free helpers are in helpers.cpp.

#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <string_view>
#include <tuple>
#include <utility>

// tinygltf's implementation is compiled in gltf_loader.cpp and nowhere else. It parses the document's structure
// (accessors, views, meshes, materials, nodes, ...); the bytes that come from outside the JSON (buffers and images) are
// read by these files instead, because tinygltf's own paths for them trust their input: its GLB reader
// lets the BIN chunk run 8 bytes past the file, it hands an image callback a pointer at an unchecked
// bufferView offset, and it refuses valid files (a .gltf buffer without a uri, integers written as
// 1.0). Its Draco path is not compiled in either (TINYGLTF_ENABLE_DRACO stays off): it crashes on a
// missing attribute and copies gigabytes for a bad componentType. Draco is decoded in meshes.cpp,
// after the extension's ids have been checked.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "engine/assets/gltf_loader.hpp"
#include "engine/assets/mipmaps.hpp"
#include "engine/core/error.hpp"
#include "engine/geometry/tangents.hpp"

namespace engine::assets::gltf {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using geometry::any_perpendicular;
using geometry::compute_bounds;
using geometry::generate_tangents;
using geometry::MeshData;
using geometry::safe_normalize;
using geometry::Vertex;

inline constexpr std::uint32_t kGlbMagic = 0x46546C67; // "glTF"
inline constexpr std::uint32_t kChunkJson = 0x4E4F534A;
inline constexpr std::uint32_t kChunkBin = 0x004E4942;
inline constexpr std::size_t kMaxNotes = 100;
inline constexpr std::size_t kMaxUriLength = 4096;
// Where a primitive's "indices" waits for the loader while tinygltf parses (parse_document says why).
inline constexpr const char* kIndicesStash = "ENGINE_loader_indices";

inline const std::set<std::string, std::less<>> kSupportedRequiredExtensions = {
    "KHR_draco_mesh_compression", "KHR_mesh_quantization", "KHR_lights_punctual", "KHR_materials_emissive_strength"};

std::string str(std::uint64_t value);
std::string str(std::int64_t value);
std::string str(int value);
std::string str(double value);

// "512 MiB", or the bytes when that would round to nothing.
std::string size_text(std::uint64_t bytes);

// A URI or name as it appears in a message: quoted, shortened, control characters escaped.
std::string in_quotes(std::string_view text);

std::optional<std::uint64_t> checked_add(std::uint64_t a, std::uint64_t b);

std::optional<std::uint64_t> checked_mul(std::uint64_t a, std::uint64_t b);

std::uint32_t read_u32(const std::uint8_t* p);

// ---- JSON before tinygltf sees it ----------------------------------------------------------------

struct JsonShape {
    std::uint32_t depth = 0;  // deepest nesting of arrays/objects
    std::uint64_t values = 0; // about how many values it holds (separators and openings)
};

// Measured on the text before it is parsed. tinygltf copies extras and extensions into its Value
// tree recursively, so a file nested a million levels deep would overflow the stack there; and each
// JSON value costs tens of bytes once parsed (twice: here and in tinygltf), so "[0,0,0,...]" would
// cost far more memory than its size suggests.
JsonShape json_shape(std::string_view text);

// glTF's integers may be written as 1.0 or 1e0 (the JSON number model has no integer type), but
// tinygltf reads an index or a count only from a JSON integer. Integral numbers become integers.
// Recursion is bounded by the depth check above.
void integers_as_integers(Json& value);

std::optional<std::uint64_t> json_unsigned(const Json& object, const char* key);

// ---- URIs ----------------------------------------------------------------------------------------

std::optional<std::vector<std::uint8_t>> decode_base64(std::string_view text);

// "http:", "file:", "C:" ... (RFC 3986: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":").
std::optional<std::string> uri_scheme(std::string_view uri);

std::optional<std::string> percent_decode(std::string_view uri);

bool inside_folder(const fs::path& file, const fs::path& folder);

// Where a relative URI points inside `folder` (canonical), or why it may not be followed. Shared by
// the buffers, the images and the file-system callbacks tinygltf is given.
std::optional<fs::path> resolve_relative(const std::string& uri, const fs::path& folder, std::string& problem);

std::optional<std::vector<std::uint8_t>> read_whole_file(const fs::path& file, std::uint64_t max_bytes,
                                                         std::string& problem);

// tinygltf's file-system hooks. The loader removes buffers and images from the document before
// tinygltf parses it, so these are a guard rather than a path: whatever tinygltf might read goes
// through the same folder checks and caps, and no path is ever expanded (the default hooks of some
// tinygltf versions run wordexp, i.e. shell expansion, on URIs).
struct FileHooks {
    fs::path folder;
    std::uint64_t max_bytes = 0;
};

std::string hook_expand(const std::string& path, void*);

bool hook_exists(const std::string& path, void* user);

bool hook_read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user);

bool hook_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*);

// Images are taken out of the document too; should tinygltf ever decode one, it goes through
// decode_image and its limits, not a decoder of tinygltf's own.
bool hook_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                const unsigned char* bytes, int size, void*);

// ---- tinygltf::Value helpers (extras and extensions) ---------------------------------------------

const tinygltf::Value* member(const tinygltf::Value& object, const std::string& key);

const tinygltf::Value* extension(const tinygltf::ExtensionMap& extensions, const std::string& name);

std::optional<double> number(const tinygltf::Value* value);

std::optional<std::int64_t> integer(const tinygltf::Value* value);

std::optional<glm::vec3> vec3(const tinygltf::Value* value);

bool finite(std::span<const double> values);

// ---- accessors -----------------------------------------------------------------------------------

std::uint32_t component_size(int component_type);

std::uint32_t component_count(int type);

const char* type_name(int type);

// One component as a float, normalized integers mapped to [0,1] / [-1,1] as the spec says.
float read_component(const std::uint8_t* p, int component_type, bool normalized);

std::uint32_t read_unsigned(const std::uint8_t* p, std::uint32_t size);

// Where an accessor's elements are, every offset checked against its view and buffer.
struct AccessorData {
    int index = -1;
    std::string label; // "accessor 3 (NORMAL of mesh 0 primitive 1)"
    int component_type = 0;
    bool normalized = false;
    std::uint32_t components = 0;
    std::uint32_t element_size = 0;
    std::uint64_t count = 0;
    const std::uint8_t* base = nullptr; // nullptr: the elements are zeros (no bufferView)
    std::uint64_t stride = 0;
    // Sparse substitution: `sparse_count` indices (tightly packed) and values (tightly packed elements).
    std::uint64_t sparse_count = 0;
    const std::uint8_t* sparse_indices = nullptr;
    std::uint32_t sparse_index_size = 0;
    const std::uint8_t* sparse_values = nullptr;
};

// ---- geometry helpers ----------------------------------------------------------------------------

// ---- the reader ----------------------------------------------------------------------------------

struct BufferData {
    std::vector<std::uint8_t> bytes;
};

// Thrown for a buffer without data (a .gltf buffer with no uri): whatever reads it is skipped with a
// note rather than the whole file refused. Never leaves the reader.
struct MissingData {
    std::string what;
};

// A primitive's vertex streams before they become Vertex/indices.
struct Streams {
    std::uint64_t vertex_count = 0;
    std::vector<float> positions, normals, tangents, uvs; // 3, 3, 4, 2 floats per vertex; empty = absent
    std::vector<std::uint32_t> indices;
    bool indexed = false;
};

// A node's extras.decal before its textures exist: the decal, and the glTF textures it names (-1: none).
struct DecalSource {
    scene::Decal decal;
    int texture = -1;
    int normal_texture = -1;
};

class Reader {
public:
    Reader(const std::string& path, const GltfLimits& limits) : path_(path), limits_(limits) {}

    SceneAsset read();

private:
    [[noreturn]] void fail(const std::string& what) const;

    void note(const std::string& line);

    void charge_resource(std::uint64_t bytes, const std::string& who);

    // Vertex and index memory is charged before it is allocated, so a tiny file claiming a billion
    // vertices is refused instead of exhausting memory.
    void charge_vertex_bytes(std::uint64_t bytes, const std::string& who);

    void check_vertex_room(std::uint64_t count, std::uint64_t bytes_each, const std::string& who) const;

    // ---- container and document ------------------------------------------------------------------

    void read_container();

    // GLB: a 12-byte header, then chunks of (length, type, data). Every length is checked against
    // what is left of the file before anything is read through it.
    void read_glb_chunks();

    void parse_document();

    static std::vector<std::string> lines(const std::string& text);

    static std::string one_line(const std::string& text);

    void check_required_extensions();

    // ---- buffers ---------------------------------------------------------------------------------

    std::vector<std::uint8_t> read_data_uri(const std::string& uri, const std::string& who);

    std::vector<std::uint8_t> read_uri(const std::string& uri, const std::string& who);

    // A buffer is read when a view that something uses reads it, so a file whose unused buffers
    // point nowhere still loads.
    const BufferData& buffer(int index);

    // The bytes of a bufferView, checked to lie inside its buffer.
    std::span<const std::uint8_t> view_bytes(int view, const std::string& who);

    // ---- accessors -------------------------------------------------------------------------------

    AccessorData inspect_accessor(int index, const std::string& role);

    void inspect_sparse(const tinygltf::Accessor& a, AccessorData& data);

    static std::vector<float> read_floats(const AccessorData& data);

    static std::vector<std::uint32_t> read_uints(const AccessorData& data);

    // The accessor at `index`, or a refusal naming what wanted it.
    const tinygltf::Accessor& accessor_at(int index, const std::string& role) const;

    // A vertex attribute. Its type is checked before its bytes, so the message says what is wrong
    // rather than where the misread element would end.
    AccessorData attribute(int index, const std::string& semantic, int type, const std::string& where,
                           std::optional<std::uint64_t> vertex_count);

    AccessorData index_list(int index, const std::string& where);

    std::vector<float> read_checked_floats(const AccessorData& data) const;

    // ---- meshes ----------------------------------------------------------------------------------

    void load_meshes();

    // The primitive's indices accessor, -1 when it has none.
    int indices_accessor(const tinygltf::Primitive& primitive, const std::string& where) const;

    std::optional<int> attribute_index(const tinygltf::Primitive& primitive, const std::string& semantic) const;

    void read_plain_attributes(const tinygltf::Primitive& primitive, const std::string& where, Streams& streams,
                               const std::set<std::string>& skip);

    Streams read_streams(const tinygltf::Primitive& primitive, const std::string& where);

    // KHR_draco_mesh_compression: the extension names a bufferView and, per attribute, the Draco
    // attribute id. Every id is checked against the decoded mesh and every count against the
    // accessors (which still describe the decoded data) before a value is copied.
    Streams read_draco(const tinygltf::Primitive& primitive, const tinygltf::Value& draco, const std::string& where);

    // Vertex/index arrays for a triangle list: strips and fans are unrolled, missing normals become
    // flat normals (the spec's rule; the triangles stop sharing vertices), missing tangents are made.
    MeshData build_mesh(Streams streams, int mode, const std::string& where);

    // ---- textures and materials ------------------------------------------------------------------

    const RgbaImage& image(int index, const std::string& who);

    static TextureWrap wrap_mode(int mode);

    // A material's texture slot: checked, noted, and recorded so the textures can be made in file order.
    void use_texture(int index, int tex_coord, const tinygltf::ExtensionMap& extensions, bool srgb,
                     const std::string& who);

    scene::TextureHandle texture_handle(int index, bool srgb) const;

    // glTF textures that show the same image through the same sampler in the same colour space
    // become one TextureAsset.
    void create_texture(int index, bool srgb);

    std::string image_name(int index) const;

    void load_materials();

    // ---- cameras and lights ----------------------------------------------------------------------

    void load_cameras_and_lights();

    // ---- nodes -----------------------------------------------------------------------------------

    static void decompose(const std::vector<double>& m, NodeAsset& node, bool& exact);

    // glTF's node graph must be a forest. A node listed as the child of several parents (instances,
    // as in the CubeScaledInstances sample) is copied under each, up to limits_.max_nodes nodes in
    // all; a loop is refused.
    void load_nodes();

    // Depth-first over the child lists; a child that is still on the walk closes a loop.
    void find_loops() const;

    // The default scene, else scene 0, else -1 (no scenes: every root node is loaded).
    int selected_scene() const;

    NodeAsset convert_node(int index);

    scene::ReflectionProbe read_probe(const tinygltf::Value& value, const std::string& who) const;

    // Every node's extras.decal, read and checked before the materials make the textures, so that
    // the textures a decal uses are made with theirs (its albedo sRGB, its normal map linear).
    void read_decals();

    DecalSource read_decal(const tinygltf::Value& value, const std::string& who);

    // A decal's texture slot (extras.decal.texture / normalTexture): a glTF texture index, -1 when absent.
    int decal_texture(const tinygltf::Value& decal, const char* key, bool srgb, const std::string& who);

    // A KHR_lights_punctual light's extras.shadows, shadowStrength, shadowBias and shadowNormalBias.
    void read_light_shadows(const tinygltf::Value& extras, const std::string& who, scene::Light& light) const;

    // ---- environment -----------------------------------------------------------------------------

    void apply_environment(const tinygltf::Value& extras, const std::string& who, glm::vec3& ambient, float& intensity);

    void load_environment();

    std::string path_;
    GltfLimits limits_;
    fs::path folder_;
    FileHooks hooks_;
    std::vector<std::uint8_t> file_;
    std::string_view json_text_;
    bool is_glb_ = false;
    bool bin_seen_ = false;
    std::span<const std::uint8_t> bin_;
    Json buffers_json_ = Json::array();
    Json images_json_ = Json::array();
    tinygltf::Model model_;
    std::vector<std::optional<BufferData>> buffers_; // read on first use
    std::vector<scene::Camera> cameras_;
    std::vector<std::optional<scene::Light>> lights_;               // empty where the type is unknown
    std::vector<std::vector<std::uint32_t>> mesh_primitives_;       // glTF mesh -> its MeshAssets
    std::vector<std::optional<DecalSource>> decals_;                // glTF node -> its extras.decal
    std::set<std::pair<int, bool>> texture_uses_;                   // (glTF texture, sRGB) materials, decals use
    std::map<std::pair<int, bool>, scene::TextureHandle> textures_; // (glTF texture, sRGB) -> TextureAsset
    std::map<std::tuple<int, int, bool>, scene::TextureHandle> shared_textures_; // (image, sampler, sRGB)
    std::map<int, RgbaImage> images_; // decoded once, shared by both colour spaces
    std::uint64_t resource_bytes_ = 0;
    std::uint64_t vertex_bytes_ = 0;
    std::uint64_t texture_bytes_ = 0;
    std::set<std::string> note_set_;
    std::size_t dropped_notes_ = 0;
    SceneAsset scene_;
};

} // namespace engine::assets::gltf
