// gltf-info FILE: prints what load_gltf makes of a glTF scene, section by section, so a file can be
// checked without running the renderer. Exit codes: 0 loaded, 2 bad flags or a file the loader refuses
// (the loader's message, which names the file and the problem, goes to stderr).
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "engine/assets/gltf_loader.hpp"
#include "engine/core/error.hpp"

namespace {

using namespace engine;

std::string vec(const glm::vec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "(%g, %g, %g)", v.x, v.y, v.z);
    return text;
}

std::string vec(const glm::vec4& v) {
    char text[128];
    std::snprintf(text, sizeof text, "(%g, %g, %g, %g)", v.x, v.y, v.z, v.w);
    return text;
}

std::string texture(scene::TextureHandle handle) { return handle.valid() ? std::to_string(handle.id) : "-"; }

std::string index(std::uint32_t value) { return value == assets::kNone ? "-" : std::to_string(value); }

const char* mode_name(scene::RenderingMode mode) {
    switch (mode) {
        case scene::RenderingMode::Opaque:
            return "opaque";
        case scene::RenderingMode::Cutout:
            return "cutout";
        case scene::RenderingMode::Fade:
            return "fade";
        case scene::RenderingMode::Transparent:
            return "transparent";
    }
    return "?";
}

const char* wrap_name(assets::TextureWrap wrap) {
    switch (wrap) {
        case assets::TextureWrap::Repeat:
            return "repeat";
        case assets::TextureWrap::ClampToEdge:
            return "clamp";
        case assets::TextureWrap::MirroredRepeat:
            return "mirror";
    }
    return "?";
}

const char* filter_name(assets::TextureFilter filter) {
    return filter == assets::TextureFilter::Nearest ? "nearest" : "linear";
}

const char* light_name(scene::LightType type) {
    switch (type) {
        case scene::LightType::Directional:
            return "directional";
        case scene::LightType::Point:
            return "point";
        case scene::LightType::Spot:
            return "spot";
    }
    return "?";
}

void print(const assets::SceneAsset& scene) {
    std::size_t vertices = 0, triangles = 0;
    for (const assets::MeshAsset& mesh : scene.meshes) {
        vertices += mesh.data.vertices.size();
        triangles += mesh.data.indices.size() / 3;
    }
    std::printf("file: %s\n", scene.source.c_str());
    std::printf("meshes: %zu (%zu vertices, %zu triangles)\n", scene.meshes.size(), vertices, triangles);
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        const assets::MeshAsset& mesh = scene.meshes[i];
        std::printf("  mesh %zu \"%s\": %zu vertices, %zu triangles, material %s, bounds %s .. %s\n", i,
                    mesh.data.name.c_str(), mesh.data.vertices.size(), mesh.data.indices.size() / 3,
                    index(mesh.material).c_str(), vec(mesh.data.bounds_min).c_str(), vec(mesh.data.bounds_max).c_str());
    }
    std::printf("materials: %zu\n", scene.materials.size());
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const scene::Material& m = scene.materials[i];
        std::printf(
            "  material %zu: %s%s, albedo %s tex %s, metallic %g, smoothness %g, normal %s (x%g), "
            "occlusion %s (x%g), emission %s tex %s",
            i, mode_name(m.mode), m.supports_deferred ? "" : " (forward only)", vec(m.albedo).c_str(),
            texture(m.albedo_texture).c_str(), m.metallic, m.smoothness, texture(m.normal_map).c_str(), m.normal_scale,
            texture(m.occlusion_map).c_str(), m.occlusion_strength, vec(m.emission).c_str(),
            texture(m.emission_map).c_str());
        if (m.mode == scene::RenderingMode::Cutout) std::printf(", cutoff %g", m.alpha_cutoff);
        std::printf("\n");
    }
    std::printf("textures: %zu\n", scene.textures.size());
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        const assets::TextureAsset& t = scene.textures[i];
        const assets::RgbaImage& top = t.mips.front();
        std::printf("  texture %zu \"%s\": %ux%u, %zu mips, %s, wrap %s/%s, filter %s/%s%s\n", i, t.name.c_str(),
                    top.width, top.height, t.mips.size(), t.srgb ? "sRGB" : "linear", wrap_name(t.wrap_u),
                    wrap_name(t.wrap_v), filter_name(t.mag_filter), filter_name(t.min_filter),
                    t.mipmaps ? " mipmapped" : "");
    }
    std::size_t lights = 0, cameras = 0, probes = 0, decals = 0;
    for (const assets::NodeAsset& node : scene.nodes) {
        lights += node.light.has_value();
        cameras += node.camera.has_value();
        probes += node.probe.has_value();
        decals += node.decal.has_value();
    }
    std::printf("lights: %zu\n", lights);
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        if (const auto& l = scene.nodes[i].light) {
            std::printf("  node %zu: %s, color %s, intensity %g, range %g", i, light_name(l->type),
                        vec(l->color).c_str(), l->intensity, l->range);
            if (l->type == scene::LightType::Spot) std::printf(", spot angle %g deg", l->spot_angle_degrees);
            std::printf("\n");
        }
    }
    std::printf("cameras: %zu\n", cameras);
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        if (const auto& c = scene.nodes[i].camera) {
            if (c->orthographic) {
                std::printf("  node %zu: orthographic, size %g, near %g, far %g\n", i, c->ortho_size, c->near_plane,
                            c->far_plane);
            } else {
                std::printf("  node %zu: perspective, fov %g deg, near %g, far %g\n", i, c->fov_y_degrees,
                            c->near_plane, c->far_plane);
            }
        }
    }
    std::printf("probes: %zu\n", probes);
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        if (const auto& p = scene.nodes[i].probe) {
            std::printf("  node %zu: box %s, offset %s, importance %d, blend %g%s\n", i, vec(p->box_size).c_str(),
                        vec(p->center_offset).c_str(), p->importance, p->blend_distance,
                        p->box_projection ? ", box projection" : "");
        }
    }
    std::printf("decals: %zu\n", decals);
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        if (const auto& d = scene.nodes[i].decal) {
            std::printf("  node %zu: color %s, texture %s, normal map %s, opacity %g, angle fade %g..%g deg\n", i,
                        vec(d->color).c_str(), texture(d->albedo_texture).c_str(), texture(d->normal_map).c_str(),
                        d->opacity, d->angle_fade.x, d->angle_fade.y);
        }
    }
    std::printf("nodes: %zu\n", scene.nodes.size());
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        const assets::NodeAsset& n = scene.nodes[i];
        std::string meshes;
        for (const std::uint32_t m : n.meshes) meshes += (meshes.empty() ? "" : " ") + std::to_string(m);
        const glm::vec4 rotation(n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w);
        std::printf("  node %zu \"%s\": parent %s, T %s R %s S %s, meshes [%s]\n", i, n.name.c_str(),
                    index(n.parent).c_str(), vec(n.translation).c_str(), vec(rotation).c_str(), vec(n.scale).c_str(),
                    meshes.c_str());
    }
    const assets::EnvironmentAsset& e = scene.environment;
    const std::string ambient =
        e.ambient_from_sky ? "from the sky x " + std::to_string(e.sky_ambient_intensity) : vec(e.ambient);
    std::printf("environment: ambient %s, sky zenith %s, horizon %s, ground %s\n", ambient.c_str(),
                vec(e.sky_zenith).c_str(), vec(e.sky_horizon).c_str(), vec(e.ground).c_str());
    std::printf("notes: %zu\n", scene.notes.size());
    for (const std::string& note : scene.notes) std::printf("  %s\n", note.c_str());
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Prints what the engine's glTF loader reads from a .gltf/.glb file", "gltf-info"};
    std::string file;
    app.add_option("FILE", file, "The .gltf or .glb file")->required();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        const int code = app.exit(error);
        return code == 0 ? 0 : 2;
    }
    try {
        print(engine::assets::load_gltf(file));
    } catch (const engine::Error& error) {
        std::fprintf(stderr, "gltf-info: %s\n", error.what());
        return 2;
    }
    return 0;
}
