#pragma once
// The texture table: every TextureAsset a world's materials sample, by index. A material's
// TextureHandle is the index here; the backend uploads the list in order (upload_textures), so
// scene texture i lands in slot kFirstSceneTexture + i. Like MeshLibrary, it only grows, so a
// handle stays valid for the library's lifetime.
#include <cstddef>
#include <span>
#include <vector>

#include "engine/assets/scene_asset.hpp"
#include "engine/scene/handles.hpp"

namespace engine::assets {

class TextureLibrary {
public:
    scene::TextureHandle add(TextureAsset texture);
    // Throws std::out_of_range for a handle this library never gave out.
    const TextureAsset& get(scene::TextureHandle handle) const;
    // After the backend uploaded the texture (Backend::upload_textures' on_uploaded): frees its
    // pixels (their memory) unless keep_pixels. Throws like get().
    void release_pixels(scene::TextureHandle handle);
    std::size_t size() const { return textures_.size(); }
    std::span<const TextureAsset> all() const { return textures_; }

private:
    std::vector<TextureAsset> textures_;
};

} // namespace engine::assets
