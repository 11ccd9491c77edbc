// The smallest program another project would write with the installed engine: a world of one cube
// on a floor under a directional light, planned by the CPU frontend and rendered headless by the
// Vulkan backend (validation on). It exits 0 only when the frame has no validation errors and the
// image is not blank. Usage: consumer OUT.png
#include <cstdio>
#include <set>

#include <glm/gtc/quaternion.hpp>

#include "engine/assets/image_io.hpp"
#include "engine/core/data_paths.hpp"
#include "engine/core/error.hpp"
#include "engine/ecs/registry.hpp"
#include "engine/geometry/primitives.hpp"
#include "engine/render/frame_planner.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/transform.hpp"
#include "engine/scene/transform_system.hpp"
#include "engine/vulkan/backend.hpp"

namespace {

using namespace engine;

ecs::Entity add_object(ecs::Registry& registry, const geometry::MeshLibrary& meshes, scene::MeshHandle mesh,
                       scene::MaterialHandle material, glm::vec3 position) {
    const ecs::Entity entity = registry.create();
    registry.emplace<scene::Transform>(entity, scene::Transform{position});
    const geometry::MeshData& data = meshes.get(mesh);
    registry.emplace<scene::MeshRef>(entity, scene::MeshRef{mesh, {data.bounds_min, data.bounds_max}});
    registry.emplace<scene::MaterialRef>(entity, scene::MaterialRef{material});
    return entity;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: consumer OUT.png\n");
        return 2;
    }
    try {
        ecs::Registry registry;
        scene::MaterialTable materials;
        geometry::MeshLibrary meshes;
        const scene::MeshHandle cube{meshes.add(geometry::make_cube(1.0f))};
        const scene::MeshHandle floor{meshes.add(geometry::make_plane(6.0f))};
        scene::Material red;
        red.albedo = glm::vec4(0.8f, 0.1f, 0.1f, 1.0f);
        add_object(registry, meshes, cube, materials.add(red), glm::vec3(0.0f, 0.5f, 0.0f));
        add_object(registry, meshes, floor, materials.add(scene::Material{}), glm::vec3(0.0f));

        const ecs::Entity sun = registry.create();
        registry.emplace<scene::Transform>(
            sun, scene::Transform{glm::vec3(0.0f), glm::angleAxis(glm::radians(-50.0f), glm::vec3(1, 0, 0))});
        registry.emplace<scene::Light>(sun, scene::Light{.type = scene::LightType::Directional});

        const ecs::Entity camera = registry.create();
        registry.emplace<scene::Transform>(
            camera,
            scene::Transform{glm::vec3(0.0f, 2.0f, 5.0f), glm::angleAxis(glm::radians(-20.0f), glm::vec3(1, 0, 0))});
        registry.emplace<scene::Camera>(camera, scene::Camera{});
        scene::update_world_transforms(registry);

        vulkan::BackendOptions options;
        options.validation = true;
        options.width = 160;
        options.height = 90;
        vulkan::Backend backend(options);
        backend.upload_meshes(meshes);

        const render::QualitySettings quality(backend.device_caps());
        render::PlanRequest request;
        request.camera = camera;
        request.aspect = 160.0f / 90.0f;
        request.view = render::resolve_view_settings(quality, registry.get<scene::Camera>(camera));
        render::FramePlan plan;
        render::FramePlanner planner;
        planner.plan(registry, materials, meshes, request, plan);
        backend.render(plan, {.capture = true});
        backend.wait_idle();

        const assets::RgbaImage& image = backend.captured();
        assets::write_png(argv[1], image);
        std::set<std::uint32_t> colours;
        for (std::size_t p = 0; p + 3 < image.pixels.size(); p += 4) {
            colours.insert(image.pixels[p] | image.pixels[p + 1] << 8 | image.pixels[p + 2] << 16);
        }
        std::printf("consumer: deferred_engine %s, %s, %zu draw calls, %zu colours, %u validation errors\n",
                    std::string(version()).c_str(), std::string(render::path_name(plan.path)).c_str(),
                    plan.draw_call_count(), colours.size(), backend.validation_errors());
        if (backend.validation_errors() > 0) return 1;
        if (image.width != 160 || colours.size() < 20) {
            std::fprintf(stderr, "consumer: the image looks blank (%zu colours)\n", colours.size());
            return 1;
        }
        return 0;
    } catch (const Error& error) {
        std::fprintf(stderr, "consumer: %s\n", error.what());
        return 2;
    }
}
