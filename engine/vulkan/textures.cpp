#include "engine/vulkan/textures.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include "engine/render/frame_plan.hpp"

namespace engine::vulkan {
namespace {

VkSamplerAddressMode address_mode(assets::TextureWrap wrap) {
    switch (wrap) {
        case assets::TextureWrap::ClampToEdge:
            return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        case assets::TextureWrap::MirroredRepeat:
            return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        case assets::TextureWrap::Repeat:
            break;
    }
    return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

VkFilter filter(assets::TextureFilter f) {
    return f == assets::TextureFilter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
}

assets::TextureAsset solid_texture(const char* name, std::uint8_t r, std::uint8_t g, std::uint8_t b, bool srgb) {
    assets::TextureAsset t;
    t.name = name;
    t.srgb = srgb;
    t.mipmaps = false;
    t.mips.push_back(assets::RgbaImage{1, 1, {r, g, b, 255}});
    return t;
}

VkFormat texture_format(assets::TextureCompression compression, bool srgb) {
    switch (compression) {
        case assets::TextureCompression::Bc1:
            return srgb ? VK_FORMAT_BC1_RGB_SRGB_BLOCK : VK_FORMAT_BC1_RGB_UNORM_BLOCK;
        case assets::TextureCompression::Bc3:
            return srgb ? VK_FORMAT_BC3_SRGB_BLOCK : VK_FORMAT_BC3_UNORM_BLOCK;
        case assets::TextureCompression::Bc5:
            return VK_FORMAT_BC5_UNORM_BLOCK; // two linear channels whatever `srgb` says
        case assets::TextureCompression::None:
            break;
    }
    return srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
}

constexpr std::uint32_t kSetsPerPool = 256;
constexpr std::uint32_t kBindings = 4; // albedo, normal, occlusion, emission

} // namespace

TextureTable::TextureTable(Context& context) : context_(context) {
    VkDevice device = context.device;
    std::array<VkDescriptorSetLayoutBinding, kBindings> bindings{};
    for (std::uint32_t b = 0; b < kBindings; ++b) {
        bindings[b] = {b, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    }
    VkDescriptorSetLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    layout_info.bindingCount = kBindings;
    layout_info.pBindings = bindings.data();
    VK_CHECK(vkCreateDescriptorSetLayout(device, &layout_info, nullptr, &layout_));
    try {
        Buffer staging;
        add(solid_texture("white", 255, 255, 255, true), staging);
        add(solid_texture("flat normal", 128, 128, 255, false), staging);
    } catch (...) {
        release(); // the destructor does not run for a constructor that throws
        throw;
    }
}

TextureTable::~TextureTable() { release(); }

void TextureTable::release() {
    VkDevice device = context_.device;
    vkDeviceWaitIdle(device);
    images_.clear();
    for (const auto& [key, sampler] : sampler_cache_) vkDestroySampler(device, sampler, nullptr);
    for (VkDescriptorPool pool : pools_) vkDestroyDescriptorPool(device, pool, nullptr);
    vkDestroyDescriptorSetLayout(device, layout_, nullptr);
}

std::size_t TextureTable::scene_texture_count() const { return images_.size() - render::kFirstSceneTexture; }

void TextureTable::release_scene_textures() {
    VK_CHECK(vkDeviceWaitIdle(context_.device));
    images_.resize(render::kFirstSceneTexture);
    samplers_.resize(render::kFirstSceneTexture);
    sets_.clear();
    for (VkDescriptorPool pool : pools_) vkDestroyDescriptorPool(context_.device, pool, nullptr);
    pools_.clear();
    sets_in_last_pool_ = 0;
}

void TextureTable::upload(std::span<const assets::TextureAsset> textures,
                          const std::function<void(std::size_t)>& on_uploaded) {
    const std::size_t already = scene_texture_count();
    if (textures.size() <= already) return;
    if (render::kFirstSceneTexture + textures.size() > render::kMaxTextures) {
        throw Error("textures: the scene has " + std::to_string(textures.size()) + " textures; the backend holds " +
                    std::to_string(render::kMaxTextures - render::kFirstSceneTexture));
    }
    // One staging buffer for the batch, grown to the largest texture's bytes: not a new
    // allocation each texture (which the vendors' best practices flag), and no larger than before.
    Buffer staging;
    for (std::size_t i = already; i < textures.size(); ++i) {
        add(textures[i], staging);
        if (on_uploaded) on_uploaded(i);
    }
}

VkSampler TextureTable::sampler_for(const assets::TextureAsset& t) {
    // A texture sampled without mipmaps but with mips is held to the top one; one with a single
    // mip needs no clamp (a clamp costs some GPUs, Arm's best practices say).
    const bool clamp_to_top = !t.mipmaps && t.mips.size() > 1;
    const std::uint32_t key = static_cast<std::uint32_t>(t.wrap_u) | static_cast<std::uint32_t>(t.wrap_v) << 4 |
                              static_cast<std::uint32_t>(t.mag_filter) << 8 |
                              static_cast<std::uint32_t>(t.min_filter) << 12 | (clamp_to_top ? 1u << 16 : 0u);
    if (auto found = sampler_cache_.find(key); found != sampler_cache_.end()) return found->second;
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = filter(t.mag_filter);
    info.minFilter = filter(t.min_filter);
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.addressModeU = address_mode(t.wrap_u);
    info.addressModeV = address_mode(t.wrap_v);
    info.addressModeW = info.addressModeU; // unused by 2D images; alike, as Arm's best practices ask
    info.maxLod = clamp_to_top ? 0.0f : VK_LOD_CLAMP_NONE;
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(context_.device, &info, nullptr, &sampler));
    sampler_cache_.emplace(key, sampler);
    return sampler;
}

void TextureTable::add(const assets::TextureAsset& texture, Buffer& staging) {
    if (texture.pixels_released) {
        throw Error("textures: texture '" + texture.name +
                    "' has no pixels: they were released after an earlier upload (keep_pixels keeps them)");
    }
    if (texture.mips.empty() || texture.mips[0].width == 0 || texture.mips[0].height == 0) {
        throw Error("textures: texture '" + texture.name + "' has no image");
    }
    for (const assets::RgbaImage& mip : texture.mips) {
        if (mip.pixels.size() != std::size_t(mip.width) * mip.height * 4) {
            throw Error("textures: texture '" + texture.name +
                        "' has a mip level whose size does not match its pixels");
        }
    }
    // Each mip's bytes as the image holds them: RGBA8 as given, or compressed here.
    const assets::TextureCompression compression =
        context_.texture_compression_bc ? texture.compression : assets::TextureCompression::None;
    std::vector<std::vector<std::uint8_t>> compressed;
    VkDeviceSize total = 0;
    for (const assets::RgbaImage& mip : texture.mips) {
        if (compression != assets::TextureCompression::None) {
            compressed.push_back(assets::compress_mip(mip, compression));
            total += compressed.back().size();
        } else {
            total += mip.pixels.size();
        }
    }
    const VkFormat format = texture_format(compression, texture.srgb);
    const auto levels = static_cast<std::uint32_t>(texture.mips.size());
    Image image(context_, {format,
                           {texture.mips[0].width, texture.mips[0].height},
                           VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                           VK_IMAGE_ASPECT_COLOR_BIT,
                           levels});
    if (!staging || staging.size() < total) staging = Buffer(context_, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    std::vector<VkBufferImageCopy> copies;
    VkDeviceSize offset = 0;
    for (std::uint32_t level = 0; level < levels; ++level) {
        const assets::RgbaImage& mip = texture.mips[level];
        const std::vector<std::uint8_t>& bytes = compressed.empty() ? mip.pixels : compressed[level];
        std::memcpy(static_cast<std::uint8_t*>(staging.mapped()) + offset, bytes.data(), bytes.size());
        VkBufferImageCopy copy{};
        copy.bufferOffset = offset; // a multiple of the block's bytes: every level is whole blocks
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
        copy.imageExtent = {mip.width, mip.height, 1};
        copies.push_back(copy);
        offset += bytes.size();
    }
    context_.submit_and_wait([&](VkCommandBuffer cmd) {
        transition_image(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                         VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        vkCmdCopyBufferToImage(cmd, staging.handle(), image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               static_cast<std::uint32_t>(copies.size()), copies.data());
        transition_image(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                         VK_ACCESS_2_SHADER_READ_BIT);
    });
    samplers_.push_back(sampler_for(texture));
    images_.push_back(std::move(image));
}

VkDescriptorSet TextureTable::set_for(std::uint32_t albedo, std::uint32_t normal, std::uint32_t occlusion,
                                      std::uint32_t emission) {
    const std::array<std::uint32_t, kBindings> slots = {albedo, normal, occlusion, emission};
    std::uint64_t key = 0;
    for (const std::uint32_t slot : slots) {
        if (slot >= images_.size()) {
            throw Error("textures: a material samples texture slot " + std::to_string(slot) + " but " +
                        std::to_string(images_.size()) + " are uploaded");
        }
        key = key << 16 | slot;
    }
    if (auto found = sets_.find(key); found != sets_.end()) return found->second;

    if (pools_.empty() || sets_in_last_pool_ == kSetsPerPool) {
        const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kSetsPerPool * kBindings};
        VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        pool_info.maxSets = kSetsPerPool;
        pool_info.poolSizeCount = 1;
        pool_info.pPoolSizes = &size;
        VkDescriptorPool pool = VK_NULL_HANDLE;
        VK_CHECK(vkCreateDescriptorPool(context_.device, &pool_info, nullptr, &pool));
        pools_.push_back(pool);
        sets_in_last_pool_ = 0;
    }
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pools_.back();
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &layout_;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateDescriptorSets(context_.device, &alloc, &set));
    ++sets_in_last_pool_;

    std::array<VkDescriptorImageInfo, kBindings> infos{};
    std::array<VkWriteDescriptorSet, kBindings> writes{};
    for (std::uint32_t b = 0; b < kBindings; ++b) {
        infos[b] = {samplers_[slots[b]], images_[slots[b]].view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[b].dstSet = set;
        writes[b].dstBinding = b;
        writes[b].descriptorCount = 1;
        writes[b].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[b].pImageInfo = &infos[b];
    }
    vkUpdateDescriptorSets(context_.device, kBindings, writes.data(), 0, nullptr);
    sets_.emplace(key, set);
    return set;
}

} // namespace engine::vulkan
