#pragma once

// Materials are shared: the data (Material) lives once in a MaterialTable, and each entity carries
// a MaterialRef component holding its MaterialHandle. The renderer batches and sorts by the
// handle's id; editing a Material in the table changes every entity that uses it.
//
// The MaterialTable sits beside the Registry (whoever owns the scene owns both). Materials are
// never removed, so a handle stays valid for the table's lifetime. Colours are linear, not sRGB.

#include "engine/scene/handles.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace engine::scene {

// How a surface treats alpha (the Unity Standard shader's four modes).
enum class RenderingMode : std::uint8_t {
    Opaque,      // alpha ignored
    Cutout,      // alpha tested against alpha_cutoff; still opaque, may render deferred
    Fade,        // alpha blended, lighting fades too (holograms, fading objects); forward only
    Transparent, // alpha blended, specular highlights stay (glass); forward only
};

struct Material {
    glm::vec4 albedo{1.0f}; // linear RGBA; multiplies albedo_texture
    TextureHandle albedo_texture;
    float metallic = 0.0f;
    float smoothness = 0.5f; // 1 - roughness
    TextureHandle normal_map;
    float normal_scale = 1.0f;
    TextureHandle occlusion_map;
    float occlusion_strength = 1.0f;
    glm::vec3 emission{0.0f}; // linear RGB, multiplies emission_map
    TextureHandle emission_map;
    RenderingMode mode = RenderingMode::Opaque;
    float alpha_cutoff = 0.5f;     // used by RenderingMode::Cutout
    bool supports_deferred = true; // false forces the forward path even for opaque surfaces
};

// The component: which shared Material the entity is drawn with.
struct MaterialRef {
    MaterialHandle material;
};

class MaterialTable {
public:
    MaterialHandle add(const Material& material);

    [[nodiscard]] bool contains(MaterialHandle handle) const noexcept {
        return handle.valid() && handle.id < materials_.size();
    }
    // The handle must come from this table (asserts).
    [[nodiscard]] const Material& get(MaterialHandle handle) const noexcept;
    [[nodiscard]] Material& get(MaterialHandle handle) noexcept;

    [[nodiscard]] std::size_t size() const noexcept { return materials_.size(); }
    // All materials, indexed by handle id.
    [[nodiscard]] std::span<const Material> materials() const noexcept { return materials_; }

private:
    std::vector<Material> materials_;
};

} // namespace engine::scene
