#include "engine/scene/material.hpp"

#include "engine/ecs/registry.hpp"

#include <gtest/gtest.h>

namespace engine::scene {
namespace {

TEST(Material, DefaultsAreAnOpaqueWhiteDeferredSurface) {
    const Material material;
    EXPECT_EQ(material.albedo, glm::vec4(1.0f));
    EXPECT_FALSE(material.albedo_texture.valid());
    EXPECT_FALSE(material.normal_map.valid());
    EXPECT_FALSE(material.occlusion_map.valid());
    EXPECT_FALSE(material.emission_map.valid());
    EXPECT_EQ(material.mode, RenderingMode::Opaque);
    EXPECT_FLOAT_EQ(material.alpha_cutoff, 0.5f);
    EXPECT_TRUE(material.supports_deferred);
    EXPECT_EQ(material.emission, glm::vec3(0.0f));
}

TEST(MaterialTable, HandlesAreDenseIdsInAddOrder) {
    MaterialTable table;
    Material glass;
    glass.mode = RenderingMode::Transparent;
    Material metal;
    metal.metallic = 1.0f;

    const MaterialHandle glass_handle = table.add(glass);
    const MaterialHandle metal_handle = table.add(metal);
    EXPECT_EQ(glass_handle.id, 0u);
    EXPECT_EQ(metal_handle.id, 1u);
    EXPECT_EQ(table.size(), 2u);
    EXPECT_EQ(table.get(glass_handle).mode, RenderingMode::Transparent);
    EXPECT_FLOAT_EQ(table.get(metal_handle).metallic, 1.0f);
    EXPECT_FLOAT_EQ(table.materials()[1].metallic, 1.0f);

    EXPECT_TRUE(table.contains(metal_handle));
    EXPECT_FALSE(table.contains(MaterialHandle{}));
    EXPECT_FALSE(table.contains(MaterialHandle{2}));
}

TEST(MaterialTable, EntitiesShareAMaterialThroughTheirRefs) {
    MaterialTable table;
    const MaterialHandle shared = table.add(Material{});
    ecs::Registry registry;
    const ecs::Entity a = registry.create();
    const ecs::Entity b = registry.create();
    registry.emplace<MaterialRef>(a, shared);
    registry.emplace<MaterialRef>(b, shared);

    table.get(shared).albedo = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f); // one edit, seen by both
    EXPECT_EQ(table.get(registry.get<MaterialRef>(a).material).albedo.g, 0.0f);
    EXPECT_EQ(registry.get<MaterialRef>(a).material, registry.get<MaterialRef>(b).material);
}

} // namespace
} // namespace engine::scene
