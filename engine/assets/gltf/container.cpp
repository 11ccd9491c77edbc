#include "engine/assets/gltf/reader.hpp"

// The file: .gltf or .glb, its chunks, the JSON document and the extensions it requires.
namespace engine::assets::gltf {

SceneAsset Reader::read() {
    scene_.source = path_;
    read_container();
    parse_document();
    check_required_extensions();
    buffers_.resize(buffers_json_.size());
    load_cameras_and_lights();
    read_decals(); // before the materials, which make the textures decals use too
    load_materials();
    load_meshes();
    load_nodes();
    load_environment();
    if (dropped_notes_ > 0) scene_.notes.push_back(str(std::uint64_t{dropped_notes_}) + " more notes not shown");
    return std::move(scene_);
}

void Reader::fail(const std::string& what) const { throw Error(path_, what); }

void Reader::note(const std::string& line) {
    if (!note_set_.insert(line).second) return;
    if (scene_.notes.size() < kMaxNotes) {
        scene_.notes.push_back(line);
    } else {
        ++dropped_notes_;
    }
}

void Reader::charge_resource(std::uint64_t bytes, const std::string& who) {
    const auto total = checked_add(resource_bytes_, bytes);
    if (!total || *total > limits_.max_resource_bytes) {
        fail(who + ": the scene's files add up to more than the " + size_text(limits_.max_resource_bytes) +
             " this loader reads for one scene");
    }
    resource_bytes_ = *total;
}

void Reader::charge_vertex_bytes(std::uint64_t bytes, const std::string& who) {
    const auto total = checked_add(vertex_bytes_, bytes);
    if (!total || *total > limits_.max_vertex_bytes) {
        fail(who + " would decode to more than the " + size_text(limits_.max_vertex_bytes) +
             " of vertex and index data this loader accepts for one scene");
    }
    vertex_bytes_ = *total;
}

void Reader::check_vertex_room(std::uint64_t count, std::uint64_t bytes_each, const std::string& who) const {
    const auto bytes = checked_mul(count, bytes_each);
    const auto total = bytes ? checked_add(vertex_bytes_, *bytes) : std::nullopt;
    if (!total || *total > limits_.max_vertex_bytes) {
        fail(who + ": count " + str(count) + " would decode to more than the " + size_text(limits_.max_vertex_bytes) +
             " of vertex and index data this loader accepts");
    }
}

void Reader::read_container() {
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

void Reader::read_glb_chunks() {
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
            fail("GLB chunk " + str(chunk) + " header is truncated at byte " + str(offset) + " (" + str(size - offset) +
                 " bytes left, a chunk header needs 8)");
        }
        const std::uint32_t chunk_length = read_u32(file_.data() + offset);
        const std::uint32_t chunk_type = read_u32(file_.data() + offset + 4);
        const std::uint64_t available = size - offset - 8;
        if (chunk_length > available) {
            fail("GLB chunk " + str(chunk) + " length " + str(std::uint64_t{chunk_length}) +
                 " runs past the end of the file (" + str(available) + " bytes left)");
        }
        if (chunk_length % 4 != 0) {
            fail("GLB chunk " + str(chunk) + " length " + str(std::uint64_t{chunk_length}) + " is not a multiple of 4");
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

void Reader::parse_document() {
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
    const bool ok = parser.LoadASCIIFromString(&model_, &err, &warn, text.c_str(),
                                               static_cast<unsigned int>(text.size()), "", tinygltf::REQUIRE_VERSION);
    if (!ok) fail(one_line(err.empty() ? "tinygltf could not parse the document" : err));
    for (const std::string& line : lines(warn)) note("tinygltf: " + line);
    for (const std::string& line : lines(err)) note("tinygltf: " + line);
}

std::vector<std::string> Reader::lines(const std::string& text) {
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

std::string Reader::one_line(const std::string& text) {
    std::string out;
    for (const std::string& line : lines(text)) out += (out.empty() ? "" : "; ") + line;
    return out;
}

void Reader::check_required_extensions() {
    for (const std::string& name : model_.extensionsRequired) {
        if (!kSupportedRequiredExtensions.contains(name)) {
            fail("requires the extension " + in_quotes(name) + ", which this loader does not support");
        }
    }
}

} // namespace engine::assets::gltf
