#pragma once
// SPIR-V loading and graphics pipelines for dynamic rendering.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/vulkan/context.hpp"

namespace engine::vulkan {

// Reads `<shader_dir>/<name>.spv`; a missing or malformed file is an Error naming the path.
VkShaderModule load_shader_module(VkDevice device, const std::string& shader_dir, const std::string& name);

struct PipelineDesc {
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
    bool depth_clamp = false; // needs the depthClamp feature (Context::depth_clamp)
    bool stencil_test = false;
    VkStencilOpState stencil_front{}; // reference and masks included
    VkStencilOpState stencil_back{};
    // Fragment shader specialization constants: value i is constant_id i (32-bit each).
    std::vector<std::uint32_t> fragment_constants;
};

// Owns a VkPipeline; moved into a RetireQueue when replaced while frames are in flight.
class Pipeline {
public:
    Pipeline() = default;
    Pipeline(VkDevice device, const std::string& shader_dir, const PipelineDesc& desc);
    ~Pipeline() { reset(); }
    Pipeline(Pipeline&& other) noexcept { *this = std::move(other); }
    Pipeline& operator=(Pipeline&& other) noexcept;
    VkPipeline handle() const { return pipeline_; }
    void reset();

private:
    VkDevice device_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
};

} // namespace engine::vulkan
