#include "engine/assets/texture_library.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace engine::assets {

scene::TextureHandle TextureLibrary::add(TextureAsset texture) {
    textures_.push_back(std::move(texture));
    return scene::TextureHandle{static_cast<std::uint32_t>(textures_.size() - 1)};
}

void TextureLibrary::release_pixels(scene::TextureHandle handle) {
    get(handle); // the range check
    TextureAsset& texture = textures_[handle.id];
    if (texture.keep_pixels) return;
    // Swapped with an empty vector: clear() would keep the capacity.
    for (RgbaImage& mip : texture.mips) std::vector<std::uint8_t>().swap(mip.pixels);
    texture.pixels_released = true;
}

const TextureAsset& TextureLibrary::get(scene::TextureHandle handle) const {
    if (!handle.valid() || handle.id >= textures_.size()) {
        throw std::out_of_range("texture handle " + std::to_string(handle.id) + " is not in the library of " +
                                std::to_string(textures_.size()) + " textures");
    }
    return textures_[handle.id];
}

} // namespace engine::assets
