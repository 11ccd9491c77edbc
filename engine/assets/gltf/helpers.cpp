#include "engine/assets/gltf/reader.hpp"

// Free helpers: numbers and text, JSON, base64 and URIs, file hooks, tinygltf values, accessor components.
namespace engine::assets::gltf {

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

} // namespace engine::assets::gltf
