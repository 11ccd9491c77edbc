// The long run (issue 16): the demo's own loop for 10,000 frames at 160x90, headless, switching
// scene, tier, path, HDR and view on a 100-frame cycle, with the process's resident memory and the
// backend's live objects sampled at the same point of every cycle (so in the same state). After
// the first 1,000 frames (warm-up: pipelines and caches fill) the memory must stay within 2% and
// the object counts (device memory allocations included) must not change. Not a unit test: tools/dev bench runs it.
//   long_run [FRAMES] [REPORT.json]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "demo_app.hpp"
#include "engine/core/error.hpp"

namespace {

constexpr int kCycle = 100;

std::vector<game::ScriptedAction> switching_cycle(int frames) {
    using game::ActionKind;
    std::vector<game::ScriptedAction> actions;
    for (int base = 0; base < frames; base += kCycle) {
        const auto at = [&](int phase, ActionKind kind, int value = 0, std::string text = {}) {
            actions.push_back({base + phase, {kind, value, std::move(text)}});
        };
        at(0, ActionKind::SetScene, 0, "demo");
        at(10, ActionKind::SetTier, 1);
        at(20, ActionKind::SetPath, static_cast<int>(game::PathChoice::Deferred));
        at(30, ActionKind::SetHdr, 1);
        at(40, ActionKind::SetView, static_cast<int>(engine::render::DebugView::Albedo));
        at(50, ActionKind::SetScene, 0, "shadows");
        at(60, ActionKind::SetTier, 3);
        at(70, ActionKind::SetPath, static_cast<int>(game::PathChoice::Forward));
        at(80, ActionKind::SetHdr, 0);
        at(90, ActionKind::SetView, static_cast<int>(engine::render::DebugView::Shaded));
    }
    return actions;
}

} // namespace

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::atoi(argv[1]) : 10'000;
    const std::string report_path = argc > 2 ? argv[2] : "long-run.json";
    if (frames < 2 * kCycle) {
        std::fprintf(stderr, "long_run: FRAMES must be at least %d\n", 2 * kCycle);
        return 2;
    }
    game::DemoOptions options;
    options.scene = "demo";
    options.headless = true;
    options.width = 160;
    options.height = 90;
    options.frames = frames;
    options.validation = false; // the layer's own memory is not the engine's
    options.resource_sample_every = kCycle;
    nlohmann::json report;
    const auto started = std::chrono::steady_clock::now();
    try {
        report = game::run_demo(options, switching_cycle(frames)).report;
    } catch (const engine::Error& error) {
        std::fprintf(stderr, "long_run: %s\n", error.what());
        return 2;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const nlohmann::json& samples = report.at("resources");
    const int warm_up = std::max(frames / 10, kCycle);
    std::vector<const nlohmann::json*> steady;
    for (const nlohmann::json& sample : samples) {
        // The last frame captures the screenshot (its readback buffer is made then): not a sample.
        const int frame = sample.at("frame").get<int>();
        if (frame > warm_up && frame < frames) steady.push_back(&sample);
    }
    if (steady.size() < 2) {
        std::fprintf(stderr, "long_run: too few samples after the warm-up\n");
        return 2;
    }
    double low = 1e300, high = 0.0;
    for (const nlohmann::json* sample : steady) {
        const double kib = sample->at("residentKiB").get<double>();
        low = std::min(low, kib);
        high = std::max(high, kib);
    }
    const double first = steady.front()->at("residentKiB").get<double>();
    const double last = steady.back()->at("residentKiB").get<double>();
    const double spread = (high - low) / low;
    bool objects_constant = true;
    for (const char* kind : {"buffers", "images", "pipelines", "descriptorSets", "deviceAllocations"}) {
        for (const nlohmann::json* sample : steady) {
            if (sample->at(kind) != steady.front()->at(kind)) objects_constant = false;
        }
    }
    const bool memory_flat = spread <= 0.02;
    nlohmann::json summary = {{"frames", frames},
                              {"warmUpFrames", warm_up},
                              {"samples", steady.size()},
                              {"residentMiBAfterWarmUp", first / 1024.0},
                              {"residentMiBLast", last / 1024.0},
                              {"residentSpread", spread},
                              {"memoryFlatWithin2Percent", memory_flat},
                              {"objectCountsConstant", objects_constant},
                              {"objects", *steady.front()},
                              {"seconds", seconds},
                              {"switches", report.at("actions").size()},
                              {"resources", samples}};
    std::ofstream(report_path) << summary.dump(2) << "\n";
    std::printf(
        "long run: %d frames in %.0f s, %zu switches, resident %.1f MiB after warm-up -> %.1f MiB at the end (spread "
        "%.2f%% over %zu "
        "samples), objects %s (buffers %lld, images %lld, pipelines %lld, descriptor sets %lld, device "
        "allocations %lld); %s\n",
        frames, seconds, report.at("actions").size(), first / 1024.0, last / 1024.0, spread * 100.0, steady.size(),
        objects_constant ? "constant" : "CHANGED", steady.front()->at("buffers").get<long long>(),
        steady.front()->at("images").get<long long>(), steady.front()->at("pipelines").get<long long>(),
        steady.front()->at("descriptorSets").get<long long>(), steady.front()->at("deviceAllocations").get<long long>(),
        report_path.c_str());
    return memory_flat && objects_constant ? 0 : 1;
}
