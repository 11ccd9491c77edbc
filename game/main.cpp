// The demo's command line. Bad flags get a clear message and exit code 2; a bad scene or device
// gets an error naming it and exit code 2; a device that fails mid-run (lost, out of memory) exit
// code 3; validation errors make the run exit with code 1.
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#if defined(__GLIBC__)
#include <malloc.h> // mallopt
#endif

#include "builtin_scenes.hpp"
#include "demo_app.hpp"
#include "demo_controls.hpp"
#include "engine/core/data_paths.hpp"
#include "engine/core/error.hpp"
#include "engine/platform/window.hpp"
#include "engine/render/feature_settings.hpp"
#include "engine/vulkan/backend.hpp"

namespace {

// What --help ends with: the scenes, the features' settings, the keys, the exit codes and an example.
std::string help_footer(std::span<const engine::render::SettingDecl> settings) {
    std::string text = "\nScenes (--scene):\n ";
    for (const std::string& name : game::builtin_scene_names()) text += " " + name;
    text +=
        "\n  or any .gltf / .glb file\n\nFeature settings (--set NAME=VALUE; type, range, tier 1 / 2 / 3 defaults):\n";
    for (const engine::render::SettingDecl& decl : settings)
        text += "  " + engine::render::describe_setting(decl) + "\n";
    if (settings.empty()) text += "  none: no feature declares a setting yet\n";
    text += "\nKeys (in a window):\n";
    for (const game::KeyHelp& help : game::key_help()) {
        text += "  " + std::string(help.keys) + ": " + std::string(help.what) + "\n";
    }
    text +=
        "\nFiles: shaders and scenes are read from share/deferred_engine beside the executable (or a\n"
        "parent of its folder); ENGINE_DATA_DIR overrides it, ENGINE_SHADER_DIR the SPIR-V folder alone.\n"
        "\nExit codes:\n"
        "  0  the run finished with no Vulkan validation errors\n"
        "  1  the run had Vulkan validation errors\n"
        "  2  bad flags or bad input (the message on stderr names it)\n"
        "  3  the Vulkan device failed: lost, or out of memory (the message names the call); the run\n"
        "     stops there and writes no screenshot or report\n"
        "\nExample:\n"
        "  demo --scene manylights --lights 64 --path deferred --headless --frames 30 --report out.json";
    return text;
}

} // namespace

int main(int argc, char** argv) {
#if defined(__GLIBC__)
    // glibc raises its mmap threshold to each large block freed (up to 32 MiB), and blocks below it
    // then come from the heap, whose free middle stays resident: the staging buffers, and on
    // lavapipe the device memory, of every later upload. Fixed at glibc's default, a freed block
    // of 128 KiB or more goes back to the system (peer scene: 24 MiB less resident).
    mallopt(M_MMAP_THRESHOLD, 128 * 1024);
#endif
    game::DemoOptions options;
    const std::span<const engine::render::SettingDecl> declared = engine::vulkan::declared_settings();
    CLI::App app{"Deferred and forward shading demo (Unity's built-in paths on Vulkan)", "demo"};
    app.footer(help_footer(declared));
    app.set_version_flag("--version", "demo (deferred_engine) " + std::string(engine::version()));
    // Validation is on by default in development builds and off in Release (timing) builds.
    std::string path = "use-tier", hdr = "tier", size = "1280x720", vsync = "on", instancing = "on",
                dynamic_batching = "on";
    std::string validation = ENGINE_VALIDATION_DEFAULT ? "on" : "off";
    app.add_option("--scene", options.scene, "Built-in scene name or glTF file")->capture_default_str();
    app.add_option("--lights", options.lights, "manylights: number of point lights")
        ->check(CLI::Range(0, game::kMaxManyLights))
        ->capture_default_str();
    app.add_option("--path", path, "Rendering path")
        ->check(CLI::IsMember({"use-tier", "forward", "deferred"}))
        ->capture_default_str();
    app.add_option("--tier", options.tier, "Quality tier (graphics emulation)")->check(CLI::Range(1, 3));
    app.add_option("--hdr", hdr, "HDR camera")->check(CLI::IsMember({"on", "off", "tier"}))->capture_default_str();
    app.add_option("--size", size, "Output size WxH")->capture_default_str();
    app.add_flag("--headless", options.headless, "Render offscreen only (implied without a display)");
    app.add_option("--frames", options.frames, "Frames to render (default: 1 headless, until closed in a window)")
        ->check(CLI::Range(1, 1000000));
    app.add_option("--screenshot", options.screenshot, "Write the last frame to this PNG");
    app.add_option("--report", options.report, "Write the frame report to this JSON file");
    app.add_option("--validation", validation, "Vulkan validation layer")
        ->check(CLI::IsMember({"on", "off"}))
        ->capture_default_str();
    app.add_option("--vsync", vsync, "Wait for vertical sync in a window")
        ->check(CLI::IsMember({"on", "off"}))
        ->capture_default_str();
    app.add_option("--device", options.device, "Use the device whose name contains this text");
    app.add_option("--instancing", instancing, "GPU instancing (off: Unity's dynamic batching only)")
        ->check(CLI::IsMember({"on", "off"}))
        ->capture_default_str();
    app.add_option("--pixel-lights", options.pixel_lights, "Forward pixel light count (0: the tier's)")
        ->check(CLI::Range(0, 64))
        ->capture_default_str();
    app.add_option("--msaa", options.msaa, "Forward MSAA samples (0: the tier's; the device's nearest count is used)")
        ->check(CLI::IsMember({0, 1, 2, 4, 8}))
        ->capture_default_str();
    app.add_option("--view", options.view, "Scene view mode (deferred: the G-buffer debug views)")
        ->check(CLI::IsMember({"shaded", "albedo", "specular", "smoothness", "normal", "emission", "depth",
                               "light-overdraw", "shadow-cascades", "probe-weights", "rt0", "rt0-alpha", "rt1",
                               "rt1-alpha", "rt2", "rt2-alpha", "rt3", "rt3-alpha"}))
        ->capture_default_str();
    app.add_option("--shadows", options.shadows, "Every light's shadows: as the scene says, soft, or none")
        ->check(CLI::IsMember({"scene", "on", "off"}))
        ->capture_default_str();
    app.add_option("--lighting", options.lighting,
                   "Deferred lights: Unity's light volumes, tiled (one compute pass), or the tier's setting")
        ->check(CLI::IsMember({"volumes", "tiled", "tier"}))
        ->capture_default_str();
    app.add_option("--deferred-passes", options.deferred_passes,
                   "Deferred full-screen work: Unity's passes, fused into one composite, or the tier's setting")
        ->check(CLI::IsMember({"unity", "fused", "tier"}))
        ->capture_default_str();
    app.add_option("--brdf", options.brdf, "Standard shader BRDF 1 (high) to 3 (low); 0: the tier's")
        ->check(CLI::Range(0, 3))
        ->capture_default_str();
    app.add_option("--hdr-format", options.hdr_format, "HDR colour and light buffer format, or the tier's setting")
        ->check(CLI::IsMember({"rgba16f", "r11g11b10f", "tier"}))
        ->capture_default_str();
    std::string fxaa = "off";
    app.add_option("--fxaa", fxaa, "FXAA post pass in the deferred path")
        ->check(CLI::IsMember({"on", "off"}))
        ->capture_default_str();
    app.add_option("--until-event", options.until_event,
                   "Render the frame only up to this event (the report's events, from 0): the frame debugger")
        ->check(CLI::Range(0, 1 << 30));
    app.add_option("--show-probe", options.show_probe,
                   "Show reflection probe N's prefiltered cube map (the report's order, from 0) as a cross")
        ->check(CLI::Range(0, 1 << 30));
    app.add_option("--probe-mip", options.probe_mip,
                   "The mip of the shown probe's map (0 the mirror .. 6 the roughest)")
        ->check(CLI::Range(0, 6))
        ->capture_default_str();
    app.add_option("--dynamic-batching", dynamic_batching, "Unity's dynamic batching of small meshes")
        ->check(CLI::IsMember({"on", "off"}))
        ->capture_default_str();
    std::string ui = "on";
    app.add_option("--ui", ui, "The ImGui panel in a window")
        ->check(CLI::IsMember({"on", "off"}))
        ->capture_default_str();
    app.add_flag("--ui-in-screenshot", options.ui_in_screenshot, "Draw the panel into screenshots too");
    app.add_option("--script", options.script,
                   "Key presses injected at frames, e.g. \"F1@5,F4@10,V@15,F12@29\" (same handler as the keys)");
    app.add_option("--edit", options.edit,
                   "The editor's commands to run, a JSON array (game/editor/README.md), e.g. "
                   "[{\"frame\": 1, \"op\": \"select\", \"name\": \"Cube\"}]")
        ->check(CLI::ExistingFile);
    app.add_option("--screenshot-dir", options.screenshot_dir, "Where F12 writes its PNGs")->capture_default_str();
    std::vector<std::string> assignments;
    app.add_option("--set", assignments,
                   "A feature's setting, NAME=VALUE (repeatable; the settings are listed below; the others keep "
                   "their tier's default)")
        ->type_name("NAME=VALUE")
        ->allow_extra_args(false);

    try {
        app.parse(argc, argv);
        const std::optional<game::OutputSize> output = game::parse_size(size);
        if (!output) {
            throw CLI::ValidationError("--size", "expected WxH with each side 1.." +
                                                     std::to_string(game::kMaxOutputSide) + ", got '" + size + "'");
        }
        options.width = output->width;
        options.height = output->height;
        for (const std::string& assignment : assignments) {
            try {
                const engine::render::SettingAssignment set =
                    engine::render::parse_setting_assignment(assignment, declared);
                options.settings.set(set.name, set.value);
            } catch (const engine::Error& error) {
                throw CLI::ValidationError(error.what());
            }
        }
    } catch (const CLI::ParseError& error) {
        const int code = app.exit(error);
        return code == 0 ? 0 : 2;
    }
    options.path = path == "forward"    ? game::PathChoice::Forward
                   : path == "deferred" ? game::PathChoice::Deferred
                                        : game::PathChoice::UseTier;
    if (hdr != "tier") options.hdr = hdr == "on";
    options.validation = validation == "on";
    // Headless, the image is the output: write one even when no --screenshot was given.
    if (options.screenshot.empty() && (options.headless || !engine::platform::display_available())) {
        options.screenshot = "demo.png";
    }
    options.vsync = vsync == "on";
    options.instancing = instancing == "on";
    options.dynamic_batching = dynamic_batching == "on";
    options.fxaa = fxaa == "on";
    options.ui = ui == "on";

    try {
        const game::DemoRun run = game::run_demo(options);
        if (run.validation_errors > 0) {
            std::fprintf(stderr, "demo: %u Vulkan validation error(s); failing the run\n", run.validation_errors);
            return 1;
        }
        return 0;
    } catch (const engine::DeviceFailure& failure) {
        std::fprintf(stderr, "demo: the Vulkan device failed, stopping without writing any output: %s\n",
                     failure.what());
        return 3;
    } catch (const engine::Error& error) {
        std::fprintf(stderr, "demo: %s\n", error.what());
        return 2;
    }
}
