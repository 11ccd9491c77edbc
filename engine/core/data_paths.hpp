#pragma once

// Where the engine's run-time files are: the compiled shaders, their GLSL sources (hot reload) and
// the built-in assets. Nothing absolute is compiled in, so a build tree and an installed prefix
// work the same: both hold a folder `share/deferred_engine/` (the build tree links its `assets`
// and `glsl` to the sources), found by walking up from the running executable's folder.
//
//   <data>/shaders/NAME.spv   compiled SPIR-V
//   <data>/glsl/NAME          GLSL sources (watched for hot reload)
//   <data>/glsl_generated/NAME  the headers the build generated for them (specialization_constants.h)
//   <data>/assets/...         built-in scenes and models
//
// $ENGINE_DATA_DIR overrides the search (it names the folder that holds shaders/, glsl/, assets/).

#include <filesystem>
#include <string_view>

namespace engine {

// The data folder's path below an install prefix or a build tree.
inline constexpr std::string_view kDataFolder = "share/deferred_engine";

// The folder of the running executable (/proc/self/exe); throws engine::Error when it cannot be read.
std::filesystem::path executable_dir();

// $ENGINE_DATA_DIR when set, else the first `share/deferred_engine` found in the executable's folder
// or one of its parents. Throws engine::Error naming where it looked when there is none.
std::filesystem::path data_dir();

// data_dir() / relative, e.g. data_path("assets/scenes/demo.gltf").
std::filesystem::path data_path(std::string_view relative);

// The engine's version (CMake's project VERSION), e.g. "0.4.0".
std::string_view version();

} // namespace engine
