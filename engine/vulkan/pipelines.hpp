#pragma once
// SPIR-V loading and the pipelines: graphics pipelines for dynamic rendering, and compute ones.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/vulkan/context.hpp"
#include "engine/vulkan/spec_constants.hpp"

namespace engine::vulkan {

// Reads `<shader_dir>/<name>.spv`; a missing or malformed file is an Error naming the path.
std::vector<std::uint32_t> load_spirv_file(const std::string& shader_dir, const std::string& name);

// Where pipelines get their SPIR-V: the build's `<dir>/<name>.spv` files (read once), or code that
// shader hot reload compiled and put in their place (held in memory, never written to disk).
class ShaderStore {
public:
    ShaderStore() = default;
    explicit ShaderStore(std::string spirv_dir) : dir_(std::move(spirv_dir)) {}
    // The code of `name`, e.g. "forward.vert"; throws what load_spirv_file throws.
    const std::vector<std::uint32_t>& code(const std::string& name);
    // From now on these names (stage file name -> SPIR-V) give the new code.
    void replace(const std::map<std::string, std::vector<std::uint32_t>>& reloaded);
    const std::string& dir() const { return dir_; }

private:
    std::string dir_;
    std::unordered_map<std::string, std::vector<std::uint32_t>> code_;
};

// One colour attachment's blend and write mask, where a pipeline's attachments differ (a decal
// blends its albedo into RT0's colour and keeps the occlusion in its alpha; ambient occlusion
// multiplies RT0's alpha alone).
struct AttachmentBlend {
    bool blend = false;
    VkBlendFactor src_color = VK_BLEND_FACTOR_ONE;
    VkBlendFactor dst_color = VK_BLEND_FACTOR_ZERO;
    VkBlendFactor src_alpha = VK_BLEND_FACTOR_ONE;
    VkBlendFactor dst_alpha = VK_BLEND_FACTOR_ZERO;
    VkColorComponentFlags write_mask =
        VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    bool operator==(const AttachmentBlend&) const = default;
};

struct PipelineDesc {
    // Non-empty: a compute pipeline of this shader (e.g. "tiled_lighting_ldr.comp"), specialized
    // with `constants`; every graphics field below is ignored.
    std::string compute_shader;
    std::string vertex_shader;   // file name without .spv, e.g. "forward.vert"
    std::string fragment_shader; // empty: no fragment stage (depth and stencil only)
    VkPipelineLayout layout = VK_NULL_HANDLE;
    std::vector<VkFormat> color_formats;
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    VkFormat stencil_format = VK_FORMAT_UNDEFINED;
    bool mesh_vertices = true; // false: the vertex shader makes a full-screen triangle
    VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
    bool depth_test = true;
    bool depth_write = true;
    VkCompareOp depth_compare = VK_COMPARE_OP_LESS;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT; // must match the attachments' (forward MSAA)
    bool blend = false;
    VkBlendFactor src_color = VK_BLEND_FACTOR_ONE;
    VkBlendFactor dst_color = VK_BLEND_FACTOR_ZERO;
    VkColorComponentFlags color_write_mask =
        VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    // Non-empty: one per colour attachment, in place of blend, src_color, dst_color and
    // color_write_mask (which then apply to every attachment, alpha written as is).
    std::vector<AttachmentBlend> attachment_blends;
    bool depth_clamp = false; // needs the depthClamp feature (Context::depth_clamp)
    bool stencil_test = false;
    VkStencilOpState stencil_front{}; // reference and masks included
    VkStencilOpState stencil_back{};
    // The fragment (or compute) shader's specialization constants, set by name:
    // desc.constants.set(SpecConstant::BRDF, 2). The vertex stage keeps its defaults.
    SpecConstants constants;
};

// Equal descriptions make the same pipeline (every field, the stencil states and constants too).
bool same_pipeline(const PipelineDesc& a, const PipelineDesc& b);
std::size_t hash_pipeline(const PipelineDesc& desc);

// Owns a VkPipeline; moved into a RetireQueue when replaced while frames are in flight. It keeps
// its description, so hot reload can build the same pipeline again from new shader code.
class Pipeline {
public:
    Pipeline() = default;
    Pipeline(Context& context, ShaderStore& shaders, const PipelineDesc& desc);
    ~Pipeline() { reset(); }
    Pipeline(Pipeline&& other) noexcept { *this = std::move(other); }
    Pipeline& operator=(Pipeline&& other) noexcept;
    VkPipeline handle() const { return pipeline_; }
    const PipelineDesc& desc() const { return desc_; }
    bool uses_shader(const std::string& name) const {
        return pipeline_ &&
               (desc_.vertex_shader == name || desc_.fragment_shader == name || desc_.compute_shader == name);
    }
    void reset();

private:
    VkDevice device_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    PipelineDesc desc_;
    LiveTally tally_;
};

// The backend's one owner of pipelines, keyed by their whole description: a pass family asks for
// the description it needs and gets the pipeline built once. Each pipeline stays at its address
// until clear(), so callers may remember a pointer to it (hot reload rebuilds it in place, through
// for_each), and teardown is clear().
class PipelineCache {
public:
    Pipeline& get(Context& context, ShaderStore& shaders, const PipelineDesc& desc);
    template <class Visit>
    void for_each(Visit&& visit) {
        for (auto& [desc, pipeline] : pipelines_) visit(*pipeline);
    }
    std::size_t size() const { return pipelines_.size(); }
    void clear() { pipelines_.clear(); }

private:
    struct Hash {
        std::size_t operator()(const PipelineDesc& desc) const { return hash_pipeline(desc); }
    };
    struct Equal {
        bool operator()(const PipelineDesc& a, const PipelineDesc& b) const { return same_pipeline(a, b); }
    };
    std::unordered_map<PipelineDesc, std::unique_ptr<Pipeline>, Hash, Equal> pipelines_;
};

} // namespace engine::vulkan
