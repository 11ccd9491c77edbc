// How a pass uses an image: the declaration helpers, and the layout, stages and access each use
// means (what the graph's barriers are made of).
#include "engine/vulkan/render_graph.hpp"

namespace engine::vulkan {
namespace {

constexpr VkPipelineStageFlags2 kFragmentTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kDepthStencilAccess =
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;

bool loads(VkAttachmentLoadOp op) { return op == VK_ATTACHMENT_LOAD_OP_LOAD; }

} // namespace

bool is_depth(VkFormat format) {
    switch (format) {
        case VK_FORMAT_D16_UNORM:
        case VK_FORMAT_X8_D24_UNORM_PACK32:
        case VK_FORMAT_D32_SFLOAT:
        case VK_FORMAT_D16_UNORM_S8_UINT:
        case VK_FORMAT_D24_UNORM_S8_UINT:
        case VK_FORMAT_D32_SFLOAT_S8_UINT:
            return true;
        default:
            return false;
    }
}

bool has_stencil(VkFormat format) {
    return format == VK_FORMAT_D16_UNORM_S8_UINT || format == VK_FORMAT_D24_UNORM_S8_UINT ||
           format == VK_FORMAT_D32_SFLOAT_S8_UINT || format == VK_FORMAT_S8_UINT;
}

VkImageLayout sampled_layout(VkFormat format) {
    return has_stencil(format) ? VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL
                               : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
}

Access color(ResourceId resource, VkAttachmentLoadOp load, VkClearColorValue clear, VkAttachmentStoreOp store) {
    Access access;
    access.resource = resource;
    access.use = Use::ColorAttachment;
    access.load = load;
    access.store = store;
    access.clear.color = clear;
    return access;
}

Access depth_stencil(ResourceId resource, Use use, VkAttachmentLoadOp load, VkAttachmentStoreOp store,
                     VkAttachmentLoadOp stencil_load, VkAttachmentStoreOp stencil_store) {
    Access access;
    access.resource = resource;
    access.use = use;
    access.load = load;
    access.store = store;
    access.stencil_load = stencil_load;
    access.stencil_store = stencil_store;
    access.clear.depthStencil = {1.0f, 0};
    return access;
}

namespace {
Access simple(ResourceId resource, Use use) {
    Access access;
    access.resource = resource;
    access.use = use;
    return access;
}
} // namespace

Access sampled(ResourceId resource) { return simple(resource, Use::Sampled); }
Access compute_sampled(ResourceId resource) { return simple(resource, Use::ComputeSampled); }
Access storage(ResourceId resource) { return simple(resource, Use::Storage); }
Access storage_write(ResourceId resource) { return simple(resource, Use::StorageWrite); }
Access transfer_src(ResourceId resource) { return simple(resource, Use::TransferSrc); }
Access transfer_dst(ResourceId resource) { return simple(resource, Use::TransferDst); }

UseState use_state(const Access& access, VkFormat format) {
    switch (access.use) {
        case Use::ColorAttachment:
            // Read as well as written: blending and loads read what is there.
            return {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, true,
                    loads(access.load)};
        case Use::ResolveTarget:
            return {VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, true, false};
        case Use::DepthStencilWrite:
            return {VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, kFragmentTests, kDepthStencilAccess, true,
                    loads(access.load) || loads(access.stencil_load)};
        case Use::DepthReadStencilWrite:
            return {VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_STENCIL_ATTACHMENT_OPTIMAL, kFragmentTests, kDepthStencilAccess,
                    true, true};
        case Use::DepthRead:
            return {VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, kFragmentTests,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, false, true};
        case Use::Sampled:
            return {sampled_layout(format), VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT, false,
                    true};
        case Use::ComputeSampled:
            return {sampled_layout(format), VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT, false,
                    true};
        case Use::Storage:
            return {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, true, true};
        case Use::StorageWrite:
            return {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, true, false};
        case Use::TransferSrc:
            return {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT, false, true};
        case Use::TransferDst:
            return {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                    VK_ACCESS_2_TRANSFER_WRITE_BIT, true, false};
    }
    return {};
}

} // namespace engine::vulkan
