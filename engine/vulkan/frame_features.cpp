// The frame builder, the blackboard, and the paths' frames as lists of features.
#include "engine/vulkan/frame_features.hpp"

#include <algorithm>
#include <array>

#include "engine/vulkan/descriptors.hpp"
#include "engine/vulkan/features/features.hpp"

namespace engine::vulkan {

void Blackboard::put(std::string name, ResourceId id) {
    auto found = std::find_if(entries_.begin(), entries_.end(), [&](const auto& e) { return e.first == name; });
    if (found != entries_.end()) {
        found->second = id;
    } else {
        entries_.emplace_back(std::move(name), id);
    }
}

ResourceId Blackboard::find(std::string_view name) const {
    auto found = std::find_if(entries_.begin(), entries_.end(), [&](const auto& e) { return e.first == name; });
    return found == entries_.end() ? kNoResource : found->second;
}

ResourceId Blackboard::get(std::string_view name) const {
    const ResourceId id = find(name);
    if (id != kNoResource) return id;
    std::string known;
    for (const auto& [entry, resource] : entries_) known += (known.empty() ? "" : ", ") + entry;
    throw Error("frame", "no feature before this one published '" + std::string(name) +
                             "' (published: " + (known.empty() ? "nothing" : known) + ")");
}

namespace board {
std::string shadow_map(std::uint32_t kind) { return "shadow map " + std::to_string(kind); }
std::string depth_view_map(std::uint32_t view) { return "depth view " + std::to_string(view) + " map"; }
} // namespace board

FrameBuilder::FrameBuilder(const FrameSetup& setup, FrameHistory& history, RenderGraph& graph,
                           const render::FramePlan& plan, const FrameRequest& request)
    : setup_(setup), history_(history), graph_(graph), plan_(plan), request_(request) {}

ResourceId FrameBuilder::create(const ResourceDesc& desc, std::string name) {
    const ResourceId id = graph_.create(desc);
    if (!name.empty()) board_.put(std::move(name), id);
    return id;
}

namespace {

bool uses_compute(const PassDesc& desc) {
    return std::any_of(desc.accesses.begin(), desc.accesses.end(), [](const Access& a) {
        return a.use == Use::ComputeSampled || a.use == Use::Storage || a.use == Use::StorageWrite;
    });
}

} // namespace

void FrameBuilder::add_pass(PassDesc desc, RecordFn record) {
    const bool compute = uses_compute(desc);
    const bool binds = compute || desc.renders; // transfers and the UI's own render pass bind nothing of ours
    const std::string name = desc.name;
    graph_.add_pass(std::move(desc), [this, record = std::move(record), compute, binds, name](PassContext& context) {
        if (!recorder_ || !backend_ || !frame_) {
            throw Error("frame", "pass '" + name + "' records before the frame's recorder exists");
        }
        Backend::Impl& backend = *backend_;
        if (!binds) {
            PassRecording recording{context.cmd, context.extent, plan_,          *recorder_,
                                    backend,     *frame_,        VK_NULL_HANDLE, graph_};
            record(recording);
            return;
        }
        // The pass's pipeline layout: the sets its declarations bind, and where it binds none of
        // set 0 and 1, the scene's set and the material textures (the forward pipelines' layout).
        const bool own_set0 = context.set_layouts[0] != VK_NULL_HANDLE;
        std::uint32_t count = own_set0 ? 1 : 2;
        for (std::uint32_t s = 0; s < kMaxPassSets; ++s) {
            if (context.set_layouts[s] != VK_NULL_HANDLE) count = std::max(count, s + 1);
        }
        std::array<VkDescriptorSetLayout, kMaxPassSets> layouts{};
        for (std::uint32_t s = 0; s < count; ++s) {
            layouts[s] = context.set_layouts[s];
            if (layouts[s] != VK_NULL_HANDLE) continue;
            if (s == 0) layouts[s] = backend.scene_set_layout;
            if (s == 1) layouts[s] = backend.gpu_scene->material_layout();
            if (layouts[s] == VK_NULL_HANDLE) {
                throw Error("frame", "pass '" + name + "' binds set " + std::to_string(count - 1) + " but not set " +
                                         std::to_string(s));
            }
        }
        const VkPushConstantRange push = compute ? kComputePushConstants : kDrawPushConstants;
        const VkPipelineLayout layout = backend.layouts->pipeline_layout({layouts.data(), count}, push);
        recorder_->begin_pass(layout, compute ? VK_PIPELINE_BIND_POINT_COMPUTE : VK_PIPELINE_BIND_POINT_GRAPHICS,
                              context.sets, !own_set0, context.set_layouts[kShadowSet] == backend.shadow_set_layout);
        PassRecording recording{context.cmd, context.extent, plan_, *recorder_, backend, *frame_, layout, graph_};
        record(recording);
    });
}

void add_gbuffer_inputs(const Blackboard& published, std::initializer_list<GBufferInput> reads,
                        std::vector<Access>& accesses) {
    static constexpr std::array<std::string_view, kGBufferInputs> kNames = {
        board::kDepth,       board::kAlbedo,   board::kSpecular,   board::kNormal,
        board::kLightBuffer, board::kOverdraw, board::kReflections};
    for (std::uint32_t b = 0; b < kGBufferInputs; ++b) {
        const bool read = std::find(reads.begin(), reads.end(), static_cast<GBufferInput>(b)) != reads.end();
        const ResourceId id = read ? published.find(kNames[b]) : kNoResource;
        accesses.push_back(sampled_or(id, Dummy::Texture2D).at(1, b));
    }
}

namespace {

constexpr std::array kForward = {
    Feature{"shadow maps", add_shadow_maps},
    Feature{"scene targets", add_scene_targets},
    Feature{"camera depth", add_camera_depth},
    Feature{"screen-space shadows", add_screen_shadows},
    Feature{"forward shading", add_forward_shading},
    Feature{"ambient occlusion", add_ambient_occlusion, kAmbientOcclusionSettings},
    Feature{"post", add_post},
};
constexpr std::array kDeferred = {
    Feature{"shadow maps", add_shadow_maps},
    Feature{"scene targets", add_scene_targets},
    Feature{"g-buffer", add_gbuffer},
    Feature{"decals", add_decals, kDecalSettings},
    Feature{"g-buffer (no decals)", add_gbuffer_no_decals},
    Feature{"camera depth", add_camera_depth},
    Feature{"screen-space shadows", add_screen_shadows},
    Feature{"ambient occlusion", add_ambient_occlusion, kAmbientOcclusionSettings},
    Feature{"deferred reflections", add_deferred_reflections},
    Feature{"tiled lighting", add_tiled_lighting},
    Feature{"deferred lighting", add_deferred_lighting},
    Feature{"debug view", add_debug_view},
    Feature{"forward phases", add_forward_phases},
    Feature{"post", add_post},
};
constexpr std::array kFrameEnd = {
    Feature{"yardstick", add_yardstick, kYardstickSettings},
    Feature{"shown map", add_shown_map},
    Feature{"probe face", add_probe_face_copy},
    Feature{"frame output", add_frame_output},
};

} // namespace

std::span<const Feature> forward_features() { return kForward; }
std::span<const Feature> deferred_features() { return kDeferred; }
std::span<const Feature> frame_end_features() { return kFrameEnd; }

std::vector<render::SettingDecl> collect_settings(std::initializer_list<std::span<const Feature>> lists) {
    std::vector<render::SettingDecl> settings;
    for (const std::span<const Feature> list : lists) {
        for (const Feature& feature : list) {
            for (const render::SettingDecl& decl : feature.settings) {
                const render::SettingDecl* seen = render::find_setting(settings, decl.name);
                if (!seen) {
                    settings.push_back(decl);
                } else if (!(*seen == decl)) {
                    throw Error("feature " + std::string(feature.name),
                                "declares setting '" + decl.name + "' unlike the feature before it that declares it");
                }
            }
        }
    }
    render::check_setting_decls(settings);
    return settings;
}

std::span<const render::SettingDecl> declared_settings() {
    static const std::vector<render::SettingDecl> settings =
        collect_settings({forward_features(), deferred_features(), frame_end_features()});
    return settings;
}

namespace {

[[noreturn]] void unexpected_pass(const render::PassPlan& pass, const char* path) {
    throw Error("backend: the " + std::string(path) + " frame plan has a '" + std::string(render::pass_name(pass.id)) +
                "' pass, which the " + path + " path does not execute");
}

} // namespace

void check_path_passes(const render::FramePlan& plan) {
    const bool deferred = plan.path == render::RenderingPath::Deferred;
    for (const render::PassPlan& pass : plan.passes) {
        if (pass.view < plan.views.size() && plan.views[pass.view].kind == render::ViewKind::Depth) {
            if (pass.id != render::PassId::Shadows) {
                throw Error("backend: pass " + std::string(render::pass_name(pass.id)) + " draws depth view " +
                            std::to_string(pass.view) + "; depth views draw only shadow casters");
            }
            continue;
        }
        switch (pass.id) {
            case render::PassId::Depth:
            case render::PassId::ScreenShadows:
            case render::PassId::Skybox:
            case render::PassId::Transparent:
            case render::PassId::ForwardOpaque:
            case render::PassId::Post:
                break;
            case render::PassId::ForwardBase:
            case render::PassId::ForwardAdd:
                if (deferred) unexpected_pass(pass, "deferred");
                break;
            case render::PassId::GBuffer:
            case render::PassId::Decals:
            case render::PassId::GBufferNoDecals:
            case render::PassId::Reflections:
            case render::PassId::LightTiles:
            case render::PassId::LightStencil:
            case render::PassId::Lights:
            case render::PassId::Final:
                if (!deferred) unexpected_pass(pass, "forward");
                break;
            default:
                unexpected_pass(pass, deferred ? "deferred" : "forward");
        }
    }
    if (plan.hdr && !plan.find_pass(render::PassId::Post)) {
        throw Error("backend: an HDR frame plan needs a post pass to reach the 8-bit output");
    }
    if (!deferred) return;
    const render::PassPlan* gbuffer = plan.find_pass(render::PassId::GBuffer);
    if (!plan.hdr && gbuffer && !gbuffer->draws.empty() && !plan.find_pass(render::PassId::Final)) {
        throw Error(
            "backend: an LDR deferred frame plan that draws a G-buffer needs a final pass to decode the light buffer");
    }
    // The light shader rebuilds positions along camera rays (deferred_light.frag), which needs a
    // perspective projection: clip w = -view z. The frontend draws orthographic cameras forward.
    const glm::mat4& projection = plan.camera().constants.projection;
    if (projection[2][3] != -1.0f || projection[3][3] != 0.0f) {
        throw Error(
            "backend: a deferred frame plan needs a perspective projection (the camera view's projection "
            "is not one; orthographic cameras take the forward path)");
    }
}

void declare_frame(FrameBuilder& builder) {
    const render::FramePlan& plan = builder.plan();
    check_path_passes(plan);
    const auto features = plan.path == render::RenderingPath::Deferred ? deferred_features() : forward_features();
    for (const Feature& feature : features) feature.add(builder);
    for (const Feature& feature : frame_end_features()) feature.add(builder);
}

} // namespace engine::vulkan
