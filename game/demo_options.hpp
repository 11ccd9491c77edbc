#pragma once
// What the demo is asked to do; filled from the command line (main.cpp) or by tests directly.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/render/feature_settings.hpp"

namespace game {

enum class PathChoice { UseTier, Forward, Deferred };

struct DemoOptions {
    std::string scene = "demo"; // a built-in scene name or a .gltf/.glb file
    int lights = 32;            // manylights: number of point lights
    PathChoice path = PathChoice::UseTier;
    int tier = 0;            // 1..3; 0 = from the device's capabilities
    std::optional<bool> hdr; // unset = the tier's (or camera's) setting
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    bool headless = false;                // implied when no display is available
    int frames = -1;                      // -1 = 1 frame headless, until closed in a window
    std::string screenshot;               // PNG written after the last frame
    std::string report;                   // JSON frame report written after the last frame
    int pixel_lights = 0;                 // forward pixel light count; 0 = the tier's
    int msaa = 0;                         // forward MSAA samples; 0 = the tier's
    bool instancing = true;               // off = exactly Unity's batching (dynamic batching only)
    bool dynamic_batching = true;         // Unity's Player setting of the same name
    std::string view = "shaded";          // --view: shaded or a G-buffer debug view (deferred frames)
    bool fxaa = false;                    // --fxaa: FXAA post pass in the deferred path
    std::string shadows = "scene";        // --shadows: scene (as the file says), on (every light soft), off
    std::string lighting = "tier";        // --lighting: the deferred lights as Unity's volumes, tiled, or the tier's
    std::string deferred_passes = "tier"; // --deferred-passes: Unity's, fused, or the tier's
    std::string hdr_format = "tier";      // --hdr-format: rgba16f, r11g11b10f or the tier's
    int brdf = 0;                         // --brdf: 1..3, 0 = the tier's
    int until_event = -1;                 // --until-event N: render the frame up to its event N; -1 = all of it
    int show_probe = -1; // --show-probe N: reflection probe N's cube map as a cross instead of the image
    int probe_mip = 0;   // --probe-mip M: which mip of it
    // --set NAME=VALUE: the features' declared settings the user chose (the others keep their
    // tier's default), and the declarations they are checked against and the panel and report
    // list: nullopt for the backend's features' (engine::vulkan::declared_settings()); tests hand
    // in their own.
    engine::render::SettingValues settings;
    std::optional<std::vector<engine::render::SettingDecl>> setting_decls;
    bool validation = true;
    bool vsync = true;
    std::string device; // substring of the device name; empty = best
    // Key presses injected at frames ("F1@5,F4@10,V@15,F12@29"), through the key handler.
    std::string script;
    // --edit FILE.json: the editor's commands to run, each at its frame (editor/edit_script.hpp).
    // An edited world keeps its meshes' and textures' CPU copies (picking and save read them).
    std::string edit;
    std::string screenshot_dir = "."; // where F12 writes demo-<scene>-<frame>.png
    bool ui = true;                   // the ImGui panel in a window (never headless)
    bool ui_in_screenshot = false;    // draw the panel into screenshots (F12 and --screenshot) too
    // Every this many frames (0: never), the report's "resources" gets the process's resident memory
    // and the backend's live objects (the long-run bench reads them).
    int resource_sample_every = 0;
};

} // namespace game
