// Ambient occlusion (SSAO; Unity's post-processing stack calls it Ambient Occlusion), a feature
// built on the frame's features alone. From depth and normals (the G-buffer in deferred, a
// depth-normals pre-pass of the forward base pass's draws in forward) it finds each pixel's
// occlusion (ssao.frag: `ssao.samples` points within `ssao.radius` world units, `ssao.intensity`),
// at half or full resolution by tier, then blurs it by depth into a full-size "ambient
// occlusion" image (ssao_blur.frag) and applies it:
// - deferred, before the reflections and lights, to the ambient light and the reflections only
//   (Unity's "ambient only"): RT0's occlusion, which the reflections read, and RT3, which holds
//   the ambient (and, as in Unity, the emission) before any light; in LDR RT3 holds
//   exp2(-light), so a new light buffer is written from it (and published as "light buffer");
// - forward, after the scene is drawn, to the whole image.
// Off unless `ssao.enabled`.
#include <array>
#include <bit>

#include "engine/vulkan/features/features.hpp"
#include "engine/vulkan/scene_drawing.hpp"

namespace engine::vulkan {

const std::array<render::SettingDecl, 5> kAmbientOcclusionSettings = {{
    {"ssao.enabled", render::SettingType::Bool, 0, 1, {0, 0, 0}, "screen-space ambient occlusion"},
    {"ssao.radius",
     render::SettingType::Float,
     0.05,
     5.0,
     {0.5, 0.5, 0.5},
     "how far (world units) occluders are looked for"},
    {"ssao.intensity", render::SettingType::Float, 0.0, 4.0, {1.0, 1.0, 1.0}, "how dark full occlusion is"},
    {"ssao.samples", render::SettingType::Int, 4, 32, {8, 12, 16}, "points tested per pixel"},
    {"ssao.half_resolution",
     render::SettingType::Bool,
     0,
     1,
     {1, 1, 0},
     "occlusion found at half the resolution (blurred back up by depth)"},
}};

namespace {

constexpr VkFormat kOcclusionFormat = VK_FORMAT_R8_UNORM;
constexpr std::uint32_t kOcclusionBinding = 7; // set 1: the blur's raw input, the composite's result

// The feature's pipelines, its family in the pipeline library: a pass's, by what it is made for.
struct SsaoPipeline {
    enum class Pass : std::uint8_t { DepthNormals, Occlusion, Blur, Apply, Composite };
    Pass pass = Pass::DepthNormals;
    std::uint32_t samples = 0; // Occlusion: SAMPLES
    bool half = false;         // Occlusion, Blur: HALF_RESOLUTION
    // DepthNormals: the depth's; Apply: the scene colour's; Composite: the light buffer's.
    VkFormat format = VK_FORMAT_UNDEFINED;
    bool hdr = false; // Composite
    auto operator<=>(const SsaoPipeline&) const = default;
};

struct Settings {
    bool enabled = false;
    float radius = 0.5f, intensity = 1.0f;
    std::uint32_t samples = 12;
    bool half = true;
};

Settings settings_of(const render::FramePlan& plan) {
    Settings s;
    const render::SettingValues& v = plan.settings;
    // A plan made without the declarations (a test's, a tool's) has none: off.
    if (!v.has("ssao.enabled") || !v.get_bool("ssao.enabled")) return s;
    s.enabled = true;
    s.radius = v.get_float("ssao.radius");
    s.intensity = v.get_float("ssao.intensity");
    s.samples = static_cast<std::uint32_t>(v.get_int("ssao.samples"));
    s.half = v.get_bool("ssao.half_resolution");
    return s;
}

std::uint32_t packed_radius_intensity(const Settings& s) {
    // Two halves in the draw's one push constant (ssao.frag: unpackHalf2x16).
    const auto half = [](float f) {
        const std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
        const std::uint32_t sign = (bits >> 16) & 0x8000u;
        const int exponent = int((bits >> 23) & 0xFF) - 127 + 15;
        if (exponent <= 0) return sign;            // tiny: zero
        if (exponent >= 31) return sign | 0x7BFFu; // huge: the largest half
        return sign | std::uint32_t(exponent) << 10 | ((bits >> 13) & 0x3FFu);
    };
    return half(s.radius) | half(s.intensity) << 16;
}

PipelineDesc fullscreen(const char* fragment, std::vector<VkFormat> formats) {
    PipelineDesc desc;
    desc.vertex_shader = "fullscreen.vert";
    desc.fragment_shader = fragment;
    desc.color_formats = std::move(formats);
    desc.mesh_vertices = false;
    desc.cull = VK_CULL_MODE_NONE;
    desc.depth_test = false;
    desc.depth_write = false;
    return desc;
}

// Multiplies what is there by the shader's output: colour (rgb) or alpha alone.
AttachmentBlend multiply(VkColorComponentFlags mask) {
    return {.blend = true,
            .src_color = VK_BLEND_FACTOR_ZERO,
            .dst_color = VK_BLEND_FACTOR_SRC_COLOR,
            .src_alpha = VK_BLEND_FACTOR_ZERO,
            .dst_alpha = VK_BLEND_FACTOR_SRC_ALPHA,
            .write_mask = mask};
}

constexpr VkColorComponentFlags kRgb = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT;

// The forward path's depth and normals: the base pass's draws (each opaque object once).
void add_depth_normals(FrameBuilder& frame, ResourceId depth, ResourceId normals) {
    const VkAttachmentLoadOp clear = VK_ATTACHMENT_LOAD_OP_CLEAR;
    const VkFormat depth_format = frame.setup().depth_stencil_format;
    frame.add_pass({"ssao depth-normals",
                    {color(normals, clear, {{0.5f, 0.5f, 1.0f, 0.0f}}),
                     depth_stencil(depth, Use::DepthStencilWrite, clear, VK_ATTACHMENT_STORE_OP_STORE, clear,
                                   VK_ATTACHMENT_STORE_OP_DONT_CARE)}},
                   [depth_format](PassRecording& rec) {
                       const SsaoPipeline key{.pass = SsaoPipeline::Pass::DepthNormals, .format = depth_format};
                       rec.draws.bind_pipeline(rec.pipeline(key, [&](PipelineDesc& d) {
                           d.vertex_shader = "forward.vert";
                           d.fragment_shader = "ssao_normals.frag";
                           d.color_formats = {kNormalFormat};
                           d.depth_format = d.stencil_format = depth_format;
                       }));
                       for (const render::PassPlan& pass : rec.plan.passes) {
                           if (pass.id != render::PassId::ForwardBase || pass.view != 0) continue;
                           rec.draws.bind_view(pass.view);
                           for (const render::DrawCommand& draw : pass.draws) rec.draws.draw(pass, draw);
                       }
                   });
}

} // namespace

void add_ambient_occlusion(FrameBuilder& frame) {
    const render::FramePlan& plan = frame.plan();
    const Settings s = settings_of(plan);
    if (!s.enabled || frame.setup().probe_face) return;
    const bool deferred = plan.path == render::RenderingPath::Deferred;
    Blackboard& board = frame.board();
    // Deferred: what the G-buffer stored (a debug view shows the G-buffer as it is). Forward: a
    // pre-pass of its own.
    if (deferred && (!board.has(board::kAlbedo) || plan.debug_view != render::DebugView::Shaded)) return;
    ResourceId depth = kNoResource, normals = kNoResource;
    if (deferred) {
        depth = board.get(board::kDepth);
        normals = board.get(board::kNormal);
    } else {
        depth = frame.create({"ssao depth", frame.setup().depth_stencil_format});
        normals = frame.create({"ssao normals", kNormalFormat});
        add_depth_normals(frame, depth, normals);
    }
    const std::uint32_t push = packed_radius_intensity(s);
    const ResourceId raw =
        frame.create({.name = "ambient occlusion (raw)", .format = kOcclusionFormat, .scale = s.half ? 0.5f : 1.0f});
    frame.add_pass(
        {"ssao",
         {sampled(depth).at(1, 0), sampled_or(kNoResource, Dummy::Texture2D).at(1, 1),
          sampled_or(kNoResource, Dummy::Texture2D).at(1, 2), sampled(normals).at(1, 3),
          sampled_or(kNoResource, Dummy::Texture2D).at(1, 4), sampled_or(kNoResource, Dummy::Texture2D).at(1, 5),
          sampled_or(kNoResource, Dummy::Texture2D).at(1, 6), color(raw, VK_ATTACHMENT_LOAD_OP_DONT_CARE)}},
        [s, push](PassRecording& rec) {
            const SsaoPipeline key{.pass = SsaoPipeline::Pass::Occlusion, .samples = s.samples, .half = s.half};
            rec.draws.bind_pipeline(rec.pipeline(key, [&](PipelineDesc& d) {
                d = fullscreen("ssao.frag", {kOcclusionFormat});
                d.constants.set(SpecConstant::SAMPLES, s.samples).set(SpecConstant::HALF_RESOLUTION, s.half);
            }));
            vkCmdPushConstants(rec.cmd, rec.layout, kDrawPushConstants.stageFlags, 0, sizeof(push), &push);
            rec.draws.draw_fullscreen();
        });
    const ResourceId occlusion = frame.create({"ambient occlusion", kOcclusionFormat}, "ambient occlusion");
    frame.add_pass({"ssao blur",
                    {sampled(depth).at(1, 0), sampled(raw).at(1, kOcclusionBinding),
                     color(occlusion, VK_ATTACHMENT_LOAD_OP_DONT_CARE)}},
                   [s](PassRecording& rec) {
                       const SsaoPipeline key{.pass = SsaoPipeline::Pass::Blur, .half = s.half};
                       rec.draws.bind_pipeline(rec.pipeline(key, [&](PipelineDesc& d) {
                           d = fullscreen("ssao_blur.frag", {kOcclusionFormat});
                           d.constants.set(SpecConstant::HALF_RESOLUTION, s.half);
                       }));
                       rec.draws.draw_fullscreen();
                   });

    const VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_LOAD;
    if (!deferred) {
        const ResourceId scene = board.get(plan.hdr ? board::kHdrColor : board::kOutput);
        const VkFormat format = plan.hdr ? frame.setup().hdr_format : kOutputFormat;
        frame.add_pass({"ssao apply", {sampled(occlusion).at(1, kOcclusionBinding), color(scene, load)}},
                       [format](PassRecording& rec) {
                           const SsaoPipeline key{.pass = SsaoPipeline::Pass::Apply, .format = format};
                           rec.draws.bind_pipeline(rec.pipeline(key, [&](PipelineDesc& d) {
                               d = fullscreen("ssao_apply.frag", {format});
                               d.attachment_blends = {multiply(kRgb)};
                           }));
                           rec.draws.draw_fullscreen();
                       });
        return;
    }
    const ResourceId albedo = board.get(board::kAlbedo);
    const ResourceId light = board.get(board::kLightBuffer);
    std::vector<Access> accesses;
    for (std::uint32_t b = 0; b < kGBufferInputs; ++b) {
        accesses.push_back(sampled_or(b == 4 && !plan.hdr ? light : kNoResource, Dummy::Texture2D).at(1, b));
    }
    accesses.push_back(sampled(occlusion).at(1, kOcclusionBinding));
    accesses.push_back(color(albedo, load));
    ResourceId target = light;
    if (plan.hdr) {
        accesses.push_back(color(light, load));
    } else {
        target = frame.create({"RT3 light buffer (LDR), occluded", kLdrLightFormat}, std::string(board::kLightBuffer));
        accesses.push_back(color(target, VK_ATTACHMENT_LOAD_OP_DONT_CARE));
    }
    const VkFormat light_format = plan.hdr ? frame.setup().hdr_format : kLdrLightFormat;
    const bool hdr = plan.hdr;
    frame.add_pass({"ssao composite", std::move(accesses)}, [hdr, light_format](PassRecording& rec) {
        const SsaoPipeline key{.pass = SsaoPipeline::Pass::Composite, .format = light_format, .hdr = hdr};
        rec.draws.bind_pipeline(rec.pipeline(key, [&](PipelineDesc& d) {
            d = fullscreen("ssao_composite.frag", {kAlbedoFormat, light_format});
            d.constants.set(SpecConstant::MODE, hdr ? 0u : 1u);
            // RT3: multiplied in HDR, written anew (exp2 domain) in LDR.
            d.attachment_blends = {multiply(VK_COLOR_COMPONENT_A_BIT), hdr ? multiply(kRgb) : AttachmentBlend{}};
        }));
        rec.draws.draw_fullscreen();
    });
}

} // namespace engine::vulkan
