#pragma once
// Descriptor sets without counting: set layouts and pipeline layouts are made once per
// description and kept (DescriptorLayouts), and a frame's sets come from pools that a frame slot
// owns, grows when one runs out and resets when the slot's fence has passed (DescriptorAllocator).
// The render graph derives its passes' layouts from their declarations (render_graph.hpp, bind()).
#include <cstdint>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include "engine/vulkan/render_graph.hpp"
#include "engine/vulkan/resources.hpp"

namespace engine::vulkan {

class DescriptorLayouts {
public:
    explicit DescriptorLayouts(VkDevice device) : device_(device) {}
    DescriptorLayouts(const DescriptorLayouts&) = delete;
    DescriptorLayouts& operator=(const DescriptorLayouts&) = delete;
    ~DescriptorLayouts();

    // The set layout of these bindings (the same handle for the same bindings, for good).
    VkDescriptorSetLayout set_layout(std::span<const SetBinding> bindings);
    // The pipeline layout of these set layouts (set 0 first) and push constant range (size 0: none).
    VkPipelineLayout pipeline_layout(std::span<const VkDescriptorSetLayout> sets, VkPushConstantRange push);

private:
    using SetKey = std::vector<std::uint64_t>;
    static SetKey set_key(std::span<const SetBinding> bindings);
    VkDevice device_;
    std::map<SetKey, VkDescriptorSetLayout> set_layouts_;
    std::map<std::vector<std::uint64_t>, VkPipelineLayout> pipeline_layouts_;
};

class DescriptorAllocator {
public:
    DescriptorAllocator() = default;
    explicit DescriptorAllocator(VkDevice device) : device_(device) {}
    DescriptorAllocator(DescriptorAllocator&& other) noexcept { *this = std::move(other); }
    DescriptorAllocator& operator=(DescriptorAllocator&& other) noexcept;
    ~DescriptorAllocator();

    // A set of `layout` for this frame: valid until reset().
    VkDescriptorSet allocate(VkDescriptorSetLayout layout);
    // Every set allocated so far is free again (the GPU no longer uses them: after the fence).
    void reset();
    std::size_t pool_count() const { return pools_.size(); }

private:
    VkDescriptorPool make_pool();
    void release();
    VkDevice device_ = VK_NULL_HANDLE;
    std::vector<VkDescriptorPool> pools_;
    std::size_t current_ = 0; // the pool allocations come from; the ones before it are full
};

} // namespace engine::vulkan
