#include "engine/assets/gltf/reader.hpp"

#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>

// Meshes: primitives' vertex streams, Draco decoding, triangle lists and tangents.
namespace engine::assets::gltf {

namespace {

// The vertex streams the engine reads, by glTF semantic, with their type and where they go.
struct WantedStream {
    const char* semantic;
    int type;
    std::vector<float>* out;
};
std::array<WantedStream, 4> wanted_streams(Streams& streams) {
    return {{{"POSITION", TINYGLTF_TYPE_VEC3, &streams.positions},
             {"NORMAL", TINYGLTF_TYPE_VEC3, &streams.normals},
             {"TANGENT", TINYGLTF_TYPE_VEC4, &streams.tangents},
             {"TEXCOORD_0", TINYGLTF_TYPE_VEC2, &streams.uvs}}};
}

} // namespace

void Reader::load_meshes() {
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

int Reader::indices_accessor(const tinygltf::Primitive& primitive, const std::string& where) const {
    const tinygltf::Value* stash = extension(primitive.extensions, kIndicesStash);
    if (!stash) return -1;
    const auto index = integer(member(*stash, "accessor"));
    if (!index || *index < 0 || *index >= static_cast<std::int64_t>(model_.accessors.size())) {
        fail(where + ": the indices accessor does not exist");
    }
    return static_cast<int>(*index);
}

std::optional<int> Reader::attribute_index(const tinygltf::Primitive& primitive, const std::string& semantic) const {
    const auto it = primitive.attributes.find(semantic);
    if (it == primitive.attributes.end()) return std::nullopt;
    return it->second;
}

void Reader::read_plain_attributes(const tinygltf::Primitive& primitive, const std::string& where, Streams& streams,
                                   const std::set<std::string>& skip) {
    const std::array<WantedStream, 4> wanted = wanted_streams(streams);
    for (const WantedStream& w : wanted) {
        if (skip.contains(w.semantic)) continue;
        const auto index = attribute_index(primitive, w.semantic);
        if (!index) continue;
        const AccessorData data = attribute(*index, w.semantic, w.type, where, streams.vertex_count);
        *w.out = read_checked_floats(data);
    }
}

Streams Reader::read_streams(const tinygltf::Primitive& primitive, const std::string& where) {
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
                     str(std::uint64_t{streams.indices[i]}) + ", but the primitive has " + str(streams.vertex_count) +
                     " vertices");
            }
        }
    }
    return streams;
}

Streams Reader::read_draco(const tinygltf::Primitive& primitive, const tinygltf::Value& draco,
                           const std::string& where) {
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

    const std::array<WantedStream, 4> wanted = wanted_streams(streams);
    std::set<std::string> compressed;
    for (const WantedStream& w : wanted) {
        const auto found = by_semantic.find(w.semantic);
        if (found == by_semantic.end()) continue;
        compressed.insert(w.semantic);
        const AccessorData data =
            attribute(*attribute_index(primitive, w.semantic), w.semantic, w.type, where, streams.vertex_count);
        const draco::PointAttribute& source = *found->second;
        if (source.num_components() != data.components) {
            fail(label + ": " + w.semantic + " has " + str(int{source.num_components()}) +
                 " components in the Draco data, but " + data.label + " has " + str(std::uint64_t{data.components}));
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
        fail(label + ": the Draco data has " + str(std::uint64_t{mesh->num_faces()}) + " triangles (" + str(corners) +
             " indices), but " + indices->label + " says " + str(indices->count));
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

MeshData Reader::build_mesh(Streams streams, int mode, const std::string& where) {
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
            v.normal = safe_normalize({streams.normals[i * 3], streams.normals[i * 3 + 1], streams.normals[i * 3 + 2]},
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
            Vertex a = make_vertex(triangles[t]), b = make_vertex(triangles[t + 1]), c = make_vertex(triangles[t + 2]);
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

} // namespace engine::assets::gltf
