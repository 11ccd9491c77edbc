#pragma once
// SPIR-V loading and graphics pipelines for dynamic rendering.
#include <string>
#include <vector>

#include "engine/vulkan/context.hpp"

namespace engine::vulkan {

// Reads `<shader_dir>/<name>.spv`; a missing or malformed file is an Error naming the path.
VkShaderModule load_shader_module(VkDevice device, const std::string& shader_dir, const std::string& name);

struct PipelineDesc {
    std::string vertex_shader; // file name without .spv, e.g. "forward.vert"
    std::string fragment_shader;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    std::vector<VkFormat> color_formats;
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    VkFormat stencil_format = VK_FORMAT_UNDEFINED;
    bool mesh_vertices = true; // false: the vertex shader makes a full-screen triangle
    VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
    bool depth_test = true;
    bool depth_write = true;
    VkCompareOp depth_compare = VK_COMPARE_OP_LESS;
    bool blend = false;
    VkBlendFactor src_color = VK_BLEND_FACTOR_ONE;
    VkBlendFactor dst_color = VK_BLEND_FACTOR_ZERO;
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
