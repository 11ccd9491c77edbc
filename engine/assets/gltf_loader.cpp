#include "engine/assets/gltf_loader.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <string_view>
#include <tuple>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <nlohmann/json.hpp>

// tinygltf is compiled here and nowhere else. It parses the document's structure (accessors, views,
// meshes, materials, nodes, ...); the bytes that come from outside the JSON (buffers and images) are
// read by this file instead, because tinygltf's own paths for them trust their input: its GLB reader
// lets the BIN chunk run 8 bytes past the file, it hands an image callback a pointer at an unchecked
// bufferView offset, and it refuses valid files (a .gltf buffer without a uri, integers written as
// 1.0). Its Draco path is not compiled in either (TINYGLTF_ENABLE_DRACO stays off): it crashes on a
// missing attribute and copies gigabytes for a bad componentType. Draco is decoded below, after the
// extension's ids have been checked.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>

#include "engine/assets/mipmaps.hpp"
#include "engine/core/error.hpp"
#include "engine/geometry/tangents.hpp"

namespace engine::assets {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using geometry::any_perpendicular;
using geometry::compute_bounds;
using geometry::generate_tangents;
using geometry::MeshData;
using geometry::safe_normalize;
using geometry::Vertex;

constexpr std::uint32_t kGlbMagic = 0x46546C67; // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;
constexpr std::size_t kMaxNotes = 100;
constexpr std::size_t kMaxUriLength = 4096;
// Where a primitive's "indices" waits for the loader while tinygltf parses (parse_document says why).
constexpr const char* kIndicesStash = "ENGINE_loader_indices";

const std::set<std::string, std::less<>> kSupportedRequiredExtensions = {
    "KHR_draco_mesh_compression", "KHR_mesh_quantization", "KHR_lights_punctual", "KHR_materials_emissive_strength"};

std::string str(std::uint64_t value) { return std::to_string(value); }
std::string str(std::int64_t value) { return std::to_string(value); }
std::string str(int value) { return std::to_string(value); }
std::string str(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

// "512 MiB", or the bytes when that would round to nothing.
std::string size_text(std::uint64_t bytes) {
    return bytes >= (1u << 20) && bytes % (1u << 20) == 0 ? std::to_string(bytes >> 20) + " MiB"
                                                          : std::to_string(bytes) + " bytes";
}

// A URI or name as it appears in a message: quoted, shortened, control characters escaped.
std::string in_quotes(std::string_view text) {
    std::string out = "'";
    for (std::size_t i = 0; i < text.size() && i < 80; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 || c == 0x7F) {
            static constexpr char kHex[] = "0123456789abcdef";
            out += "\\x";
            out += kHex[c >> 4];
            out += kHex[c & 15];
        } else {
            out += static_cast<char>(c);
        }
    }
    if (text.size() > 80) out += "...";
    return out + "'";
}

std::optional<std::uint64_t> checked_add(std::uint64_t a, std::uint64_t b) {
    std::uint64_t sum = 0;
    if (__builtin_add_overflow(a, b, &sum)) return std::nullopt;
    return sum;
}

std::optional<std::uint64_t> checked_mul(std::uint64_t a, std::uint64_t b) {
    std::uint64_t product = 0;
    if (__builtin_mul_overflow(a, b, &product)) return std::nullopt;
    return product;
}

std::uint32_t read_u32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

// ---- JSON before tinygltf sees it ----------------------------------------------------------------

struct JsonShape {
    std::uint32_t depth = 0;  // deepest nesting of arrays/objects
    std::uint64_t values = 0; // about how many values it holds (separators and openings)
};

// Measured on the text before it is parsed. tinygltf copies extras and extensions into its Value
// tree recursively, so a file nested a million levels deep would overflow the stack there; and each
// JSON value costs tens of bytes once parsed (twice: here and in tinygltf), so "[0,0,0,...]" would
// cost far more memory than its size suggests.
JsonShape json_shape(std::string_view text) {
    JsonShape shape;
    std::uint32_t depth = 0;
    bool in_string = false, escaped = false;
    for (const char c : text) {
        if (in_string) {
            if (escaped) {
                escaped = false;
            } else if (c == '\\') {
                escaped = true;
            } else if (c == '"') {
                in_string = false;
            }
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            shape.depth = std::max(shape.depth, ++depth);
            ++shape.values;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        } else if (c == ',') {
            ++shape.values;
        }
    }
    return shape;
}

// glTF's integers may be written as 1.0 or 1e0 (the JSON number model has no integer type), but
// tinygltf reads an index or a count only from a JSON integer. Integral numbers become integers.
// Recursion is bounded by the depth check above.
void integers_as_integers(Json& value) {
    if (value.is_number_float()) {
        const double d = value.get<double>();
        if (std::isfinite(d) && std::floor(d) == d && std::fabs(d) <= 9007199254740992.0) {
            if (d >= 0) {
                value = static_cast<std::uint64_t>(d);
            } else {
                value = static_cast<std::int64_t>(d);
            }
        }
    } else if (value.is_array() || value.is_object()) {
        for (Json& child : value) integers_as_integers(child);
    }
}

std::optional<std::uint64_t> json_unsigned(const Json& object, const char* key) {
    const auto it = object.find(key);
    if (it == object.end() || !it->is_number_unsigned()) return std::nullopt;
    return it->get<std::uint64_t>();
}

// ---- URIs ----------------------------------------------------------------------------------------

std::optional<std::vector<std::uint8_t>> decode_base64(std::string_view text) {
    auto value_of = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+' || c == '-') return 62;
        if (c == '/' || c == '_') return 63;
        return -1;
    };
    while (!text.empty() && text.back() == '=') text.remove_suffix(1);
    std::vector<std::uint8_t> out;
    out.reserve(text.size() / 4 * 3 + 3);
    std::uint32_t bits = 0;
    int count = 0;
    for (const char c : text) {
        const int v = value_of(c);
        if (v < 0) return std::nullopt;
        bits = (bits << 6) | static_cast<std::uint32_t>(v);
        if (++count == 4) {
            out.push_back(static_cast<std::uint8_t>(bits >> 16));
            out.push_back(static_cast<std::uint8_t>(bits >> 8));
            out.push_back(static_cast<std::uint8_t>(bits));
            bits = 0;
            count = 0;
        }
    }
    if (count == 1) return std::nullopt; // 6 bits cannot end a base64 text
    if (count == 2) out.push_back(static_cast<std::uint8_t>(bits >> 4));
    if (count == 3) {
        out.push_back(static_cast<std::uint8_t>(bits >> 10));
        out.push_back(static_cast<std::uint8_t>(bits >> 2));
    }
    return out;
}

// "http:", "file:", "C:" ... (RFC 3986: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":").
std::optional<std::string> uri_scheme(std::string_view uri) {
    if (uri.empty() || !std::isalpha(static_cast<unsigned char>(uri[0]))) return std::nullopt;
    for (std::size_t i = 1; i < uri.size(); ++i) {
        const char c = uri[i];
        if (c == ':') return std::string(uri.substr(0, i + 1));
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') return std::nullopt;
    }
    return std::nullopt;
}

std::optional<std::string> percent_decode(std::string_view uri) {
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] != '%') {
            out += uri[i];
            continue;
        }
        if (i + 2 >= uri.size()) return std::nullopt;
        const int hi = hex(uri[i + 1]), lo = hex(uri[i + 2]);
        if (hi < 0 || lo < 0) return std::nullopt;
        out += static_cast<char>(hi * 16 + lo);
        i += 2;
    }
    return out;
}

bool inside_folder(const fs::path& file, const fs::path& folder) {
    auto f = file.begin();
    for (auto d = folder.begin(); d != folder.end(); ++d, ++f) {
        if (d->empty()) continue; // a trailing separator
        if (f == file.end() || *f != *d) return false;
    }
    return true;
}

// Where a relative URI points inside `folder` (canonical), or why it may not be followed. Shared by
// the buffers, the images and the file-system callbacks tinygltf is given.
std::optional<fs::path> resolve_relative(const std::string& uri, const fs::path& folder, std::string& problem) {
    if (uri.empty()) {
        problem = "the uri is empty";
        return std::nullopt;
    }
    if (uri.size() > kMaxUriLength) {
        problem = "the uri is longer than " + str(std::uint64_t{kMaxUriLength}) + " characters";
        return std::nullopt;
    }
    if (const auto scheme = uri_scheme(uri)) {
        problem = "uri " + in_quotes(uri) + " uses the scheme " + in_quotes(*scheme) +
                  "; only paths relative to the asset's folder and data: URIs are read";
        return std::nullopt;
    }
    const auto decoded = percent_decode(uri);
    if (!decoded) {
        problem = "uri " + in_quotes(uri) + " has a malformed %-escape";
        return std::nullopt;
    }
    if (decoded->find('\0') != std::string::npos) {
        problem = "uri " + in_quotes(uri) + " contains a NUL character";
        return std::nullopt;
    }
    if (decoded->front() == '/' || decoded->front() == '\\') {
        problem = "uri " + in_quotes(uri) + " is an absolute path; only paths relative to the asset's folder are read";
        return std::nullopt;
    }
    // Lexical resolution first, so "a/../../x" is refused whether or not "a" exists. Backslashes count
    // as separators: a file written on Windows must not smuggle "..\" past the check.
    std::vector<std::string> parts;
    bool escapes = false;
    std::string part;
    for (const char c : *decoded + "/") {
        if (c != '/' && c != '\\') {
            part += c;
            continue;
        }
        if (part == "..") {
            if (parts.empty()) escapes = true;
            if (!parts.empty()) parts.pop_back();
        } else if (!part.empty() && part != ".") {
            parts.push_back(part);
        }
        part.clear();
    }
    if (escapes) {
        problem = "uri " + in_quotes(uri) + " leaves the asset's folder";
        return std::nullopt;
    }
    if (parts.empty()) {
        problem = "uri " + in_quotes(uri) + " names the asset's folder, not a file";
        return std::nullopt;
    }
    fs::path candidate = folder;
    for (const std::string& p : parts) candidate /= p;
    std::error_code error;
    if (!fs::exists(candidate, error)) {
        problem = "file " + in_quotes(uri) + " does not exist (looked in " + folder.string() + ")";
        return std::nullopt;
    }
    // Then the real location, so a symbolic link cannot lead out of the folder either.
    const fs::path real = fs::canonical(candidate, error);
    if (error || !inside_folder(real, folder)) {
        problem = "uri " + in_quotes(uri) + " resolves outside the asset's folder";
        return std::nullopt;
    }
    if (!fs::is_regular_file(real, error)) {
        problem = "uri " + in_quotes(uri) + " is not a regular file";
        return std::nullopt;
    }
    return real;
}

std::optional<std::vector<std::uint8_t>> read_whole_file(const fs::path& file, std::uint64_t max_bytes,
                                                         std::string& problem) {
    std::error_code error;
    const std::uintmax_t size = fs::file_size(file, error);
    if (error) {
        problem = "cannot read " + file.string() + ": " + error.message();
        return std::nullopt;
    }
    if (size > max_bytes) {
        problem = file.filename().string() + " is " + str(std::uint64_t{size}) + " bytes, more than the " +
                  size_text(max_bytes) + " this loader reads from one file";
        return std::nullopt;
    }
    std::ifstream in(file, std::ios::binary);
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) {
        problem = "cannot read " + file.string();
        return std::nullopt;
    }
    return bytes;
}

// tinygltf's file-system hooks. The loader removes buffers and images from the document before
// tinygltf parses it, so these are a guard rather than a path: whatever tinygltf might read goes
// through the same folder checks and caps, and no path is ever expanded (the default hooks of some
// tinygltf versions run wordexp, i.e. shell expansion, on URIs).
struct FileHooks {
    fs::path folder;
    std::uint64_t max_bytes = 0;
};

std::string hook_expand(const std::string& path, void*) { return path; }

bool hook_exists(const std::string& path, void* user) {
    const auto* hooks = static_cast<const FileHooks*>(user);
    std::string problem;
    return resolve_relative(path, hooks->folder, problem).has_value();
}

bool hook_read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    const auto* hooks = static_cast<const FileHooks*>(user);
    std::string problem;
    const auto file = resolve_relative(path, hooks->folder, problem);
    std::optional<std::vector<std::uint8_t>> bytes;
    if (file) bytes = read_whole_file(*file, hooks->max_bytes, problem);
    if (!bytes) {
        if (err) *err += problem;
        return false;
    }
    *out = std::move(*bytes);
    return true;
}

bool hook_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "the loader never writes files";
    return false;
}

// Images are taken out of the document too; should tinygltf ever decode one, it goes through
// decode_image and its limits, not a decoder of tinygltf's own.
bool hook_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                const unsigned char* bytes, int size, void*) {
    try {
        const RgbaImage decoded =
            decode_image({bytes, static_cast<std::size_t>(std::max(size, 0))}, "image " + str(index));
        image->width = static_cast<int>(decoded.width);
        image->height = static_cast<int>(decoded.height);
        image->component = 4;
        image->bits = 8;
        image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        image->image = decoded.pixels;
        return true;
    } catch (const Error& error) {
        if (err) *err += error.what();
        return false;
    }
}

// ---- tinygltf::Value helpers (extras and extensions) ---------------------------------------------

const tinygltf::Value* member(const tinygltf::Value& object, const std::string& key) {
    if (!object.IsObject() || !object.Has(key)) return nullptr;
    return &object.Get(key);
}

const tinygltf::Value* extension(const tinygltf::ExtensionMap& extensions, const std::string& name) {
    const auto it = extensions.find(name);
    return it == extensions.end() ? nullptr : &it->second;
}

std::optional<double> number(const tinygltf::Value* value) {
    if (!value || !value->IsNumber()) return std::nullopt;
    const double d = value->GetNumberAsDouble();
    if (!std::isfinite(d)) return std::nullopt;
    return d;
}

std::optional<std::int64_t> integer(const tinygltf::Value* value) {
    const auto d = number(value);
    if (!d || std::floor(*d) != *d || std::fabs(*d) > 2147483647.0) return std::nullopt;
    return static_cast<std::int64_t>(*d);
}

std::optional<glm::vec3> vec3(const tinygltf::Value* value) {
    if (!value || !value->IsArray() || value->ArrayLen() != 3) return std::nullopt;
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
        const auto d = number(&value->Get(i));
        if (!d) return std::nullopt;
        out[i] = static_cast<float>(*d);
    }
    return out;
}

bool finite(std::span<const double> values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// ---- accessors -----------------------------------------------------------------------------------

std::uint32_t component_size(int component_type) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0; // INT and DOUBLE are not glTF accessor types
    }
}

std::uint32_t component_count(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        case TINYGLTF_TYPE_MAT2:
            return 4;
        case TINYGLTF_TYPE_MAT3:
            return 9;
        case TINYGLTF_TYPE_MAT4:
            return 16;
        default:
            return 0;
    }
}

const char* type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return "SCALAR";
        case TINYGLTF_TYPE_VEC2:
            return "VEC2";
        case TINYGLTF_TYPE_VEC3:
            return "VEC3";
        case TINYGLTF_TYPE_VEC4:
            return "VEC4";
        case TINYGLTF_TYPE_MAT2:
            return "MAT2";
        case TINYGLTF_TYPE_MAT3:
            return "MAT3";
        case TINYGLTF_TYPE_MAT4:
            return "MAT4";
        default:
            return "?";
    }
}

// One component as a float, normalized integers mapped to [0,1] / [-1,1] as the spec says.
float read_component(const std::uint8_t* p, int component_type, bool normalized) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? float(p[0]) / 255.0f : float(p[0]);
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto v = static_cast<std::int8_t>(p[0]);
            return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? float(v) / 65535.0f : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return float(v);
        }
        default:
            return 0.0f;
    }
}

std::uint32_t read_unsigned(const std::uint8_t* p, std::uint32_t size) {
    if (size == 1) return p[0];
    if (size == 2) return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8;
    return read_u32(p);
}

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

class GltfReader {
public:
    GltfReader(const std::string& path, const GltfLimits& limits) : path_(path), limits_(limits) {}

    SceneAsset read() {
        scene_.source = path_;
        read_container();
        parse_document();
        check_required_extensions();
        buffers_.resize(buffers_json_.size());
        load_cameras_and_lights();
        load_materials();
        load_meshes();
        load_nodes();
        load_environment();
        if (dropped_notes_ > 0) scene_.notes.push_back(str(std::uint64_t{dropped_notes_}) + " more notes not shown");
        return std::move(scene_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw Error(path_, what); }

    void note(const std::string& line) {
        if (!note_set_.insert(line).second) return;
        if (scene_.notes.size() < kMaxNotes) {
            scene_.notes.push_back(line);
        } else {
            ++dropped_notes_;
        }
    }

    void charge_resource(std::uint64_t bytes, const std::string& who) {
        const auto total = checked_add(resource_bytes_, bytes);
        if (!total || *total > limits_.max_resource_bytes) {
            fail(who + ": the scene's files add up to more than the " + size_text(limits_.max_resource_bytes) +
                 " this loader reads for one scene");
        }
        resource_bytes_ = *total;
    }

    // Vertex and index memory is charged before it is allocated, so a tiny file claiming a billion
    // vertices is refused instead of exhausting memory.
    void charge_vertex_bytes(std::uint64_t bytes, const std::string& who) {
        const auto total = checked_add(vertex_bytes_, bytes);
        if (!total || *total > limits_.max_vertex_bytes) {
            fail(who + " would decode to more than the " + size_text(limits_.max_vertex_bytes) +
                 " of vertex and index data this loader accepts for one scene");
        }
        vertex_bytes_ = *total;
    }

    void check_vertex_room(std::uint64_t count, std::uint64_t bytes_each, const std::string& who) const {
        const auto bytes = checked_mul(count, bytes_each);
        const auto total = bytes ? checked_add(vertex_bytes_, *bytes) : std::nullopt;
        if (!total || *total > limits_.max_vertex_bytes) {
            fail(who + ": count " + str(count) + " would decode to more than the " +
                 size_text(limits_.max_vertex_bytes) + " of vertex and index data this loader accepts");
        }
    }

    // ---- container and document ------------------------------------------------------------------

    void read_container() {
        std::error_code error;
        const fs::path file(path_);
        if (!fs::is_regular_file(file, error)) fail("the file does not exist or is not a regular file");
        const fs::path parent = file.parent_path().empty() ? fs::path(".") : file.parent_path();
        folder_ = fs::canonical(parent, error);
        if (error) fail("cannot open the file's folder: " + error.message());
        std::string problem;
        auto bytes = read_whole_file(file, limits_.max_file_bytes, problem);
        if (!bytes) fail(problem);
        file_ = std::move(*bytes);
        charge_resource(file_.size(), "the file");
        if (file_.empty()) fail("the file is empty");

        const bool glb_magic = file_.size() >= 4 && read_u32(file_.data()) == kGlbMagic;
        std::string extension = file.extension().string();
        std::transform(extension.begin(), extension.end(), extension.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (!glb_magic) {
            if (extension == ".glb") fail("not a GLB file: it does not start with the magic 'glTF'");
            json_text_ = std::string_view(reinterpret_cast<const char*>(file_.data()), file_.size());
            return;
        }
        is_glb_ = true;
        read_glb_chunks();
    }

    // GLB: a 12-byte header, then chunks of (length, type, data). Every length is checked against
    // what is left of the file before anything is read through it.
    void read_glb_chunks() {
        std::uint64_t size = file_.size();
        if (size < 12) fail("GLB header is truncated: the file has " + str(size) + " bytes, a header needs 12");
        const std::uint32_t version = read_u32(file_.data() + 4);
        const std::uint32_t length = read_u32(file_.data() + 8);
        if (version != 2) fail("GLB version is " + str(std::uint64_t{version}) + "; only version 2 is read");
        if (length > size) {
            fail("GLB header says the file is " + str(std::uint64_t{length}) + " bytes, but it has only " + str(size));
        }
        if (length < size) {
            note("the " + str(size - length) + " bytes after the GLB's declared length are ignored");
            size = length;
        }
        std::uint64_t offset = 12;
        bool have_json = false;
        for (int chunk = 0; offset < size; ++chunk) {
            if (size - offset < 8) {
                fail("GLB chunk " + str(chunk) + " header is truncated at byte " + str(offset) + " (" +
                     str(size - offset) + " bytes left, a chunk header needs 8)");
            }
            const std::uint32_t chunk_length = read_u32(file_.data() + offset);
            const std::uint32_t chunk_type = read_u32(file_.data() + offset + 4);
            const std::uint64_t available = size - offset - 8;
            if (chunk_length > available) {
                fail("GLB chunk " + str(chunk) + " length " + str(std::uint64_t{chunk_length}) +
                     " runs past the end of the file (" + str(available) + " bytes left)");
            }
            if (chunk_length % 4 != 0) {
                fail("GLB chunk " + str(chunk) + " length " + str(std::uint64_t{chunk_length}) +
                     " is not a multiple of 4");
            }
            const std::uint8_t* data = file_.data() + offset + 8;
            if (chunk == 0) {
                if (chunk_type != kChunkJson) fail("GLB chunk 0 is not the JSON chunk");
                if (chunk_length == 0) fail("GLB JSON chunk is empty");
                json_text_ = std::string_view(reinterpret_cast<const char*>(data), chunk_length);
                have_json = true;
            } else if (chunk_type == kChunkJson) {
                fail("GLB has a second JSON chunk (chunk " + str(chunk) + ")");
            } else if (chunk_type == kChunkBin) {
                if (bin_seen_) fail("GLB has a second BIN chunk (chunk " + str(chunk) + ")");
                if (chunk != 1) fail("GLB BIN chunk is chunk " + str(chunk) + "; it must follow the JSON chunk");
                bin_ = std::span<const std::uint8_t>(data, chunk_length);
                bin_seen_ = true;
            } else {
                note("GLB chunk " + str(chunk) + " has an unknown type and was skipped");
            }
            offset += 8 + std::uint64_t{chunk_length};
        }
        if (!have_json) fail("GLB has no chunks");
    }

    void parse_document() {
        const JsonShape shape = json_shape(json_text_);
        if (shape.depth > limits_.max_json_depth) {
            fail("the JSON nests deeper than " + str(std::uint64_t{limits_.max_json_depth}) + " levels");
        }
        if (shape.values > limits_.max_json_values) {
            fail("the JSON holds more than " + str(limits_.max_json_values) + " values");
        }
        Json document;
        try {
            document = Json::parse(json_text_.begin(), json_text_.end());
        } catch (const Json::exception& error) {
            fail(std::string("invalid JSON: ") + error.what());
        }
        if (!document.is_object()) fail("the JSON root is not an object");
        const auto asset = document.find("asset");
        if (asset == document.end() || !asset->is_object()) fail("the asset object is missing");
        const auto version = asset->find("version");
        if (version == asset->end() || !version->is_string()) fail("asset.version is missing");
        if (version->get_ref<const std::string&>().rfind("2.", 0) != 0) {
            fail("asset.version " + in_quotes(version->get<std::string>()) + " is not a glTF 2 version");
        }
        integers_as_integers(document);
        // Skins and animations are not loaded; tinygltf would refuse the whole file over a broken one.
        for (const char* unused : {"skins", "animations"}) {
            if (const auto it = document.find(unused); it != document.end()) {
                if (it->is_array() && !it->empty()) note(std::string(unused) + " are not loaded");
                document.erase(it);
            }
        }
        if (const auto it = document.find("buffers"); it != document.end()) {
            if (!it->is_array()) fail("buffers is not an array");
            buffers_json_ = std::move(*it);
            document.erase(it);
        }
        if (const auto it = document.find("images"); it != document.end()) {
            if (!it->is_array()) fail("images is not an array");
            images_json_ = std::move(*it);
            document.erase(it);
        }
        // tinygltf would refuse these too, but without saying which view.
        if (const auto views = document.find("bufferViews"); views != document.end() && views->is_array()) {
            for (std::size_t j = 0; j < views->size(); ++j) {
                const Json& view = (*views)[j];
                if (!view.is_object() || !view.contains("byteStride")) continue;
                const Json& stride = view.at("byteStride");
                const std::uint64_t value = stride.is_number_unsigned() ? stride.get<std::uint64_t>() : 0;
                if (value < 4 || value > 252 || value % 4 != 0) {
                    fail("bufferView " + str(std::uint64_t{j}) + ": byteStride " + stride.dump() +
                         " is not a multiple of 4 between 4 and 252");
                }
            }
        }
        // tinygltf refuses an indices accessor without a bufferView, which is what Draco primitives and
        // sparse index lists have. The reference is moved into an extension object, which tinygltf keeps
        // as it is, and read from there.
        if (const auto meshes = document.find("meshes"); meshes != document.end() && meshes->is_array()) {
            for (Json& mesh : *meshes) {
                if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
                for (Json& primitive : mesh["primitives"]) {
                    if (!primitive.is_object() || !primitive.contains("indices")) continue;
                    Json indices = std::move(primitive["indices"]);
                    primitive.erase("indices");
                    Json& extensions = primitive["extensions"];
                    if (!extensions.is_object()) extensions = Json::object();
                    extensions[kIndicesStash] = Json{{"accessor", std::move(indices)}};
                }
            }
        }
        const std::string text = document.dump();

        tinygltf::TinyGLTF parser;
        hooks_.folder = folder_;
        hooks_.max_bytes = limits_.max_file_bytes;
        parser.SetFsCallbacks({&hook_exists, &hook_expand, &hook_read, &hook_write, &hooks_});
        parser.SetImageLoader(&hook_image, nullptr);
        std::string err, warn;
        const bool ok = parser.LoadASCIIFromString(
            &model_, &err, &warn, text.c_str(), static_cast<unsigned int>(text.size()), "", tinygltf::REQUIRE_VERSION);
        if (!ok) fail(one_line(err.empty() ? "tinygltf could not parse the document" : err));
        for (const std::string& line : lines(warn)) note("tinygltf: " + line);
        for (const std::string& line : lines(err)) note("tinygltf: " + line);
    }

    static std::vector<std::string> lines(const std::string& text) {
        std::vector<std::string> out;
        std::string line;
        for (const char c : text + "\n") {
            if (c == '\n') {
                while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
                if (!line.empty()) out.push_back(line);
                line.clear();
            } else {
                line += c;
            }
        }
        return out;
    }

    static std::string one_line(const std::string& text) {
        std::string out;
        for (const std::string& line : lines(text)) out += (out.empty() ? "" : "; ") + line;
        return out;
    }

    void check_required_extensions() {
        for (const std::string& name : model_.extensionsRequired) {
            if (!kSupportedRequiredExtensions.contains(name)) {
                fail("requires the extension " + in_quotes(name) + ", which this loader does not support");
            }
        }
    }

    // ---- buffers ---------------------------------------------------------------------------------

    std::vector<std::uint8_t> read_data_uri(const std::string& uri, const std::string& who) {
        const std::size_t comma = uri.find(',');
        if (comma == std::string::npos) fail(who + ": the data: URI has no ',' before its data");
        const std::string_view header = std::string_view(uri).substr(5, comma - 5);
        const std::string_view payload = std::string_view(uri).substr(comma + 1);
        std::vector<std::uint8_t> bytes;
        if (header.size() >= 7 && header.substr(header.size() - 7) == ";base64") {
            auto decoded = decode_base64(payload);
            if (!decoded) fail(who + ": the data: URI is not valid base64");
            bytes = std::move(*decoded);
        } else {
            // RFC 2397 without ";base64": the bytes are the text, %-escaped where needed.
            const auto decoded = percent_decode(payload);
            if (!decoded) fail(who + ": the data: URI has a malformed %-escape");
            bytes.assign(decoded->begin(), decoded->end());
        }
        charge_resource(bytes.size(), who);
        return bytes;
    }

    std::vector<std::uint8_t> read_uri(const std::string& uri, const std::string& who) {
        if (uri.rfind("data:", 0) == 0) return read_data_uri(uri, who);
        std::string problem;
        const auto file = resolve_relative(uri, folder_, problem);
        if (!file) fail(who + ": " + problem);
        auto bytes = read_whole_file(*file, limits_.max_file_bytes, problem);
        if (!bytes) fail(who + ": " + problem);
        charge_resource(bytes->size(), who);
        return std::move(*bytes);
    }

    // A buffer is read when a view that something uses reads it, so a file whose unused buffers
    // point nowhere still loads.
    const BufferData& buffer(int index) {
        const std::string who = "buffer " + str(index);
        if (index < 0 || static_cast<std::size_t>(index) >= buffers_json_.size()) fail(who + " does not exist");
        std::optional<BufferData>& slot = buffers_[static_cast<std::size_t>(index)];
        if (slot) return *slot;
        const Json& object = buffers_json_[static_cast<std::size_t>(index)];
        if (!object.is_object()) fail(who + " is not a JSON object");
        const auto length = json_unsigned(object, "byteLength");
        if (!length || *length == 0) fail(who + ": byteLength is missing or not a positive integer");
        if (*length > limits_.max_file_bytes) {
            fail(who + ": byteLength " + str(*length) + " is more than the " + size_text(limits_.max_file_bytes) +
                 " this loader reads for one buffer");
        }
        BufferData data;
        const auto uri = object.find("uri");
        if (uri == object.end()) {
            if (is_glb_ && index == 0) {
                if (!bin_seen_) fail(who + " has no uri and the GLB has no BIN chunk");
                if (bin_.size() < *length) {
                    fail(who + ": byteLength is " + str(*length) + ", but the GLB's BIN chunk has only " +
                         str(std::uint64_t{bin_.size()}) + " bytes");
                }
                data.bytes.assign(bin_.begin(), bin_.begin() + static_cast<std::ptrdiff_t>(*length));
            } else {
                // Valid glTF: a placeholder for data supplied by other means. What reads it is skipped.
                throw MissingData{who + " has no uri" + (is_glb_ ? " and is not the GLB's first buffer" : "")};
            }
        } else {
            if (!uri->is_string()) fail(who + ": uri is not a string");
            data.bytes = read_uri(uri->get<std::string>(), who);
            if (data.bytes.size() < *length) {
                fail(who + ": byteLength is " + str(*length) + ", but its data has only " +
                     str(std::uint64_t{data.bytes.size()}) + " bytes");
            }
            data.bytes.resize(static_cast<std::size_t>(*length));
        }
        slot = std::move(data);
        return *slot;
    }

    // The bytes of a bufferView, checked to lie inside its buffer.
    std::span<const std::uint8_t> view_bytes(int view, const std::string& who) {
        if (view < 0 || static_cast<std::size_t>(view) >= model_.bufferViews.size()) {
            fail(who + ": bufferView " + str(view) + " does not exist");
        }
        const tinygltf::BufferView& bv = model_.bufferViews[static_cast<std::size_t>(view)];
        const std::string label = "bufferView " + str(view);
        if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= buffers_json_.size()) {
            fail(label + ": buffer " + str(bv.buffer) + " does not exist");
        }
        const BufferData& buffer = this->buffer(bv.buffer);
        const auto end = checked_add(bv.byteOffset, bv.byteLength);
        if (!end || *end > buffer.bytes.size()) {
            fail(label + " reads past the end of buffer " + str(bv.buffer) + " (bytes " +
                 str(std::uint64_t{bv.byteOffset}) + " + " + str(std::uint64_t{bv.byteLength}) + ", the buffer has " +
                 str(std::uint64_t{buffer.bytes.size()}) + ")");
        }
        if (bv.byteStride != 0 && (bv.byteStride < 4 || bv.byteStride > 252 || bv.byteStride % 4 != 0)) {
            fail(label + ": byteStride " + str(std::uint64_t{bv.byteStride}) +
                 " is not a multiple of 4 between 4 and 252");
        }
        return std::span<const std::uint8_t>(buffer.bytes)
            .subspan(static_cast<std::size_t>(bv.byteOffset), static_cast<std::size_t>(bv.byteLength));
    }

    // ---- accessors -------------------------------------------------------------------------------

    AccessorData inspect_accessor(int index, const std::string& role) {
        if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size()) {
            fail(role + ": accessor " + str(index) + " does not exist");
        }
        const tinygltf::Accessor& a = model_.accessors[static_cast<std::size_t>(index)];
        AccessorData data;
        data.index = index;
        data.label = "accessor " + str(index) + " (" + role + ")";
        data.component_type = a.componentType;
        data.normalized = a.normalized;
        const std::uint32_t size = component_size(a.componentType);
        if (size == 0) fail(data.label + ": componentType " + str(a.componentType) + " is not a glTF component type");
        data.components = component_count(a.type);
        if (data.components == 0) fail(data.label + ": unknown type");
        if (a.type == TINYGLTF_TYPE_MAT2 || a.type == TINYGLTF_TYPE_MAT3 || a.type == TINYGLTF_TYPE_MAT4) {
            fail(data.label + " is a matrix; meshes read scalars and vectors");
        }
        if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                             a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
            fail(data.label + ": normalized is only allowed for 8- and 16-bit integers");
        }
        data.element_size = size * data.components;
        data.count = a.count;
        if (data.count == 0) fail(data.label + ": count is 0");

        if (a.bufferView < -1) fail(data.label + ": bufferView " + str(a.bufferView) + " does not exist");
        if (a.bufferView >= 0) {
            const auto view = view_bytes(a.bufferView, data.label);
            const tinygltf::BufferView& bv = model_.bufferViews[static_cast<std::size_t>(a.bufferView)];
            data.stride = bv.byteStride != 0 ? bv.byteStride : data.element_size;
            if (data.stride < data.element_size) {
                fail(data.label + ": bufferView " + str(a.bufferView) + " has byteStride " + str(data.stride) +
                     ", smaller than the accessor's " + str(std::uint64_t{data.element_size}) + "-byte elements");
            }
            const auto span = checked_mul(data.count - 1, data.stride);
            const auto last = span ? checked_add(*span, data.element_size) : std::nullopt;
            const auto end = last ? checked_add(*last, a.byteOffset) : std::nullopt;
            if (!end || *end > view.size()) {
                fail(data.label + " reads past the end of bufferView " + str(a.bufferView) + " (needs " +
                     (end ? str(*end) : std::string("more than 2^64")) + " bytes, the view has " +
                     str(std::uint64_t{view.size()}) + ")");
            }
            if ((bv.byteOffset + a.byteOffset) % size != 0) {
                fail(data.label + ": its data starts at byte " + str(std::uint64_t{bv.byteOffset + a.byteOffset}) +
                     " of its buffer, which is not a multiple of its " + str(std::uint64_t{size}) + "-byte components");
            }
            data.base = view.data() + a.byteOffset;
        }

        if (a.sparse.isSparse) inspect_sparse(a, data);
        return data;
    }

    void inspect_sparse(const tinygltf::Accessor& a, AccessorData& data) {
        const std::string label = data.label + ": sparse";
        if (a.sparse.count < 1 || static_cast<std::uint64_t>(a.sparse.count) > data.count) {
            fail(label + " count " + str(a.sparse.count) + " is not between 1 and the accessor's count " +
                 str(data.count));
        }
        data.sparse_count = static_cast<std::uint64_t>(a.sparse.count);
        const int index_type = a.sparse.indices.componentType;
        if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
            fail(label + " indices: componentType " + str(index_type) + " is not an unsigned integer type");
        }
        data.sparse_index_size = component_size(index_type);
        auto locate = [&](int view, int offset, std::uint64_t element, const char* what) {
            if (offset < 0) fail(label + " " + what + ": byteOffset " + str(offset) + " is negative");
            const auto bytes = view_bytes(view, label + " " + what);
            const auto size = checked_mul(data.sparse_count, element);
            const auto end = size ? checked_add(*size, static_cast<std::uint64_t>(offset)) : std::nullopt;
            if (!end || *end > bytes.size()) {
                fail(label + " " + what + " read past the end of bufferView " + str(view) + " (needs " +
                     (end ? str(*end) : std::string("more than 2^64")) + " bytes, the view has " +
                     str(std::uint64_t{bytes.size()}) + ")");
            }
            return bytes.data() + offset;
        };
        data.sparse_indices =
            locate(a.sparse.indices.bufferView, a.sparse.indices.byteOffset, data.sparse_index_size, "indices");
        data.sparse_values =
            locate(a.sparse.values.bufferView, a.sparse.values.byteOffset, data.element_size, "values");
        std::uint64_t previous = 0;
        for (std::uint64_t k = 0; k < data.sparse_count; ++k) {
            const std::uint32_t i =
                read_unsigned(data.sparse_indices + k * data.sparse_index_size, data.sparse_index_size);
            if (i >= data.count) {
                fail(label + " index " + str(k) + " is " + str(std::uint64_t{i}) + ", past the accessor's " +
                     str(data.count) + " elements");
            }
            if (k > 0 && i <= previous) {
                fail(label + " indices are not strictly increasing (index " + str(k) + " is " + str(std::uint64_t{i}) +
                     " after " + str(previous) + ")");
            }
            previous = i;
        }
    }

    static std::vector<float> read_floats(const AccessorData& data) {
        const std::uint32_t n = data.components;
        const std::uint32_t size = component_size(data.component_type);
        std::vector<float> out(static_cast<std::size_t>(data.count) * n, 0.0f);
        auto decode = [&](const std::uint8_t* element, float* target) {
            for (std::uint32_t c = 0; c < n; ++c) {
                target[c] = read_component(element + c * size, data.component_type, data.normalized);
            }
        };
        if (data.base) {
            for (std::uint64_t i = 0; i < data.count; ++i) decode(data.base + i * data.stride, &out[i * n]);
        }
        for (std::uint64_t k = 0; k < data.sparse_count; ++k) {
            const std::uint32_t i =
                read_unsigned(data.sparse_indices + k * data.sparse_index_size, data.sparse_index_size);
            decode(data.sparse_values + k * data.element_size, &out[std::size_t(i) * n]);
        }
        return out;
    }

    static std::vector<std::uint32_t> read_uints(const AccessorData& data) {
        const std::uint32_t size = data.element_size;
        std::vector<std::uint32_t> out(static_cast<std::size_t>(data.count), 0u);
        if (data.base) {
            for (std::uint64_t i = 0; i < data.count; ++i) out[i] = read_unsigned(data.base + i * data.stride, size);
        }
        for (std::uint64_t k = 0; k < data.sparse_count; ++k) {
            const std::uint32_t i =
                read_unsigned(data.sparse_indices + k * data.sparse_index_size, data.sparse_index_size);
            out[i] = read_unsigned(data.sparse_values + k * size, size);
        }
        return out;
    }

    // The accessor at `index`, or a refusal naming what wanted it.
    const tinygltf::Accessor& accessor_at(int index, const std::string& role) const {
        if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size()) {
            fail(role + ": accessor " + str(index) + " does not exist");
        }
        return model_.accessors[static_cast<std::size_t>(index)];
    }

    // A vertex attribute. Its type is checked before its bytes, so the message says what is wrong
    // rather than where the misread element would end.
    AccessorData attribute(int index, const std::string& semantic, int type, const std::string& where,
                           std::optional<std::uint64_t> vertex_count) {
        const std::string role = semantic + " of " + where;
        const tinygltf::Accessor& a = accessor_at(index, role);
        const std::string label = "accessor " + str(index) + " (" + role + ")";
        if (a.type != type) fail(label + " is " + type_name(a.type) + "; " + semantic + " must be " + type_name(type));
        if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
            fail(label + ": componentType UNSIGNED_INT is not allowed for vertex attributes");
        }
        if (vertex_count && a.count != *vertex_count) {
            fail(label + " has " + str(std::uint64_t{a.count}) + " elements, but POSITION has " + str(*vertex_count));
        }
        check_vertex_room(a.count, sizeof(Vertex), label);
        return inspect_accessor(index, role);
    }

    AccessorData index_list(int index, const std::string& where) {
        const std::string role = "indices of " + where;
        const tinygltf::Accessor& a = accessor_at(index, role);
        const std::string label = "accessor " + str(index) + " (" + role + ")";
        if (a.type != TINYGLTF_TYPE_SCALAR || (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                               a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                               a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
            fail(label + " must be SCALAR unsigned bytes, shorts or ints");
        }
        check_vertex_room(a.count, sizeof(std::uint32_t), label);
        return inspect_accessor(index, role);
    }

    std::vector<float> read_checked_floats(const AccessorData& data) const {
        std::vector<float> values = read_floats(data);
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (!std::isfinite(values[i])) {
                fail(data.label + ": element " + str(std::uint64_t{i / data.components}) + " is not a finite number");
            }
        }
        return values;
    }

    // ---- meshes ----------------------------------------------------------------------------------

    void load_meshes() {
        mesh_primitives_.resize(model_.meshes.size());
        for (std::size_t m = 0; m < model_.meshes.size(); ++m) {
            const tinygltf::Mesh& mesh = model_.meshes[m];
            for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
                const std::string where = "mesh " + str(std::uint64_t{m}) + " primitive " + str(std::uint64_t{p});
                const tinygltf::Primitive& primitive = mesh.primitives[p];
                if (primitive.mode < 0 || primitive.mode > 6) {
                    fail(where + ": mode " + str(primitive.mode) + " is not a glTF primitive mode");
                }
                if (primitive.mode < TINYGLTF_MODE_TRIANGLES) {
                    note(where + ": points and lines are not drawn (mode " + str(primitive.mode) + "); skipped");
                    continue;
                }
                if (!primitive.attributes.contains("POSITION")) {
                    note(where + " has no POSITION attribute; skipped");
                    continue;
                }
                if (primitive.material < -1 || primitive.material >= static_cast<int>(model_.materials.size())) {
                    fail(where + ": material " + str(primitive.material) + " does not exist");
                }
                for (const auto& [semantic, accessor] : primitive.attributes) {
                    if (semantic == "TEXCOORD_1") note("TEXCOORD_1 is not used: the engine's vertex has one UV set");
                    if (semantic.rfind("COLOR_", 0) == 0) note("vertex colours (" + semantic + ") are not used");
                    if (semantic.rfind("JOINTS_", 0) == 0 || semantic.rfind("WEIGHTS_", 0) == 0) {
                        note("skinning attributes (JOINTS_n/WEIGHTS_n) are not used");
                    }
                }
                if (!primitive.targets.empty()) note("morph targets are not used");

                Streams streams;
                const tinygltf::Value* draco = extension(primitive.extensions, "KHR_draco_mesh_compression");
                try {
                    streams = draco ? read_draco(primitive, *draco, where) : read_streams(primitive, where);
                } catch (const MissingData& missing) {
                    note(where + " reads " + missing.what + "; skipped");
                    continue;
                }
                // Draco decodes strips too into a list of triangles.
                const int mode = draco ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
                MeshAsset asset;
                asset.data = build_mesh(std::move(streams), mode, where);
                asset.data.name =
                    (mesh.name.empty() ? "mesh " + str(std::uint64_t{m}) : mesh.name) + "/" + str(std::uint64_t{p});
                asset.material = primitive.material < 0 ? kNone : static_cast<std::uint32_t>(primitive.material);
                mesh_primitives_[m].push_back(static_cast<std::uint32_t>(scene_.meshes.size()));
                scene_.meshes.push_back(std::move(asset));
            }
        }
    }

    // The primitive's indices accessor, -1 when it has none.
    int indices_accessor(const tinygltf::Primitive& primitive, const std::string& where) const {
        const tinygltf::Value* stash = extension(primitive.extensions, kIndicesStash);
        if (!stash) return -1;
        const auto index = integer(member(*stash, "accessor"));
        if (!index || *index < 0 || *index >= static_cast<std::int64_t>(model_.accessors.size())) {
            fail(where + ": the indices accessor does not exist");
        }
        return static_cast<int>(*index);
    }

    std::optional<int> attribute_index(const tinygltf::Primitive& primitive, const std::string& semantic) const {
        const auto it = primitive.attributes.find(semantic);
        if (it == primitive.attributes.end()) return std::nullopt;
        return it->second;
    }

    void read_plain_attributes(const tinygltf::Primitive& primitive, const std::string& where, Streams& streams,
                               const std::set<std::string>& skip) {
        struct Wanted {
            const char* semantic;
            int type;
            std::vector<float>* out;
        };
        const Wanted wanted[] = {{"POSITION", TINYGLTF_TYPE_VEC3, &streams.positions},
                                 {"NORMAL", TINYGLTF_TYPE_VEC3, &streams.normals},
                                 {"TANGENT", TINYGLTF_TYPE_VEC4, &streams.tangents},
                                 {"TEXCOORD_0", TINYGLTF_TYPE_VEC2, &streams.uvs}};
        for (const Wanted& w : wanted) {
            if (skip.contains(w.semantic)) continue;
            const auto index = attribute_index(primitive, w.semantic);
            if (!index) continue;
            const AccessorData data = attribute(*index, w.semantic, w.type, where, streams.vertex_count);
            *w.out = read_checked_floats(data);
        }
    }

    Streams read_streams(const tinygltf::Primitive& primitive, const std::string& where) {
        Streams streams;
        const AccessorData position =
            attribute(*attribute_index(primitive, "POSITION"), "POSITION", TINYGLTF_TYPE_VEC3, where, std::nullopt);
        streams.vertex_count = position.count;
        read_plain_attributes(primitive, where, streams, {});
        if (const int indices = indices_accessor(primitive, where); indices >= 0) {
            const AccessorData data = index_list(indices, where);
            streams.indices = read_uints(data);
            streams.indexed = true;
            for (std::size_t i = 0; i < streams.indices.size(); ++i) {
                if (streams.indices[i] >= streams.vertex_count) {
                    fail(data.label + ": element " + str(std::uint64_t{i}) + " is vertex " +
                         str(std::uint64_t{streams.indices[i]}) + ", but the primitive has " +
                         str(streams.vertex_count) + " vertices");
                }
            }
        }
        return streams;
    }

    // KHR_draco_mesh_compression: the extension names a bufferView and, per attribute, the Draco
    // attribute id. Every id is checked against the decoded mesh and every count against the
    // accessors (which still describe the decoded data) before a value is copied.
    Streams read_draco(const tinygltf::Primitive& primitive, const tinygltf::Value& draco, const std::string& where) {
        const std::string label = where + ": KHR_draco_mesh_compression";
        if (!draco.IsObject()) fail(label + " is not an object");
        const auto view = integer(member(draco, "bufferView"));
        if (!view) fail(label + ": bufferView is missing or not an integer");
        const tinygltf::Value* ids = member(draco, "attributes");
        if (!ids || !ids->IsObject()) fail(label + ": attributes is missing or not an object");

        Streams streams;
        const AccessorData position =
            attribute(*attribute_index(primitive, "POSITION"), "POSITION", TINYGLTF_TYPE_VEC3, where, std::nullopt);
        streams.vertex_count = position.count;
        std::optional<AccessorData> indices;
        if (const int index = indices_accessor(primitive, where); index >= 0) {
            indices = index_list(index, where);
        }
        if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != TINYGLTF_MODE_TRIANGLE_STRIP) {
            fail(label + ": Draco meshes must be triangles or triangle strips (mode " + str(primitive.mode) + ")");
        }

        const std::span<const std::uint8_t> bytes = view_bytes(static_cast<int>(*view), label);
        draco::DecoderBuffer buffer;
        buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
        const auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
        if (!type.ok()) fail(label + ": not Draco data (" + type.status().error_msg_string() + ")");
        if (type.value() != draco::TRIANGULAR_MESH) fail(label + ": the Draco data is not a triangle mesh");
        draco::Decoder decoder;
        auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
        if (!decoded.ok() || !decoded.value()) {
            fail(label + ": the Draco data cannot be decoded (" + decoded.status().error_msg_string() + ")");
        }
        const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
        if (mesh->num_points() != streams.vertex_count) {
            fail(label + ": the Draco data has " + str(std::uint64_t{mesh->num_points()}) + " points, but " +
                 position.label + " says " + str(streams.vertex_count));
        }

        // Every id the extension lists must exist, whether or not this engine uses the attribute.
        std::map<std::string, const draco::PointAttribute*> by_semantic;
        for (const std::string& semantic : ids->Keys()) {
            const auto id = integer(&ids->Get(semantic));
            if (!id || *id < 0) fail(label + ": the id of " + semantic + " is not a non-negative integer");
            const draco::PointAttribute* attribute = mesh->GetAttributeByUniqueId(static_cast<std::uint32_t>(*id));
            if (!attribute) {
                fail(label + ": attribute " + semantic + " has Draco id " + str(*id) +
                     ", which the compressed data does not contain");
            }
            if (!primitive.attributes.contains(semantic)) {
                fail(label + ": attribute " + semantic + " is compressed but not listed in the primitive's attributes");
            }
            by_semantic[semantic] = attribute;
        }

        struct Wanted {
            const char* semantic;
            int type;
            std::vector<float>* out;
        };
        const Wanted wanted[] = {{"POSITION", TINYGLTF_TYPE_VEC3, &streams.positions},
                                 {"NORMAL", TINYGLTF_TYPE_VEC3, &streams.normals},
                                 {"TANGENT", TINYGLTF_TYPE_VEC4, &streams.tangents},
                                 {"TEXCOORD_0", TINYGLTF_TYPE_VEC2, &streams.uvs}};
        std::set<std::string> compressed;
        for (const Wanted& w : wanted) {
            const auto found = by_semantic.find(w.semantic);
            if (found == by_semantic.end()) continue;
            compressed.insert(w.semantic);
            const AccessorData data =
                attribute(*attribute_index(primitive, w.semantic), w.semantic, w.type, where, streams.vertex_count);
            const draco::PointAttribute& source = *found->second;
            if (source.num_components() != data.components) {
                fail(label + ": " + w.semantic + " has " + str(int{source.num_components()}) +
                     " components in the Draco data, but " + data.label + " has " +
                     str(std::uint64_t{data.components}));
            }
            std::vector<float>& out = *w.out;
            out.assign(static_cast<std::size_t>(streams.vertex_count) * data.components, 0.0f);
            for (std::uint32_t i = 0; i < mesh->num_points(); ++i) {
                const draco::AttributeValueIndex value = source.mapped_index(draco::PointIndex(i));
                if (value.value() >= source.size() ||
                    !source.ConvertValue<float>(value, static_cast<std::int8_t>(data.components),
                                                &out[std::size_t(i) * data.components])) {
                    fail(label + ": " + w.semantic + " value of point " + str(std::uint64_t{i}) + " cannot be read");
                }
            }
            for (std::size_t i = 0; i < out.size(); ++i) {
                if (!std::isfinite(out[i])) fail(label + ": " + w.semantic + " holds a value that is not finite");
            }
        }
        // Attributes outside the extension are stored uncompressed, in their accessors.
        read_plain_attributes(primitive, where, streams, compressed);

        const std::uint64_t corners = std::uint64_t{mesh->num_faces()} * 3;
        if (indices && indices->count != corners) {
            fail(label + ": the Draco data has " + str(std::uint64_t{mesh->num_faces()}) + " triangles (" +
                 str(corners) + " indices), but " + indices->label + " says " + str(indices->count));
        }
        check_vertex_room(corners, sizeof(std::uint32_t), label);
        streams.indices.resize(static_cast<std::size_t>(corners));
        for (std::uint32_t f = 0; f < mesh->num_faces(); ++f) {
            const draco::Mesh::Face& face = mesh->face(draco::FaceIndex(f));
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t point = face[k].value();
                if (point >= streams.vertex_count) {
                    fail(label + ": triangle " + str(std::uint64_t{f}) + " uses a point past the end");
                }
                streams.indices[std::size_t(f) * 3 + k] = point;
            }
        }
        streams.indexed = true;
        return streams;
    }

    // Vertex/index arrays for a triangle list: strips and fans are unrolled, missing normals become
    // flat normals (the spec's rule; the triangles stop sharing vertices), missing tangents are made.
    MeshData build_mesh(Streams streams, int mode, const std::string& where) {
        const std::uint64_t corners = streams.indexed ? streams.indices.size() : streams.vertex_count;
        auto corner = [&](std::uint64_t i) -> std::uint32_t {
            return streams.indexed ? streams.indices[i] : static_cast<std::uint32_t>(i);
        };
        std::vector<std::uint32_t> triangles;
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            if (corners % 3 != 0) {
                note(where + ": " + str(corners % 3) + " trailing indices do not make a triangle; dropped");
            }
            charge_vertex_bytes(corners / 3 * 3 * sizeof(std::uint32_t), where);
            triangles.reserve(static_cast<std::size_t>(corners / 3 * 3));
            for (std::uint64_t i = 0; i + 2 < corners; i += 3) {
                triangles.insert(triangles.end(), {corner(i), corner(i + 1), corner(i + 2)});
            }
        } else if (corners >= 3) {
            const std::uint64_t count = corners - 2;
            charge_vertex_bytes(count * 3 * sizeof(std::uint32_t), where);
            triangles.reserve(static_cast<std::size_t>(count * 3));
            for (std::uint64_t i = 0; i < count; ++i) {
                if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                    // Every other triangle of a strip is wound the other way; swapping two corners keeps
                    // all of them counter-clockwise (the spec's ordering).
                    if (i % 2 == 0) {
                        triangles.insert(triangles.end(), {corner(i), corner(i + 1), corner(i + 2)});
                    } else {
                        triangles.insert(triangles.end(), {corner(i), corner(i + 2), corner(i + 1)});
                    }
                } else {
                    triangles.insert(triangles.end(), {corner(i + 1), corner(i + 2), corner(0)});
                }
            }
        }
        streams.indices.clear();
        streams.indices.shrink_to_fit();

        MeshData mesh;
        const bool has_normals = !streams.normals.empty();
        const bool has_uvs = !streams.uvs.empty();
        auto make_vertex = [&](std::uint32_t i) {
            Vertex v{};
            v.position = {streams.positions[i * 3], streams.positions[i * 3 + 1], streams.positions[i * 3 + 2]};
            if (has_normals) {
                v.normal =
                    safe_normalize({streams.normals[i * 3], streams.normals[i * 3 + 1], streams.normals[i * 3 + 2]},
                                   glm::vec3(0, 1, 0));
            }
            if (has_uvs) v.uv = {streams.uvs[i * 2], streams.uvs[i * 2 + 1]};
            return v;
        };
        if (has_normals) {
            charge_vertex_bytes(streams.vertex_count * sizeof(Vertex), where);
            mesh.vertices.resize(static_cast<std::size_t>(streams.vertex_count));
            for (std::uint32_t i = 0; i < streams.vertex_count; ++i) mesh.vertices[i] = make_vertex(i);
            mesh.indices = std::move(triangles);
        } else {
            charge_vertex_bytes(triangles.size() * sizeof(Vertex), where);
            mesh.vertices.reserve(triangles.size());
            for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
                Vertex a = make_vertex(triangles[t]), b = make_vertex(triangles[t + 1]),
                       c = make_vertex(triangles[t + 2]);
                const glm::vec3 n =
                    safe_normalize(glm::cross(b.position - a.position, c.position - a.position), glm::vec3(0, 1, 0));
                a.normal = b.normal = c.normal = n;
                mesh.vertices.insert(mesh.vertices.end(), {a, b, c});
            }
            mesh.indices.resize(mesh.vertices.size());
            for (std::size_t i = 0; i < mesh.indices.size(); ++i) mesh.indices[i] = static_cast<std::uint32_t>(i);
        }
        // Tangents given in the file are kept only where the file's normals are (they are defined
        // against those normals); otherwise they are derived from the UVs.
        if (has_normals && !streams.tangents.empty()) {
            for (std::uint32_t i = 0; i < streams.vertex_count; ++i) {
                const glm::vec3 t =
                    safe_normalize({streams.tangents[i * 4], streams.tangents[i * 4 + 1], streams.tangents[i * 4 + 2]},
                                   any_perpendicular(mesh.vertices[i].normal));
                mesh.vertices[i].tangent = glm::vec4(t, streams.tangents[i * 4 + 3] < 0.0f ? -1.0f : 1.0f);
            }
        } else {
            generate_tangents(mesh.vertices, mesh.indices);
        }
        compute_bounds(mesh);
        return mesh;
    }

    // ---- textures and materials ------------------------------------------------------------------

    const RgbaImage& image(int index, const std::string& who) {
        if (const auto it = images_.find(index); it != images_.end()) return it->second;
        if (index < 0 || static_cast<std::size_t>(index) >= images_json_.size()) {
            fail(who + ": image " + str(index) + " does not exist");
        }
        const std::string label = "image " + str(index);
        const Json& object = images_json_[static_cast<std::size_t>(index)];
        if (!object.is_object()) fail(label + " is not a JSON object");
        const auto uri = object.find("uri");
        const auto view = object.find("bufferView");
        if (uri != object.end() && view != object.end()) fail(label + " has both a uri and a bufferView");
        std::vector<std::uint8_t> owned;
        std::span<const std::uint8_t> bytes;
        if (view != object.end()) {
            if (!view->is_number_integer() || view->get<std::int64_t>() > INT_MAX) {
                fail(label + ": bufferView is not a valid index");
            }
            bytes = view_bytes(static_cast<int>(view->get<std::int64_t>()), label);
        } else if (uri != object.end()) {
            if (!uri->is_string()) fail(label + ": uri is not a string");
            owned = read_uri(uri->get<std::string>(), label);
            bytes = owned;
        } else {
            fail(label + " has neither a uri nor a bufferView");
        }
        return images_.emplace(index, decode_image(bytes, path_ + ": " + label)).first->second;
    }

    static TextureWrap wrap_mode(int mode) {
        if (mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return TextureWrap::ClampToEdge;
        if (mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return TextureWrap::MirroredRepeat;
        return TextureWrap::Repeat;
    }

    // A material's texture slot: checked, noted, and recorded so the textures can be made in file order.
    void use_texture(int index, int tex_coord, const tinygltf::ExtensionMap& extensions, bool srgb,
                     const std::string& who) {
        if (index == -1) return;
        if (index < 0 || static_cast<std::size_t>(index) >= model_.textures.size()) {
            fail(who + ": texture " + str(index) + " does not exist");
        }
        if (tex_coord != 0) note(who + " uses TEXCOORD_" + str(tex_coord) + "; it is sampled with TEXCOORD_0");
        if (extensions.contains("KHR_texture_transform")) note("KHR_texture_transform is ignored");
        texture_uses_.insert({index, srgb});
    }

    scene::TextureHandle texture_handle(int index, bool srgb) const {
        return index == -1 ? scene::TextureHandle{} : textures_.at({index, srgb});
    }

    // glTF textures that show the same image through the same sampler in the same colour space
    // become one TextureAsset.
    void create_texture(int index, bool srgb) {
        const tinygltf::Texture& source = model_.textures[static_cast<std::size_t>(index)];
        const std::string label = "texture " + str(index);
        if (source.source == -1) {
            note(label + " has no PNG/JPEG image (only extension sources); materials use it as if absent");
            textures_[{index, srgb}] = scene::TextureHandle{};
            return;
        }
        if (source.sampler < -1 || source.sampler >= static_cast<int>(model_.samplers.size())) {
            fail(label + ": sampler " + str(source.sampler) + " does not exist");
        }
        const std::tuple<int, int, bool> key{source.source, source.sampler, srgb};
        if (const auto it = shared_textures_.find(key); it != shared_textures_.end()) {
            textures_[{index, srgb}] = it->second;
            return;
        }
        TextureAsset asset;
        asset.srgb = srgb;
        if (source.sampler >= 0) {
            const tinygltf::Sampler& sampler = model_.samplers[static_cast<std::size_t>(source.sampler)];
            asset.wrap_u = wrap_mode(sampler.wrapS);
            asset.wrap_v = wrap_mode(sampler.wrapT);
            asset.mag_filter =
                sampler.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? TextureFilter::Nearest : TextureFilter::Linear;
            switch (sampler.minFilter) {
                case TINYGLTF_TEXTURE_FILTER_NEAREST:
                    asset.min_filter = TextureFilter::Nearest;
                    asset.mipmaps = false;
                    break;
                case TINYGLTF_TEXTURE_FILTER_LINEAR:
                    asset.min_filter = TextureFilter::Linear;
                    asset.mipmaps = false;
                    break;
                case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
                case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
                    asset.min_filter = TextureFilter::Nearest;
                    break;
                default:
                    asset.min_filter = TextureFilter::Linear;
                    break;
            }
        }
        const RgbaImage* found = nullptr;
        try {
            found = &image(source.source, label);
        } catch (const MissingData& missing) {
            note(label + " reads " + missing.what + "; materials use it as if absent");
            textures_[{index, srgb}] = scene::TextureHandle{};
            return;
        }
        const RgbaImage& pixels = *found;
        // A full mip chain costs a third more than the image.
        const std::uint64_t base = pixels.pixels.size();
        const std::uint64_t cost = asset.mipmaps ? base + base / 3 + 4 : base;
        if (texture_bytes_ + cost > limits_.max_texture_bytes) {
            fail(label + ": the scene's textures would take more than the " + size_text(limits_.max_texture_bytes) +
                 " this loader accepts");
        }
        texture_bytes_ += cost;
        asset.name = !source.name.empty() ? source.name : image_name(source.source);
        if (asset.mipmaps) {
            asset.mips = build_mips(pixels, srgb);
        } else {
            asset.mips.push_back(pixels);
        }
        const scene::TextureHandle handle{static_cast<std::uint32_t>(scene_.textures.size())};
        scene_.textures.push_back(std::move(asset));
        shared_textures_[key] = handle;
        textures_[{index, srgb}] = handle;
    }

    std::string image_name(int index) const {
        const Json& object = images_json_[static_cast<std::size_t>(index)];
        const auto name = object.find("name");
        if (name != object.end() && name->is_string() && !name->get_ref<const std::string&>().empty()) {
            return name->get<std::string>();
        }
        const auto uri = object.find("uri");
        if (uri != object.end() && uri->is_string() && uri->get_ref<const std::string&>().rfind("data:", 0) != 0) {
            return uri->get<std::string>();
        }
        return "image " + str(index);
    }

    void load_materials() {
        // First the slots, so that textures are made in the file's order, whichever material uses them first.
        for (std::size_t i = 0; i < model_.materials.size(); ++i) {
            const tinygltf::Material& source = model_.materials[i];
            const std::string who = "material " + str(std::uint64_t{i});
            const tinygltf::TextureInfo& base = source.pbrMetallicRoughness.baseColorTexture;
            use_texture(base.index, base.texCoord, base.extensions, true, who + " baseColorTexture");
            use_texture(source.normalTexture.index, source.normalTexture.texCoord, source.normalTexture.extensions,
                        false, who + " normalTexture");
            use_texture(source.occlusionTexture.index, source.occlusionTexture.texCoord,
                        source.occlusionTexture.extensions, false, who + " occlusionTexture");
            use_texture(source.emissiveTexture.index, source.emissiveTexture.texCoord,
                        source.emissiveTexture.extensions, true, who + " emissiveTexture");
            if (source.pbrMetallicRoughness.metallicRoughnessTexture.index >= 0) {
                note("metallicRoughnessTexture is not used (scene::Material has no metallic/roughness map)");
            }
        }
        for (const auto& [index, srgb] : texture_uses_) create_texture(index, srgb);

        for (std::size_t i = 0; i < model_.materials.size(); ++i) {
            const tinygltf::Material& source = model_.materials[i];
            const std::string who = "material " + str(std::uint64_t{i});
            const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
            scene::Material material;
            if (pbr.baseColorFactor.size() != 4 || !finite(pbr.baseColorFactor)) {
                fail(who + ": baseColorFactor must be 4 numbers");
            }
            material.albedo = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2],
                                        pbr.baseColorFactor[3]);
            material.albedo_texture = texture_handle(pbr.baseColorTexture.index, true);
            const double metallic = pbr.metallicFactor, roughness = pbr.roughnessFactor;
            if (!std::isfinite(metallic) || !std::isfinite(roughness)) {
                fail(who + ": metallic/roughness factor is not a number");
            }
            material.metallic = static_cast<float>(std::clamp(metallic, 0.0, 1.0));
            material.smoothness = static_cast<float>(1.0 - std::clamp(roughness, 0.0, 1.0));
            material.normal_map = texture_handle(source.normalTexture.index, false);
            material.normal_scale = static_cast<float>(source.normalTexture.scale);
            material.occlusion_map = texture_handle(source.occlusionTexture.index, false);
            material.occlusion_strength = static_cast<float>(std::clamp(source.occlusionTexture.strength, 0.0, 1.0));
            if (!source.emissiveFactor.empty()) {
                if (source.emissiveFactor.size() != 3 || !finite(source.emissiveFactor)) {
                    fail(who + ": emissiveFactor must be 3 numbers");
                }
                material.emission =
                    glm::vec3(source.emissiveFactor[0], source.emissiveFactor[1], source.emissiveFactor[2]);
            }
            if (const tinygltf::Value* strength = extension(source.extensions, "KHR_materials_emissive_strength")) {
                const tinygltf::Value* value = member(*strength, "emissiveStrength");
                if (value) {
                    const auto k = number(value);
                    if (!k || *k < 0) {
                        fail(who + ": KHR_materials_emissive_strength.emissiveStrength must be a number >= 0");
                    }
                    material.emission *= static_cast<float>(*k);
                }
            }
            material.emission_map = texture_handle(source.emissiveTexture.index, true);
            if (!std::isfinite(source.normalTexture.scale) || !std::isfinite(source.alphaCutoff)) {
                fail(who + ": normalTexture.scale or alphaCutoff is not a number");
            }

            const tinygltf::Value* mode_extra = member(source.extras, "renderingMode");
            if (source.alphaMode == "OPAQUE") {
                material.mode = scene::RenderingMode::Opaque;
            } else if (source.alphaMode == "MASK") {
                material.mode = scene::RenderingMode::Cutout;
                material.alpha_cutoff = static_cast<float>(std::max(source.alphaCutoff, 0.0));
            } else if (source.alphaMode == "BLEND") {
                material.mode = scene::RenderingMode::Fade;
                if (mode_extra && mode_extra->IsString() && mode_extra->Get<std::string>() == "transparent") {
                    material.mode = scene::RenderingMode::Transparent;
                }
            } else {
                fail(who + ": alphaMode " + in_quotes(source.alphaMode) + " is not OPAQUE, MASK or BLEND");
            }
            if (mode_extra) {
                const bool known = mode_extra->IsString() && (mode_extra->Get<std::string>() == "transparent" ||
                                                              mode_extra->Get<std::string>() == "fade");
                if (!known) {
                    note(who + ": extras.renderingMode must be \"transparent\" or \"fade\"; ignored");
                } else if (source.alphaMode != "BLEND") {
                    note(who + ": extras.renderingMode applies to alphaMode BLEND only; ignored");
                }
            }
            if (const tinygltf::Value* deferred = member(source.extras, "deferred")) {
                if (deferred->IsBool()) {
                    material.supports_deferred = deferred->Get<bool>();
                } else {
                    note(who + ": extras.deferred must be true or false; ignored");
                }
            }
            if (source.doubleSided) {
                note("double-sided materials are drawn one-sided (scene::Material has no flag for it)");
            }
            scene_.materials.push_back(material);
        }
    }

    // ---- cameras and lights ----------------------------------------------------------------------

    void load_cameras_and_lights() {
        constexpr double kPi = std::numbers::pi;
        for (std::size_t i = 0; i < model_.cameras.size(); ++i) {
            const tinygltf::Camera& source = model_.cameras[i];
            const std::string who = "camera " + str(std::uint64_t{i});
            scene::Camera camera;
            if (source.type == "perspective") {
                const tinygltf::PerspectiveCamera& p = source.perspective;
                double yfov = p.yfov;
                if (!(yfov > 0.0 && yfov < kPi)) {
                    if (!std::isfinite(yfov) || yfov <= 0.0) {
                        fail(who + ": yfov " + str(yfov) + " is not a positive angle");
                    }
                    yfov = std::min(yfov, kPi * 179.0 / 180.0);
                    note(who + ": yfov " + str(p.yfov) + " is not below pi; using 179 degrees");
                }
                if (!(p.znear > 0.0 && std::isfinite(p.znear))) {
                    fail(who + ": znear " + str(p.znear) + " is not positive");
                }
                camera.fov_y_degrees = static_cast<float>(yfov * 180.0 / kPi);
                camera.near_plane = static_cast<float>(p.znear);
                if (p.zfar == 0.0) {
                    // glTF's infinite projection: the engine's cameras have a far plane, so pick one far away.
                    camera.far_plane = static_cast<float>(std::max(1000.0, p.znear * 1.0e5));
                    note(who + " has no zfar (infinite); using " + str(double{camera.far_plane}));
                } else if (!(p.zfar > p.znear && std::isfinite(p.zfar))) {
                    fail(who + ": zfar " + str(p.zfar) + " is not greater than znear " + str(p.znear));
                } else {
                    camera.far_plane = static_cast<float>(p.zfar);
                }
            } else if (source.type == "orthographic") {
                const tinygltf::OrthographicCamera& o = source.orthographic;
                if (!(o.ymag != 0.0 && std::isfinite(o.ymag))) fail(who + ": ymag must be a non-zero number");
                if (!(o.znear >= 0.0 && o.zfar > o.znear && std::isfinite(o.zfar))) {
                    fail(who + ": znear " + str(o.znear) + " and zfar " + str(o.zfar) +
                         " must satisfy 0 <= znear < zfar");
                }
                camera.orthographic = true;
                camera.ortho_size = static_cast<float>(std::fabs(o.ymag));
                camera.near_plane = static_cast<float>(o.znear);
                camera.far_plane = static_cast<float>(o.zfar);
            } else {
                fail(who + ": type " + in_quotes(source.type) + " is not perspective or orthographic");
            }
            cameras_.push_back(camera);
        }

        for (std::size_t i = 0; i < model_.lights.size(); ++i) {
            const tinygltf::Light& source = model_.lights[i];
            const std::string who = "KHR_lights_punctual light " + str(std::uint64_t{i});
            scene::Light light;
            if (source.type == "directional") {
                light.type = scene::LightType::Directional;
            } else if (source.type == "point") {
                light.type = scene::LightType::Point;
            } else if (source.type == "spot") {
                light.type = scene::LightType::Spot;
                const double inner = source.spot.innerConeAngle, outer = source.spot.outerConeAngle;
                if (!(outer > 0.0 && outer <= kPi / 2 && inner >= 0.0 && inner < outer)) {
                    fail(who + ": spot angles must satisfy 0 <= innerConeAngle < outerConeAngle <= pi/2 (got " +
                         str(inner) + ", " + str(outer) + ")");
                }
                light.spot_angle_degrees = static_cast<float>(2.0 * outer * 180.0 / kPi);
            } else {
                // Light types may be added by later versions of the extension; such a light is left out.
                note(who + ": type " + in_quotes(source.type) +
                     " is not directional, point or spot; the light is left out");
                lights_.emplace_back();
                continue;
            }
            if (!source.color.empty()) {
                if (source.color.size() != 3 || !finite(source.color)) fail(who + ": color must be 3 numbers");
                light.color = glm::vec3(source.color[0], source.color[1], source.color[2]);
            }
            if (!(source.intensity >= 0.0 && std::isfinite(source.intensity))) fail(who + ": intensity must be >= 0");
            // glTF's units are kept: candela for point and spot lights, lux for directional ones.
            light.intensity = static_cast<float>(source.intensity);
            if (!(source.range >= 0.0 && std::isfinite(source.range))) fail(who + ": range must be > 0");
            if (source.range > 0.0) {
                light.range = static_cast<float>(source.range);
            } else if (light.type != scene::LightType::Directional) {
                // No range means the inverse-square falloff never ends; the engine's lights need an end.
                // Cut where I/d^2 of the brightest channel falls to 1/256, one step of an 8-bit output.
                const double peak = source.intensity * std::max({light.color.r, light.color.g, light.color.b, 0.0f});
                light.range = static_cast<float>(std::clamp(std::sqrt(peak * 256.0), 0.1, 10000.0));
            }
            lights_.push_back(light);
        }
    }

    // ---- nodes -----------------------------------------------------------------------------------

    static void decompose(const std::vector<double>& m, NodeAsset& node, bool& exact) {
        const glm::vec3 c0(m[0], m[1], m[2]), c1(m[4], m[5], m[6]), c2(m[8], m[9], m[10]);
        node.translation = glm::vec3(m[12], m[13], m[14]);
        glm::vec3 scale(glm::length(c0), glm::length(c1), glm::length(c2));
        exact = m[3] == 0.0 && m[7] == 0.0 && m[11] == 0.0 && m[15] == 1.0;
        if (scale.x <= 0.0f || scale.y <= 0.0f || scale.z <= 0.0f) {
            node.scale = scale;
            node.rotation = glm::quat(1, 0, 0, 0);
            return;
        }
        if (glm::dot(glm::cross(c0, c1), c2) < 0.0f) scale.x = -scale.x;
        const glm::mat3 rotation(c0 / scale.x, c1 / scale.y, c2 / scale.z);
        // A sheared matrix has no exact TRS form.
        const float shear = std::fabs(glm::dot(rotation[0], rotation[1])) +
                            std::fabs(glm::dot(rotation[0], rotation[2])) +
                            std::fabs(glm::dot(rotation[1], rotation[2]));
        if (shear > 1e-3f) exact = false;
        node.scale = scale;
        node.rotation = glm::normalize(glm::quat_cast(rotation));
    }

    // glTF's node graph must be a forest. A node listed as the child of several parents (instances,
    // as in the CubeScaledInstances sample) is copied under each, up to limits_.max_nodes nodes in
    // all; a loop is refused.
    void load_nodes() {
        const std::size_t count = model_.nodes.size();
        std::vector<std::uint32_t> parents(count, 0);
        std::vector<int> first_parent(count, -1);
        for (std::size_t i = 0; i < count; ++i) {
            for (const int child : model_.nodes[i].children) {
                if (child < 0 || static_cast<std::size_t>(child) >= count) {
                    fail("node " + str(std::uint64_t{i}) + ": child " + str(child) + " does not exist");
                }
                if (parents[child]++ == 0) first_parent[child] = static_cast<int>(i);
            }
        }
        find_loops();
        for (std::size_t i = 0; i < count; ++i) {
            if (parents[i] > 1) {
                note("node " + str(std::uint64_t{i}) + " has " + str(std::uint64_t{parents[i]}) +
                     " parents; it and its children are copied under each");
            }
        }

        std::vector<int> roots;
        const int scene_index = selected_scene();
        if (scene_index >= 0) {
            std::set<int> seen;
            for (const int node : model_.scenes[static_cast<std::size_t>(scene_index)].nodes) {
                const std::string who = "scene " + str(scene_index);
                if (node < 0 || static_cast<std::size_t>(node) >= count) {
                    fail(who + ": node " + str(node) + " does not exist");
                }
                if (parents[node] != 0) {
                    fail(who + " lists node " + str(node) + " as a root, but it is a child of node " +
                         str(first_parent[node]));
                }
                if (seen.insert(node).second) roots.push_back(node);
            }
        } else {
            for (std::size_t i = 0; i < count; ++i) {
                if (parents[i] == 0) roots.push_back(static_cast<int>(i));
            }
        }

        // Depth-first, parents before children, children in the file's order.
        std::vector<std::optional<NodeAsset>> converted(count);
        std::vector<std::pair<int, std::uint32_t>> stack; // glTF node, index of its parent's copy
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, kNone);
        while (!stack.empty()) {
            const auto [index, parent] = stack.back();
            stack.pop_back();
            if (scene_.nodes.size() >= limits_.max_nodes) {
                fail("the node hierarchy has more than " + str(std::uint64_t{limits_.max_nodes}) +
                     " nodes once nodes shared by several parents are copied under each");
            }
            std::optional<NodeAsset>& node = converted[static_cast<std::size_t>(index)];
            if (!node) node = convert_node(index);
            const std::uint32_t copy = static_cast<std::uint32_t>(scene_.nodes.size());
            scene_.nodes.push_back(*node);
            scene_.nodes.back().parent = parent;
            const std::vector<int>& children = model_.nodes[static_cast<std::size_t>(index)].children;
            for (auto it = children.rbegin(); it != children.rend(); ++it) stack.emplace_back(*it, copy);
        }
    }

    // Depth-first over the child lists; a child that is still on the walk closes a loop.
    void find_loops() const {
        const std::size_t count = model_.nodes.size();
        std::vector<std::uint8_t> state(count, 0);     // 0 not seen, 1 on the current walk, 2 done
        std::vector<std::pair<int, std::size_t>> walk; // node, next child to visit
        for (std::size_t start = 0; start < count; ++start) {
            if (state[start] != 0) continue;
            walk.emplace_back(static_cast<int>(start), 0);
            state[start] = 1;
            while (!walk.empty()) {
                auto& [node, next] = walk.back();
                const std::vector<int>& children = model_.nodes[static_cast<std::size_t>(node)].children;
                if (next == children.size()) {
                    state[node] = 2;
                    walk.pop_back();
                    continue;
                }
                const int child = children[next++];
                if (state[child] == 1) {
                    std::string chain;
                    auto it =
                        std::find_if(walk.begin(), walk.end(), [&](const auto& step) { return step.first == child; });
                    for (; it != walk.end(); ++it) chain += "node " + str(it->first) + " -> ";
                    fail("node loop: " + chain + "node " + str(child) + " (each is the parent of the next)");
                }
                if (state[child] == 0) {
                    state[child] = 1;
                    walk.emplace_back(child, 0);
                }
            }
        }
    }

    // The default scene, else scene 0, else -1 (no scenes: every root node is loaded).
    int selected_scene() const {
        if (model_.defaultScene >= 0 && static_cast<std::size_t>(model_.defaultScene) < model_.scenes.size()) {
            return model_.defaultScene;
        }
        if (model_.defaultScene != -1) fail("the default scene " + str(model_.defaultScene) + " does not exist");
        return model_.scenes.empty() ? -1 : 0;
    }

    NodeAsset convert_node(int index) {
        const tinygltf::Node& source = model_.nodes[static_cast<std::size_t>(index)];
        const std::string who = "node " + str(index);
        NodeAsset node;
        node.name = source.name.empty() ? who : source.name;
        if (!source.matrix.empty()) {
            if (source.matrix.size() != 16 || !finite(source.matrix)) fail(who + ": matrix must be 16 numbers");
            bool exact = true;
            decompose(source.matrix, node, exact);
            if (!exact) {
                note(who + ": its matrix is not a pure translation/rotation/scale; shear or projection dropped");
            }
        } else {
            if (!source.translation.empty()) {
                if (source.translation.size() != 3 || !finite(source.translation)) {
                    fail(who + ": translation must be 3 numbers");
                }
                node.translation = glm::vec3(source.translation[0], source.translation[1], source.translation[2]);
            }
            if (!source.rotation.empty()) {
                if (source.rotation.size() != 4 || !finite(source.rotation)) fail(who + ": rotation must be 4 numbers");
                const glm::quat q(static_cast<float>(source.rotation[3]), static_cast<float>(source.rotation[0]),
                                  static_cast<float>(source.rotation[1]), static_cast<float>(source.rotation[2]));
                const float length = glm::length(q);
                if (!(length > 1e-6f)) fail(who + ": rotation is not a unit quaternion");
                node.rotation = q / length;
            }
            if (!source.scale.empty()) {
                if (source.scale.size() != 3 || !finite(source.scale)) fail(who + ": scale must be 3 numbers");
                node.scale = glm::vec3(source.scale[0], source.scale[1], source.scale[2]);
            }
        }
        if (source.mesh < -1 || source.mesh >= static_cast<int>(model_.meshes.size())) {
            fail(who + ": mesh " + str(source.mesh) + " does not exist");
        }
        if (source.mesh >= 0) node.meshes = mesh_primitives_[static_cast<std::size_t>(source.mesh)];
        if (source.camera < -1 || source.camera >= static_cast<int>(cameras_.size())) {
            fail(who + ": camera " + str(source.camera) + " does not exist");
        }
        if (source.camera >= 0) node.camera = cameras_[static_cast<std::size_t>(source.camera)];
        if (const tinygltf::Value* lights = extension(source.extensions, "KHR_lights_punctual")) {
            const auto light = integer(member(*lights, "light"));
            if (!light || *light < 0 || *light >= static_cast<std::int64_t>(lights_.size())) {
                fail(who + ": KHR_lights_punctual light does not exist");
            }
            node.light = lights_[static_cast<std::size_t>(*light)];
        }
        if (const tinygltf::Value* probe = member(source.extras, "reflectionProbe")) {
            node.probe = read_probe(*probe, who + ": extras.reflectionProbe");
        }
        return node;
    }

    scene::ReflectionProbe read_probe(const tinygltf::Value& value, const std::string& who) const {
        if (!value.IsObject()) fail(who + " is not an object");
        scene::ReflectionProbe probe;
        if (const tinygltf::Value* v = member(value, "boxSize")) {
            const auto size = vec3(v);
            if (!size || size->x <= 0 || size->y <= 0 || size->z <= 0) {
                fail(who + ".boxSize must be 3 positive numbers");
            }
            probe.box_size = *size;
        }
        if (const tinygltf::Value* v = member(value, "centerOffset")) {
            const auto offset = vec3(v);
            if (!offset) fail(who + ".centerOffset must be 3 numbers");
            probe.center_offset = *offset;
        }
        if (const tinygltf::Value* v = member(value, "importance")) {
            const auto importance = integer(v);
            if (!importance) fail(who + ".importance must be an integer");
            probe.importance = static_cast<int>(*importance);
        }
        if (const tinygltf::Value* v = member(value, "blendDistance")) {
            const auto distance = number(v);
            if (!distance || *distance < 0) fail(who + ".blendDistance must be a number >= 0");
            probe.blend_distance = static_cast<float>(*distance);
        }
        if (const tinygltf::Value* v = member(value, "boxProjection")) {
            if (!v->IsBool()) fail(who + ".boxProjection must be true or false");
            probe.box_projection = v->Get<bool>();
        }
        return probe;
    }

    // ---- environment -----------------------------------------------------------------------------

    void apply_environment(const tinygltf::Value& extras, const std::string& who, glm::vec3& ambient,
                           float& intensity) {
        if (!extras.IsObject()) return;
        if (const tinygltf::Value* v = member(extras, "ambient")) {
            const auto colour = vec3(v);
            if (!colour) fail(who + ".ambient must be 3 numbers");
            ambient = *colour;
        }
        if (const tinygltf::Value* v = member(extras, "ambientIntensity")) {
            const auto k = number(v);
            if (!k || *k < 0) fail(who + ".ambientIntensity must be a number >= 0");
            intensity = static_cast<float>(*k);
        }
        if (const tinygltf::Value* v = member(extras, "reflectionIntensity")) {
            const auto k = number(v);
            if (!k || *k < 0) fail(who + ".reflectionIntensity must be a number >= 0");
            scene_.environment.reflection_intensity = static_cast<float>(*k);
        }
        if (const tinygltf::Value* sky = member(extras, "sky")) {
            if (!sky->IsObject()) fail(who + ".sky is not an object");
            const std::pair<const char*, glm::vec3*> colours[] = {{"zenith", &scene_.environment.sky_zenith},
                                                                  {"horizon", &scene_.environment.sky_horizon},
                                                                  {"ground", &scene_.environment.ground}};
            for (const auto& [key, target] : colours) {
                if (const tinygltf::Value* v = member(*sky, key)) {
                    const auto colour = vec3(v);
                    if (!colour) fail(who + ".sky." + key + " must be 3 numbers");
                    *target = *colour;
                }
            }
        }
    }

    void load_environment() {
        glm::vec3 ambient = scene_.environment.ambient;
        float intensity = 1.0f;
        apply_environment(model_.asset.extras, "asset.extras", ambient, intensity);
        if (const int scene_index = selected_scene(); scene_index >= 0) {
            apply_environment(model_.scenes[static_cast<std::size_t>(scene_index)].extras,
                              "scene " + str(scene_index) + " extras", ambient, intensity);
        }
        scene_.environment.ambient = ambient * intensity;
    }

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
    std::set<std::pair<int, bool>> texture_uses_;                   // (glTF texture, sRGB) the materials use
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

} // namespace

SceneAsset load_gltf(const std::string& path, const GltfLimits& limits) {
    try {
        return GltfReader(path, limits).read();
    } catch (const Error&) {
        throw;
    } catch (const MissingData& missing) {
        throw Error(path, missing.what);
    } catch (const std::bad_alloc&) {
        throw Error(path, "ran out of memory while loading");
    } catch (const std::exception& error) {
        throw Error(path, std::string("cannot be loaded: ") + error.what());
    }
}

} // namespace engine::assets
