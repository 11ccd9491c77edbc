#include "engine/assets/gltf/reader.hpp"

// Buffers (data URIs, files, the GLB chunk) and accessors, every offset checked.
namespace engine::assets::gltf {

std::vector<std::uint8_t> Reader::read_data_uri(const std::string& uri, const std::string& who) {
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

std::vector<std::uint8_t> Reader::read_uri(const std::string& uri, const std::string& who) {
    if (uri.rfind("data:", 0) == 0) return read_data_uri(uri, who);
    std::string problem;
    const auto file = resolve_relative(uri, folder_, problem);
    if (!file) fail(who + ": " + problem);
    auto bytes = read_whole_file(*file, limits_.max_file_bytes, problem);
    if (!bytes) fail(who + ": " + problem);
    charge_resource(bytes->size(), who);
    return std::move(*bytes);
}

const BufferData& Reader::buffer(int index) {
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

std::span<const std::uint8_t> Reader::view_bytes(int view, const std::string& who) {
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
        fail(label + ": byteStride " + str(std::uint64_t{bv.byteStride}) + " is not a multiple of 4 between 4 and 252");
    }
    return std::span<const std::uint8_t>(buffer.bytes)
        .subspan(static_cast<std::size_t>(bv.byteOffset), static_cast<std::size_t>(bv.byteLength));
}

AccessorData Reader::inspect_accessor(int index, const std::string& role) {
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
    if (a.normalized &&
        (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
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

void Reader::inspect_sparse(const tinygltf::Accessor& a, AccessorData& data) {
    const std::string label = data.label + ": sparse";
    if (a.sparse.count < 1 || static_cast<std::uint64_t>(a.sparse.count) > data.count) {
        fail(label + " count " + str(a.sparse.count) + " is not between 1 and the accessor's count " + str(data.count));
    }
    data.sparse_count = static_cast<std::uint64_t>(a.sparse.count);
    const int index_type = a.sparse.indices.componentType;
    if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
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
    data.sparse_values = locate(a.sparse.values.bufferView, a.sparse.values.byteOffset, data.element_size, "values");
    std::uint64_t previous = 0;
    for (std::uint64_t k = 0; k < data.sparse_count; ++k) {
        const std::uint32_t i = read_unsigned(data.sparse_indices + k * data.sparse_index_size, data.sparse_index_size);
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

std::vector<float> Reader::read_floats(const AccessorData& data) {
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
        const std::uint32_t i = read_unsigned(data.sparse_indices + k * data.sparse_index_size, data.sparse_index_size);
        decode(data.sparse_values + k * data.element_size, &out[std::size_t(i) * n]);
    }
    return out;
}

std::vector<std::uint32_t> Reader::read_uints(const AccessorData& data) {
    const std::uint32_t size = data.element_size;
    std::vector<std::uint32_t> out(static_cast<std::size_t>(data.count), 0u);
    if (data.base) {
        for (std::uint64_t i = 0; i < data.count; ++i) out[i] = read_unsigned(data.base + i * data.stride, size);
    }
    for (std::uint64_t k = 0; k < data.sparse_count; ++k) {
        const std::uint32_t i = read_unsigned(data.sparse_indices + k * data.sparse_index_size, data.sparse_index_size);
        out[i] = read_unsigned(data.sparse_values + k * size, size);
    }
    return out;
}

const tinygltf::Accessor& Reader::accessor_at(int index, const std::string& role) const {
    if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size()) {
        fail(role + ": accessor " + str(index) + " does not exist");
    }
    return model_.accessors[static_cast<std::size_t>(index)];
}

AccessorData Reader::attribute(int index, const std::string& semantic, int type, const std::string& where,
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

AccessorData Reader::index_list(int index, const std::string& where) {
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

std::vector<float> Reader::read_checked_floats(const AccessorData& data) const {
    std::vector<float> values = read_floats(data);
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!std::isfinite(values[i])) {
            fail(data.label + ": element " + str(std::uint64_t{i / data.components}) + " is not a finite number");
        }
    }
    return values;
}

} // namespace engine::assets::gltf
