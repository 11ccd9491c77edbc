#include "fuzz_targets.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "builtin_scenes.hpp"
#include "demo_controls.hpp"
#include "engine/assets/gltf_loader.hpp"
#include "engine/assets/image_io.hpp"
#include "engine/assets/mipmaps.hpp"
#include "engine/core/error.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/render/quality_tiers.hpp"
#include "engine/render/validate_plan.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/transform_system.hpp"
#include "engine/vulkan/shader_compiler.hpp"

namespace engine::fuzz {
namespace {

namespace fs = std::filesystem;

// The loader and the compiler read files, so each input is written to a folder of this process's
// own (in memory where /dev/shm exists), removed when the process ends normally.
class ScratchFolder {
public:
    ScratchFolder() {
        const fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
        std::string pattern = (base / "engine-fuzz.XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr) {
            std::perror("fuzz: cannot make a scratch folder");
            std::abort();
        }
        path_ = pattern;
    }
    ~ScratchFolder() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    const fs::path& path() const { return path_; }

    fs::path write(const std::string& name, Input bytes) const {
        const fs::path file = path_ / name;
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        if (!out) {
            std::fprintf(stderr, "fuzz: cannot write %s\n", file.string().c_str());
            std::abort();
        }
        return file;
    }

private:
    fs::path path_;
};

ScratchFolder& scratch() {
    static ScratchFolder folder;
    return folder;
}

bool has_glb_magic(Input input) {
    return input.size() >= 4 && std::string_view(reinterpret_cast<const char*>(input.data()), 4) == "glTF";
}

fs::path write_gltf_input(Input input) {
    return scratch().write(has_glb_magic(input) ? "input.glb" : "input.gltf", input);
}

// Low enough that no accepted input takes the process past libFuzzer's 2 GB (with ASan's shadow).
assets::GltfLimits fuzz_limits() {
    assets::GltfLimits limits;
    limits.max_file_bytes = 16u << 20;
    limits.max_resource_bytes = 32u << 20;
    limits.max_vertex_bytes = 64u << 20;
    limits.max_texture_bytes = 64u << 20;
    limits.max_nodes = 1u << 14;
    return limits;
}

// Plans the scene in both paths, volumes and tiled, with every light's shadows on. A scene the
// planner refuses (an engine::Error) is the input's fault; a plan it makes that validate_plan
// refuses is the planner's, so that Error is not caught: it ends the run as a finding.
void plan_both_paths(game::SceneWorld& world) {
    const render::QualitySettings quality{render::DeviceCaps{}};
    render::FramePlanner planner;
    render::FramePlan plan;
    const render::PlanLimits limits{.meshes = static_cast<std::uint32_t>(world.meshes.size())};
    try {
        scene::update_world_transforms(world.registry);
    } catch (const Error&) {
        return;
    }
    for (const render::RenderingPath path : {render::RenderingPath::Deferred, render::RenderingPath::Forward}) {
        for (const render::LightingMode lighting : {render::LightingMode::Volumes, render::LightingMode::Tiled}) {
            try {
                render::ViewOverrides overrides;
                overrides.path = path;
                overrides.shadows = render::ShadowSwitch::On;
                render::PlanRequest request;
                request.camera = world.camera;
                request.environment = world.environment;
                request.view =
                    render::resolve_view_settings(quality, world.registry.get<scene::Camera>(world.camera), overrides);
                request.view.lighting = lighting;
                planner.plan(world.registry, world.materials, world.meshes, request, plan);
            } catch (const Error&) {
                return;
            }
            render::validate_plan(plan, limits);
        }
    }
}

} // namespace

void gltf_loader(Input input) {
    try {
        (void)assets::load_gltf(write_gltf_input(input).string(), fuzz_limits());
    } catch (const Error&) {
        // Refused with a message: what the loader promises for a bad file.
    }
}

void scene_instantiate(Input input) {
    std::unique_ptr<game::SceneWorld> world;
    try {
        const assets::SceneAsset asset = assets::load_gltf(write_gltf_input(input).string(), fuzz_limits());
        world = game::make_scene_world("fuzz", asset);
    } catch (const Error&) {
        return;
    }
    plan_both_paths(*world);
}

void image_decode(Input input) {
    try {
        // 4 MiB decoded at most (a megapixel; the engine takes 256 MiB): a large image takes
        // seconds to decode under the sanitizers without being a finding, and a small file that
        // claims one is still refused.
        const assets::RgbaImage image = assets::decode_image(input, "fuzz image", 4u << 20);
        (void)assets::build_mips(image, true);
    } catch (const Error&) {
    }
}

void demo_arguments(Input input) {
    const std::string_view text(reinterpret_cast<const char*>(input.data()), input.size());
    const std::size_t line = text.find('\n');
    try {
        (void)game::parse_script(text.substr(0, line));
    } catch (const Error&) {
    }
    if (line != std::string_view::npos) (void)game::parse_size(text.substr(line + 1));
}

void shader_compile(Input input) {
    static const bool includes_copied = [] {
        // The engine's own include files beside the input, so #include "lighting.glsl" resolves.
        for (const fs::directory_entry& entry : fs::directory_iterator(fs::path(ENGINE_SOURCE_DIR) / "shaders")) {
            if (entry.path().extension() == ".glsl")
                fs::copy_file(entry.path(), scratch().path() / entry.path().filename());
        }
        return true;
    }();
    (void)includes_copied;
    if (input.empty()) return;
    static constexpr const char* kStages[] = {"input.vert", "input.frag", "input.comp"};
    const char* name = kStages[input[0] % 3];
    scratch().write(name, input.subspan(1));
    try {
        (void)vulkan::compile_shader_file(scratch().path(), name);
    } catch (const Error&) {
    }
}

} // namespace engine::fuzz
