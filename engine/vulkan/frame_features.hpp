#pragma once
// Internal to engine/vulkan: a frame is an ordered list of features, and a feature is one file.
// Each feature's entry point looks at the plan and declares its passes into a FrameBuilder: the
// images they touch (created, or found by name on the blackboard where an earlier feature
// published them), the shader bindings the graph writes for them, and their recording, in one
// place. The order of the passes lives in the paths' lists (frame_features.cpp); the render graph
// orders, culls, binds and places every barrier (render_graph.hpp).
//
// Adding a feature: a file under features/ with `void add_<name>(FrameBuilder&)`, its shaders,
// and one line in a path's list; its settings, if any, declared beside it (Feature::settings).
// See engine/vulkan/README.md, "Features".
#include <array>
#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/render/feature_settings.hpp"
#include "engine/vulkan/backend_impl.hpp"
#include "engine/vulkan/frame_setup.hpp"
#include "engine/vulkan/render_graph.hpp"

namespace engine::vulkan {

// Resources published by name for the features after them (Filament's blackboard): "depth",
// "gbuffer.albedo", "light buffer", "output", ... A later feature may publish a name again (a
// pass that replaces an image publishes its new one).
class Blackboard {
public:
    void put(std::string name, ResourceId id);
    ResourceId get(std::string_view name) const;  // an Error naming it when absent
    ResourceId find(std::string_view name) const; // kNoResource when absent
    bool has(std::string_view name) const { return find(name) != kNoResource; }
    void clear() { entries_.clear(); }

private:
    std::vector<std::pair<std::string, ResourceId>> entries_;
};

// What a pass's recording gets: the command buffer and rendering area, the plan, the draw
// recorder (binds and draws, skipping repeats), the pipeline layout its declarations give (set 0
// the scene's unless the pass binds its own, its bound sets after it), and the images.
struct PassRecording {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkExtent2D extent{};
    const render::FramePlan& plan;
    DrawRecorder& draws;
    Backend::Impl& backend;
    FrameRecording& frame; // its slot (buffers), what its pipelines are made for, its output size
    VkPipelineLayout layout = VK_NULL_HANDLE;
    const RenderGraph& graph;

    // The feature's pipeline for `key` (a struct of its own: its type is the family) and this
    // pass's layout, described by `describe(PipelineDesc&)` the first time
    // (PipelineLibrary::feature). A template, so a lookup neither builds nor allocates anything.
    template <class Key, class Describe>
    VkPipeline pipeline(const Key& key, Describe&& describe) const {
        return backend.pipelines.feature(key, layout, std::forward<Describe>(describe));
    }
};
using RecordFn = std::function<void(PassRecording&)>;

class FrameBuilder {
public:
    FrameBuilder(const FrameSetup& setup, FrameHistory& history, RenderGraph& graph, const render::FramePlan& plan,
                 const FrameRequest& request);

    const FrameSetup& setup() const { return setup_; }
    FrameHistory& history() { return history_; }
    FrameDeclared& declared() { return declared_; }
    RenderGraph& graph() { return graph_; }
    Blackboard& board() { return board_; }
    const Blackboard& board() const { return board_; }
    const render::FramePlan& plan() const { return plan_; }
    const FrameRequest& request() const { return request_; }
    bool hdr() const { return plan_.hdr; }

    // A frame image, published under `desc.name`'s board name `name` when given.
    ResourceId create(const ResourceDesc& desc, std::string name = {});
    // A pass of the frame. A pass with a compute use records at the compute bind point.
    void add_pass(PassDesc desc, RecordFn record);

    // Set by the presenter once the command buffer records: the passes' callbacks draw through them.
    void set_recording(Backend::Impl* backend, FrameRecording* frame, DrawRecorder* recorder) {
        backend_ = backend;
        frame_ = frame;
        recorder_ = recorder;
    }

private:
    const FrameSetup& setup_;
    FrameHistory& history_;
    FrameDeclared declared_;
    RenderGraph& graph_;
    const render::FramePlan& plan_;
    const FrameRequest& request_;
    Blackboard board_;
    Backend::Impl* backend_ = nullptr;
    FrameRecording* frame_ = nullptr;
    DrawRecorder* recorder_ = nullptr;
};

// A feature's entry point: declares its passes, or nothing when the plan does not ask for it.
using FeatureEntry = void (*)(FrameBuilder&);
struct Feature {
    std::string_view name;
    FeatureEntry add;
    // The settings it reads from the plan (FramePlan::settings: "ssao.radius", ...), declared once
    // here with their types, ranges and tier defaults: the planner resolves them, and the demo's
    // --set, panel and report list them with no code of their own (declared_settings()).
    std::span<const render::SettingDecl> settings = {};
};
// The frame of each path, in pass order, then what every frame ends with (the shown map, the
// probe face copy, UI, capture, present).
std::span<const Feature> forward_features();
std::span<const Feature> deferred_features();
std::span<const Feature> frame_end_features();
// Declares the whole frame for `builder`'s plan.
void declare_frame(FrameBuilder& builder);
// Every setting the lists' features declare, each once (a feature in two lists declares it once),
// in list order. An Error when two features declare one name differently, or for a declaration
// render::check_setting_decls refuses. declared_settings() (backend.hpp) is the paths' lists'.
std::vector<render::SettingDecl> collect_settings(std::initializer_list<std::span<const Feature>> lists);

// The G-buffer inputs of a deferred pass (set 1, gbuffer_inputs.glsl's bindings): the named
// images it reads, the dummy in every other binding (a pass may not sample its own attachments).
enum class GBufferInput : std::uint8_t { Depth, Albedo, Specular, Normal, LightBuffer, Overdraw, Reflections };
inline constexpr std::uint32_t kGBufferInputs = 7;
void add_gbuffer_inputs(const Blackboard& board, std::initializer_list<GBufferInput> reads,
                        std::vector<Access>& accesses);

// Board names the built-in features share.
namespace board {
inline constexpr std::string_view kOutput = "output";
inline constexpr std::string_view kDepth = "depth";
inline constexpr std::string_view kHdrColor = "hdr colour";
inline constexpr std::string_view kAlbedo = "gbuffer.albedo";
inline constexpr std::string_view kSpecular = "gbuffer.specular";
inline constexpr std::string_view kNormal = "gbuffer.normal";
inline constexpr std::string_view kLightBuffer = "light buffer";
inline constexpr std::string_view kOverdraw = "light overdraw";
inline constexpr std::string_view kReflections = "reflections";
inline constexpr std::string_view kScreenShadows = "screen shadows";
inline constexpr std::string_view kLdrColor = "ldr colour";
std::string shadow_map(std::uint32_t kind);     // "shadow map K" (render::ShadowMapKind)
std::string depth_view_map(std::uint32_t view); // "depth view V map": the map a depth view draws into
} // namespace board

} // namespace engine::vulkan
