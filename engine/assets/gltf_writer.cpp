#include "engine/assets/gltf_writer.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <vector>

#include <glm/common.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "engine/assets/geometry_index.hpp"
#include "engine/assets/scene_instantiate.hpp"
#include "engine/core/error.hpp"

namespace engine::assets {

using geometry::MeshData;
using geometry::Vertex;
namespace {

using Json = nlohmann::ordered_json; // keeps "asset" first and every object in a readable order

static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian; the .bin is a memcpy");

// glTF enums (the spec's numbers).
constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kTriangles = 4;
constexpr int kNearest = 9728;
constexpr int kLinear = 9729;
constexpr int kNearestMipmapNearest = 9984;
constexpr int kLinearMipmapLinear = 9987;
constexpr int kClampToEdge = 33071;
constexpr int kMirroredRepeat = 33648;
constexpr int kRepeat = 10497;

// A file name as a URI reference: anything but unreserved characters is percent-encoded.
std::string uri_for(const std::string& name) {
    std::string uri;
    for (const unsigned char c : name) {
        if (std::isalnum(c) != 0 || c == '-' || c == '.' || c == '_' || c == '~') {
            uri += static_cast<char>(c);
        } else {
            static constexpr char kHex[] = "0123456789ABCDEF";
            uri += '%';
            uri += kHex[c >> 4];
            uri += kHex[c & 15];
        }
    }
    return uri;
}

void write_file_atomically(const std::string& path, const void* data, std::size_t size) {
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
        out.flush();
        if (!out) {
            std::remove(temporary.c_str());
            throw Error(path, "cannot write the file");
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::remove(temporary.c_str());
        throw Error(path, "cannot move the finished file into place");
    }
}

int wrap_mode(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::ClampToEdge:
            return kClampToEdge;
        case TextureWrap::MirroredRepeat:
            return kMirroredRepeat;
        case TextureWrap::Repeat:
            break;
    }
    return kRepeat;
}

class GltfWriter {
public:
    GltfWriter(const SceneAsset& scene, const std::string& path) : scene_(scene), path_(path) {}

    void write() {
        const std::filesystem::path file(path_);
        if (file.extension() != ".gltf") throw Error(path_, "a glTF scene is written as a .gltf file");
        try {
            check_scene_asset(scene_);
        } catch (const Error& error) {
            throw Error(path_, error.what());
        }
        const std::filesystem::path folder = file.parent_path();
        const std::string stem = file.stem().string();

        gltf_["asset"] = {{"version", "2.0"}, {"generator", "deferred-engine write_gltf"}};
        gltf_["scene"] = 0;
        add_geometry();
        add_meshes();
        add_textures(folder, stem);
        add_materials();
        add_nodes();
        add_scene();
        if (!extensions_used_.empty()) gltf_["extensionsUsed"] = extensions_used_;

        if (!buffer_.empty()) {
            const std::string bin = stem + ".bin";
            gltf_["buffers"] = Json::array({{{"byteLength", buffer_.size()}, {"uri", uri_for(bin)}}});
            write_file_atomically((folder / bin).string(), buffer_.data(), buffer_.size());
        }
        const std::string text = gltf_.dump(2) + "\n";
        write_file_atomically(path_, text.data(), text.size());
    }

private:
    // The shortest decimal that reads back as the same float (0.8f is written 0.8, not
    // 0.800000011920929), so files stay readable and still round-trip exactly.
    Json number(float value) const {
        if (!std::isfinite(value)) throw Error(path_, "a scene value is not finite (NaN or infinity)");
        char text[32];
        const char* end = std::to_chars(text, text + sizeof text, value).ptr;
        double shortest = 0.0;
        std::from_chars(text, end, shortest);
        return shortest;
    }
    // Angles convert in double: a reader converting back in double then gets the float it started from.
    double radians(float degrees) const {
        if (!std::isfinite(degrees)) throw Error(path_, "a scene angle is not finite (NaN or infinity)");
        return double(degrees) * std::numbers::pi / 180.0;
    }
    template <int N>
    Json vector(const glm::vec<N, float>& v) const {
        Json array = Json::array();
        for (int i = 0; i < N; ++i) array.push_back(number(v[i]));
        return array;
    }

    std::uint32_t add_view(const void* data, std::size_t size, int target) {
        // Every component is 4 bytes, so 4-byte aligned views keep every accessor aligned.
        while (buffer_.size() % 4 != 0) buffer_.push_back(0);
        const std::size_t offset = buffer_.size();
        buffer_.resize(offset + size);
        std::memcpy(buffer_.data() + offset, data, size);
        Json& views = gltf_["bufferViews"];
        views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}, {"target", target}});
        return static_cast<std::uint32_t>(views.size() - 1);
    }

    template <class T>
    std::uint32_t add_accessor(const std::vector<T>& data, int target, int component_type, const char* type) {
        Json accessor = {{"bufferView", add_view(data.data(), data.size() * sizeof(T), target)},
                         {"componentType", component_type},
                         {"count", data.size()},
                         {"type", type}};
        Json& accessors = gltf_["accessors"];
        accessors.push_back(std::move(accessor));
        return static_cast<std::uint32_t>(accessors.size() - 1);
    }

    // Accessors for each distinct geometry: POSITION, NORMAL, TANGENT, TEXCOORD_0, then indices.
    void add_geometry() {
        GeometryIndex index;
        geometry_of_.resize(scene_.meshes.size());
        for (std::size_t m = 0; m < scene_.meshes.size(); ++m) {
            const MeshData& data = scene_.meshes[m].data;
            const std::uint32_t first = index.find_or_add(data, static_cast<std::uint32_t>(m));
            if (first != m) {
                geometry_of_[m] = geometry_of_[first];
                continue;
            }
            if (data.vertices.empty()) throw Error(path_ + ": mesh " + std::to_string(m), "has no vertices");
            std::vector<glm::vec3> positions, normals;
            std::vector<glm::vec4> tangents;
            std::vector<glm::vec2> uvs;
            glm::vec3 lo = data.vertices.front().position, hi = lo;
            for (const Vertex& v : data.vertices) {
                positions.push_back(v.position);
                normals.push_back(v.normal);
                tangents.push_back(v.tangent);
                uvs.push_back(v.uv);
                lo = glm::min(lo, v.position);
                hi = glm::max(hi, v.position);
            }
            Geometry geometry;
            geometry.position = add_accessor(positions, kArrayBuffer, kFloat, "VEC3");
            gltf_["accessors"][geometry.position]["min"] = vector(lo);
            gltf_["accessors"][geometry.position]["max"] = vector(hi);
            geometry.normal = add_accessor(normals, kArrayBuffer, kFloat, "VEC3");
            geometry.tangent = add_accessor(tangents, kArrayBuffer, kFloat, "VEC4");
            geometry.uv = add_accessor(uvs, kArrayBuffer, kFloat, "VEC2");
            if (!data.indices.empty()) {
                geometry.indices = add_accessor(data.indices, kElementArrayBuffer, kUnsignedInt, "SCALAR");
            }
            geometry_of_[m] = geometry;
        }
    }

    // One glTF mesh per distinct list of node meshes, so nodes drawing the same thing share it.
    void add_meshes() {
        std::map<std::vector<std::uint32_t>, std::uint32_t> mesh_of_list;
        mesh_of_node_.assign(scene_.nodes.size(), kNone);
        for (std::size_t n = 0; n < scene_.nodes.size(); ++n) {
            const std::vector<std::uint32_t>& list = scene_.nodes[n].meshes;
            if (list.empty()) continue;
            const auto [it, inserted] =
                mesh_of_list.try_emplace(list, static_cast<std::uint32_t>(gltf_["meshes"].size()));
            mesh_of_node_[n] = it->second;
            if (!inserted) continue;
            Json primitives = Json::array();
            for (std::uint32_t m : list) {
                const Geometry& g = geometry_of_[m];
                Json primitive = {
                    {"attributes",
                     {{"POSITION", g.position}, {"NORMAL", g.normal}, {"TANGENT", g.tangent}, {"TEXCOORD_0", g.uv}}}};
                if (g.indices != kNone) primitive["indices"] = g.indices;
                if (scene_.meshes[m].material != kNone) primitive["material"] = scene_.meshes[m].material;
                primitive["mode"] = kTriangles;
                primitives.push_back(std::move(primitive));
            }
            Json mesh;
            if (!scene_.meshes[list.front()].data.name.empty()) mesh["name"] = scene_.meshes[list.front()].data.name;
            mesh["primitives"] = std::move(primitives);
            gltf_["meshes"].push_back(std::move(mesh));
        }
    }

    void add_textures(const std::filesystem::path& folder, const std::string& stem) {
        for (std::size_t t = 0; t < scene_.textures.size(); ++t) {
            const TextureAsset& texture = scene_.textures[t];
            if (texture.mips.empty()) throw Error(path_ + ": texture " + std::to_string(t), "has no image");
            const std::string file = stem + "_texture" + std::to_string(t) + ".png";
            write_png((folder / file).string(), texture.mips.front());
            Json image = {{"uri", uri_for(file)}};
            if (!texture.name.empty()) image["name"] = texture.name;
            gltf_["images"].push_back(std::move(image));
            const bool linear = texture.min_filter == TextureFilter::Linear;
            const int min_filter = texture.mipmaps ? (linear ? kLinearMipmapLinear : kNearestMipmapNearest)
                                                   : (linear ? kLinear : kNearest);
            gltf_["samplers"].push_back(
                {{"magFilter", texture.mag_filter == TextureFilter::Linear ? kLinear : kNearest},
                 {"minFilter", min_filter},
                 {"wrapS", wrap_mode(texture.wrap_u)},
                 {"wrapT", wrap_mode(texture.wrap_v)}});
            gltf_["textures"].push_back({{"sampler", t}, {"source", t}});
        }
    }

    void add_materials() {
        for (const scene::Material& material : scene_.materials) {
            Json pbr = {{"baseColorFactor", vector(material.albedo)},
                        {"metallicFactor", number(material.metallic)},
                        {"roughnessFactor", number(1.0f - material.smoothness)}};
            if (material.albedo_texture.valid()) pbr["baseColorTexture"] = {{"index", material.albedo_texture.id}};
            Json out = {{"pbrMetallicRoughness", std::move(pbr)}};
            if (material.normal_map.valid()) {
                out["normalTexture"] = {{"index", material.normal_map.id}, {"scale", number(material.normal_scale)}};
            }
            if (material.occlusion_map.valid()) {
                out["occlusionTexture"] = {{"index", material.occlusion_map.id},
                                           {"strength", number(material.occlusion_strength)}};
            }
            if (material.emission_map.valid()) out["emissiveTexture"] = {{"index", material.emission_map.id}};
            const float brightest = std::max({material.emission.r, material.emission.g, material.emission.b});
            if (brightest > 1.0f) {
                // emissiveFactor stops at 1; the standard extension carries the rest.
                out["emissiveFactor"] = vector(material.emission / brightest);
                out["extensions"]["KHR_materials_emissive_strength"] = {{"emissiveStrength", number(brightest)}};
                use_extension("KHR_materials_emissive_strength");
            } else if (brightest > 0.0f) {
                out["emissiveFactor"] = vector(material.emission);
            }
            switch (material.mode) {
                case scene::RenderingMode::Opaque:
                    break;
                case scene::RenderingMode::Cutout:
                    out["alphaMode"] = "MASK";
                    out["alphaCutoff"] = number(material.alpha_cutoff);
                    break;
                case scene::RenderingMode::Fade:
                    out["alphaMode"] = "BLEND";
                    out["extras"]["renderingMode"] = "fade";
                    break;
                case scene::RenderingMode::Transparent:
                    out["alphaMode"] = "BLEND";
                    out["extras"]["renderingMode"] = "transparent";
                    break;
            }
            if (!material.supports_deferred) out["extras"]["deferred"] = false;
            gltf_["materials"].push_back(std::move(out));
        }
    }

    Json light_json(const scene::Light& light) {
        Json out = {{"color", vector(light.color)}, {"intensity", number(light.intensity)}};
        switch (light.type) {
            case scene::LightType::Directional:
                out["type"] = "directional";
                break;
            case scene::LightType::Point:
                out["type"] = "point";
                out["range"] = number(light.range);
                break;
            case scene::LightType::Spot:
                out["type"] = "spot";
                out["range"] = number(light.range);
                // glTF's cone angles are half angles; ours is the full apex angle. No inner cone.
                out["spot"] = {{"innerConeAngle", 0.0}, {"outerConeAngle", radians(light.spot_angle_degrees) * 0.5}};
                break;
        }
        // Our shadow extras (assets/README.md), defaults left out.
        const scene::Light defaults;
        if (light.shadows != defaults.shadows) out["extras"]["shadows"] = scene::shadow_mode_name(light.shadows);
        if (light.shadow_strength != defaults.shadow_strength) {
            out["extras"]["shadowStrength"] = number(light.shadow_strength);
        }
        if (light.shadow_bias != defaults.shadow_bias) out["extras"]["shadowBias"] = number(light.shadow_bias);
        if (light.shadow_normal_bias != defaults.shadow_normal_bias) {
            out["extras"]["shadowNormalBias"] = number(light.shadow_normal_bias);
        }
        return out;
    }

    Json camera_json(const scene::Camera& camera) const {
        if (camera.orthographic) {
            // xmag is required; the aspect comes from the output, so the square extent stands in.
            return {{"type", "orthographic"},
                    {"orthographic",
                     {{"xmag", number(camera.ortho_size)},
                      {"ymag", number(camera.ortho_size)},
                      {"znear", number(camera.near_plane)},
                      {"zfar", number(camera.far_plane)}}}};
        }
        return {{"type", "perspective"},
                {"perspective",
                 {{"yfov", radians(camera.fov_y_degrees)},
                  {"znear", number(camera.near_plane)},
                  {"zfar", number(camera.far_plane)}}}};
    }

    Json probe_json(const scene::ReflectionProbe& probe) const {
        return {{"boxSize", vector(probe.box_size)},
                {"centerOffset", vector(probe.center_offset)},
                {"importance", probe.importance},
                {"blendDistance", number(probe.blend_distance)},
                {"boxProjection", probe.box_projection},
                {"resolution", probe.resolution},
                {"type", scene::probe_type_name(probe.type)},
                {"refresh", scene::probe_refresh_name(probe.refresh)},
                {"timeSlicing", scene::probe_time_slicing_name(probe.time_slicing)}};
    }

    // Our decal extras (assets/README.md): the colour always, the rest where it differs from the default.
    Json decal_json(const scene::Decal& decal) const {
        const scene::Decal defaults;
        Json out = {{"color", vector(decal.color)}};
        if (decal.albedo_texture.valid()) out["texture"] = decal.albedo_texture.id;
        if (decal.normal_map.valid()) out["normalTexture"] = decal.normal_map.id;
        if (decal.opacity != defaults.opacity) out["opacity"] = number(decal.opacity);
        if (decal.angle_fade != defaults.angle_fade) out["angleFade"] = vector(decal.angle_fade);
        return out;
    }

    void add_nodes() {
        std::vector<std::vector<std::uint32_t>> children(scene_.nodes.size());
        for (std::size_t n = 0; n < scene_.nodes.size(); ++n) {
            const std::uint32_t parent = scene_.nodes[n].parent;
            if (parent == kNone) {
                roots_.push_back(static_cast<std::uint32_t>(n));
            } else {
                children[parent].push_back(static_cast<std::uint32_t>(n));
            }
        }
        for (std::size_t n = 0; n < scene_.nodes.size(); ++n) {
            const NodeAsset& node = scene_.nodes[n];
            Json out;
            if (!node.name.empty()) out["name"] = node.name;
            // Defaults are left out, as glTF exporters do: the reader supplies them.
            if (node.translation != glm::vec3(0.0f)) out["translation"] = vector(node.translation);
            if (node.rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
                const glm::quat& q = node.rotation;
                out["rotation"] = {number(q.x), number(q.y), number(q.z), number(q.w)}; // glTF: x, y, z, w
            }
            if (node.scale != glm::vec3(1.0f)) out["scale"] = vector(node.scale);
            if (!children[n].empty()) out["children"] = children[n];
            if (mesh_of_node_[n] != kNone) out["mesh"] = mesh_of_node_[n];
            if (node.camera) {
                gltf_["cameras"].push_back(camera_json(*node.camera));
                out["camera"] = gltf_["cameras"].size() - 1;
            }
            if (node.light) {
                Json& lights = gltf_["extensions"]["KHR_lights_punctual"]["lights"];
                lights.push_back(light_json(*node.light));
                out["extensions"]["KHR_lights_punctual"] = {{"light", lights.size() - 1}};
                use_extension("KHR_lights_punctual");
            }
            if (node.probe) out["extras"]["reflectionProbe"] = probe_json(*node.probe);
            if (!node.cast_shadows) out["extras"]["castShadows"] = false;
            if (!node.receive_shadows) out["extras"]["receiveShadows"] = false;
            if (!node.receive_decals) out["extras"]["receiveDecals"] = false;
            if (node.decal) out["extras"]["decal"] = decal_json(*node.decal);
            if (out.is_null()) out = Json::object();
            gltf_["nodes"].push_back(std::move(out));
        }
    }

    void add_scene() {
        const EnvironmentAsset& environment = scene_.environment;
        Json scene = {{"nodes", roots_},
                      {"extras",
                       {{"ambientSource", environment.ambient_from_sky ? "skybox" : "color"},
                        {"ambient", vector(environment.ambient)},
                        {"ambientIntensity", environment.ambient_from_sky ? environment.sky_ambient_intensity : 1.0f},
                        {"reflectionIntensity", environment.reflection_intensity},
                        {"sky",
                         {{"zenith", vector(environment.sky_zenith)},
                          {"horizon", vector(environment.sky_horizon)},
                          {"ground", vector(environment.ground)}}}}}};
        gltf_["scenes"] = Json::array({std::move(scene)});
    }

    void use_extension(const char* name) {
        for (const std::string& used : extensions_used_) {
            if (used == name) return;
        }
        extensions_used_.emplace_back(name);
    }

    struct Geometry {
        std::uint32_t position = kNone, normal = kNone, tangent = kNone, uv = kNone, indices = kNone;
    };

    const SceneAsset& scene_;
    const std::string& path_;
    Json gltf_ = Json::object();
    std::vector<std::uint8_t> buffer_;
    std::vector<Geometry> geometry_of_;       // per scene mesh
    std::vector<std::uint32_t> mesh_of_node_; // per node: its glTF mesh, or kNone
    std::vector<std::uint32_t> roots_;
    std::vector<std::string> extensions_used_;
};

} // namespace

void write_gltf(const SceneAsset& scene, const std::string& path) { GltfWriter(scene, path).write(); }

} // namespace engine::assets
