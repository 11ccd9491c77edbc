#pragma once
// The fuzz targets: each takes one input (bytes) and drives one reader of untrusted input the way
// the engine does. An input may be refused (an engine::Error), never crash, hang, leak or read out
// of bounds. The same functions run under libFuzzer (fuzz_main.cpp, the `fuzz` preset) and in
// fuzz_regression_test.cpp, which replays the committed corpus in every build.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace engine::fuzz {

using Input = std::span<const std::uint8_t>;

// glTF or GLB (by its magic) -> load_gltf, with ceilings low enough for a fuzzing process.
void gltf_loader(Input input);
// glTF -> load_gltf -> instantiate into a world -> plan a deferred and a forward frame with
// shadows and probes on (light volumes and tiled): everything a loaded scene reaches before the
// device. Each plan must pass render::validate_plan: a refusal is not caught (a finding).
void scene_instantiate(Input input);
// PNG or JPEG bytes -> decode_image (stb), then a mip chain of what it decoded.
void image_decode(Input input);
// The demo's --script and --size values: the first line is the script, the rest the size.
void demo_arguments(Input input);
// GLSL text -> compile_shader_file, the hot-reload compiler; the first byte picks the stage and
// the folder holds the engine's own include files.
void shader_compile(Input input);

struct Target {
    std::string_view name; // also the folder of its corpora: tests/data/fuzz/<name>
    void (*run)(Input);
};
inline constexpr Target kTargets[] = {
    {"gltf_loader", gltf_loader},       {"scene_instantiate", scene_instantiate}, {"image_decode", image_decode},
    {"demo_arguments", demo_arguments}, {"shader_compile", shader_compile},
};

} // namespace engine::fuzz
