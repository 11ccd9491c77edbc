#pragma once
// The texture table: every uploaded texture by slot (0 white, 1 flat normal, scene texture i at
// kFirstSceneTexture + i), and one descriptor set (set 1: albedo, normal, occlusion, emission) per
// distinct combination the materials use, made on first use and cached. Per-material sets rather
// than one indexed array: lavapipe has no dynamic indexing of sampler arrays. Every binding of
// every set is written (lavapipe reads unwritten bindings as NULL).
#include <functional>
#include <map>
#include <span>
#include <vector>

#include "engine/assets/scene_asset.hpp"
#include "engine/vulkan/resources.hpp"

namespace engine::vulkan {

class TextureTable {
public:
    explicit TextureTable(Context& context);
    ~TextureTable();
    TextureTable(const TextureTable&) = delete;
    TextureTable& operator=(const TextureTable&) = delete;

    // Uploads the textures past those already uploaded (scene texture i keeps slot 2 + i). Waits for
    // the device first: the set is shared by the frames in flight. Throws past kMaxTextures.
    // `on_uploaded(i)` (when given) runs after texture i's copy finished and its staging buffer
    // was freed (Backend::upload_textures).
    void upload(std::span<const assets::TextureAsset> textures,
                const std::function<void(std::size_t)>& on_uploaded = {});

    VkDescriptorSetLayout layout() const { return layout_; }
    // The set for a material's four texture slots; throws when a slot was never uploaded.
    VkDescriptorSet set_for(std::uint32_t albedo, std::uint32_t normal, std::uint32_t occlusion,
                            std::uint32_t emission);
    std::size_t scene_texture_count() const;
    std::size_t set_count() const { return sets_.size(); } // material texture sets made so far
    // Drops every scene texture and cached set (waiting for the device first); the defaults stay,
    // so the next upload() starts again at scene texture 0.
    void release_scene_textures();

private:
    void release(); // everything the table made, as the destructor frees it
    // Uploads through `staging`, made larger when the texture needs more.
    void add(const assets::TextureAsset& texture, Buffer& staging);
    VkSampler sampler_for(const assets::TextureAsset& texture);

    Context& context_;
    VkDescriptorSetLayout layout_ = VK_NULL_HANDLE;
    std::vector<VkDescriptorPool> pools_; // each holds kSetsPerPool sets; a new one when full
    std::uint32_t sets_in_last_pool_ = 0;
    std::map<std::uint64_t, VkDescriptorSet> sets_;
    std::vector<Image> images_;       // by slot
    std::vector<VkSampler> samplers_; // by slot, owned by sampler_cache_
    std::map<std::uint32_t, VkSampler> sampler_cache_;
};

} // namespace engine::vulkan
