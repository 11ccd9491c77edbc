#include "engine/vulkan/descriptors.hpp"

#include <array>

namespace engine::vulkan {
namespace {

// A frame's pool: room for more sets than any frame here has used (about 20), so one pool a slot
// is the rule and a second one the exception; nothing depends on these numbers being right.
constexpr std::uint32_t kSetsPerPool = 64;
constexpr std::array<VkDescriptorPoolSize, 5> kPoolSizes = {{
    {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8 * kSetsPerPool},
    {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kSetsPerPool},
    {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kSetsPerPool},
    {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, kSetsPerPool},
    {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 8 * kSetsPerPool},
}};

} // namespace

DescriptorLayouts::~DescriptorLayouts() {
    for (auto& [key, layout] : pipeline_layouts_) vkDestroyPipelineLayout(device_, layout, nullptr);
    for (auto& [key, layout] : set_layouts_) vkDestroyDescriptorSetLayout(device_, layout, nullptr);
}

DescriptorLayouts::SetKey DescriptorLayouts::set_key(std::span<const SetBinding> bindings) {
    SetKey key;
    for (const SetBinding& b : bindings) {
        key.push_back(std::uint64_t(b.binding) << 32 | std::uint64_t(b.type));
        key.push_back(std::uint64_t(b.count) << 32 | std::uint64_t(b.stages));
    }
    return key;
}

VkDescriptorSetLayout DescriptorLayouts::set_layout(std::span<const SetBinding> bindings) {
    SetKey key = set_key(bindings);
    if (auto found = set_layouts_.find(key); found != set_layouts_.end()) return found->second;
    std::vector<VkDescriptorSetLayoutBinding> vk;
    for (const SetBinding& b : bindings) vk.push_back({b.binding, b.type, b.count, b.stages, nullptr});
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = static_cast<std::uint32_t>(vk.size());
    info.pBindings = vk.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorSetLayout(device_, &info, nullptr, &layout));
    set_layouts_.emplace(std::move(key), layout);
    return layout;
}

VkPipelineLayout DescriptorLayouts::pipeline_layout(std::span<const VkDescriptorSetLayout> sets,
                                                    VkPushConstantRange push) {
    std::vector<std::uint64_t> key;
    for (const VkDescriptorSetLayout set : sets) key.push_back(reinterpret_cast<std::uint64_t>(set));
    key.push_back(std::uint64_t(push.stageFlags) << 32 | push.size);
    key.push_back(push.offset);
    if (auto found = pipeline_layouts_.find(key); found != pipeline_layouts_.end()) return found->second;
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = static_cast<std::uint32_t>(sets.size());
    info.pSetLayouts = sets.data();
    info.pushConstantRangeCount = push.size > 0 ? 1 : 0;
    info.pPushConstantRanges = push.size > 0 ? &push : nullptr;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VK_CHECK(vkCreatePipelineLayout(device_, &info, nullptr, &layout));
    pipeline_layouts_.emplace(std::move(key), layout);
    return layout;
}

DescriptorAllocator& DescriptorAllocator::operator=(DescriptorAllocator&& other) noexcept {
    if (this != &other) {
        release();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        pools_ = std::move(other.pools_);
        other.pools_.clear();
        current_ = std::exchange(other.current_, 0);
    }
    return *this;
}

DescriptorAllocator::~DescriptorAllocator() { release(); }

void DescriptorAllocator::release() {
    for (const VkDescriptorPool pool : pools_) vkDestroyDescriptorPool(device_, pool, nullptr);
    pools_.clear();
    current_ = 0;
}

VkDescriptorPool DescriptorAllocator::make_pool() {
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.maxSets = kSetsPerPool;
    info.poolSizeCount = static_cast<std::uint32_t>(kPoolSizes.size());
    info.pPoolSizes = kPoolSizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorPool(device_, &info, nullptr, &pool));
    pools_.push_back(pool);
    return pool;
}

VkDescriptorSet DescriptorAllocator::allocate(VkDescriptorSetLayout layout) {
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    // Each pool is tried once; a full one is passed for the next (a new one at the end).
    for (;;) {
        const bool fresh = current_ == pools_.size();
        if (fresh) make_pool();
        info.descriptorPool = pools_[current_];
        const VkResult result = vkAllocateDescriptorSets(device_, &info, &set);
        if (result == VK_SUCCESS) return set;
        // A set that does not fit an empty pool never will.
        if (fresh || (result != VK_ERROR_OUT_OF_POOL_MEMORY && result != VK_ERROR_FRAGMENTED_POOL)) {
            throw_vulkan_error(result, "vkAllocateDescriptorSets", __FILE__, __LINE__);
        }
        ++current_;
    }
}

void DescriptorAllocator::reset() {
    for (const VkDescriptorPool pool : pools_) VK_CHECK(vkResetDescriptorPool(device_, pool, 0));
    current_ = 0;
}

} // namespace engine::vulkan
