#include <algorithm>
#include <string>

#include "engine/core/assert.hpp"
#include "engine/vulkan/backend_impl.hpp"

namespace engine::vulkan {

DrawRecorder::DrawRecorder(Backend::Impl& backend, VkCommandBuffer cmd, FrameRecording& frame,
                           const render::FramePlan& plan)
    : backend_(backend), cmd_(cmd), frame_(frame), plan_(plan) {
    // Every pipeline takes its front face from dynamic state: set it once, then only when a
    // mirrored object changes it.
    vkCmdSetFrontFace(cmd_, VK_FRONT_FACE_COUNTER_CLOCKWISE);
}

void DrawRecorder::begin_pass(VkPipelineLayout layout, VkPipelineBindPoint point,
                              const std::array<VkDescriptorSet, kMaxPassSets>& sets, bool scene_set,
                              bool shadows_at_set2) {
    layout_ = layout;
    point_ = point;
    pass_sets_ = sets;
    scene_set_ = scene_set;
    shadows_at_set2_ = shadows_at_set2 && sets[kShadowSet] != VK_NULL_HANDLE;
    // Every pass's layout has the scene's set 0 and push constant range (or a set 0 of its own):
    // binding set 0 keeps the sets after it.
    if (scene_set_) bind_scene_set();
    for (std::uint32_t s = scene_set_ ? 1 : 0; s < kMaxPassSets; ++s) {
        if (sets[s] != VK_NULL_HANDLE) vkCmdBindDescriptorSets(cmd_, point_, layout_, s, 1, &sets[s], 0, nullptr);
    }
    set1_ = sets[1];
}

void DrawRecorder::bind_pipeline(VkPipeline pipeline) {
    if (pipeline == pipeline_) return;
    vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    pipeline_ = pipeline;
    ++frame_.counters.pipeline_binds;
}

void DrawRecorder::forget_bindings() {
    pipeline_ = VK_NULL_HANDLE;
    set1_ = VK_NULL_HANDLE;
    mesh_ = render::kNoMesh;
}

void DrawRecorder::bind_scene_set() {
    // Its one dynamic offset picks the view's constants.
    const auto offset = static_cast<std::uint32_t>(view_ * backend_.view_stride);
    vkCmdBindDescriptorSets(cmd_, point_, layout_, 0, 1, &frame_.slot.scene_set, 1, &offset);
}

void DrawRecorder::bind_pass_sets() {
    if (pass_sets_[1] == VK_NULL_HANDLE || set1_ == pass_sets_[1]) return;
    // The sets after set 1 as well: bound through the scene layout since (bind_material_textures).
    vkCmdBindDescriptorSets(cmd_, point_, layout_, 1, shadows_at_set2_ ? 2 : 1, &pass_sets_[1], 0, nullptr);
    set1_ = pass_sets_[1];
}

void DrawRecorder::bind_view(std::uint32_t view) {
    if (view == view_) return;
    ENGINE_ASSERT(view < plan_.views.size(), "validate_plan checks every pass's view");
    view_ = view;
    if (!scene_set_) throw Error("backend: a pass that binds its own set 0 names view " + std::to_string(view));
    bind_scene_set();
}

void DrawRecorder::bind_material_textures(std::uint32_t material) {
    ENGINE_ASSERT(material < plan_.materials.size(), "validate_plan checks every draw's material");
    const render::MaterialGpu& m = plan_.materials[material];
    const VkDescriptorSet set = backend_.gpu_scene->material_textures(m);
    if (set == set1_) return;
    if (pass_sets_[1] == VK_NULL_HANDLE) {
        vkCmdBindDescriptorSets(cmd_, point_, layout_, 1, 1, &set, 0, nullptr);
    } else {
        // The scene layout's set 1 is the material textures; a pass whose own set 1 is something
        // else (the LDR decode before the forward draws) binds them through it, compatible for sets
        // 0 and 1. That disturbs the pass's set 2 (bound through a layout whose set 1 differs), so
        // the shadows, the scene layout's set 2 too, are bound again with them.
        const std::array<VkDescriptorSet, 2> sets = {set, pass_sets_[kShadowSet]};
        vkCmdBindDescriptorSets(cmd_, point_, backend_.scene_layout, 1, shadows_at_set2_ ? 2 : 1, sets.data(), 0,
                                nullptr);
    }
    set1_ = set;
}

// The plan's indices were checked once for the frame (render::validate_plan, before upload): the
// asserts here restate what that guarantees.
void DrawRecorder::draw(const render::PassPlan& pass, const render::DrawCommand& draw) {
    // Full-screen passes (final, skybox, post, the sky's reflection) read no object; directional
    // lights are full-screen triangles that do.
    ENGINE_ASSERT((draw.mesh == render::kFullscreenTriangle && pass.id != render::PassId::Lights) ||
                      std::size_t(draw.first_instance) + draw.instance_count <= plan_.instances.size(),
                  "validate_plan checks every draw's instances");
    if (draw.mirrored != clockwise_) {
        vkCmdSetFrontFace(cmd_, draw.mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
        clockwise_ = draw.mirrored;
    }
    if (draw.light != render::kNoLight) {
        ENGINE_ASSERT(draw.light < plan_.lights.size(), "validate_plan checks every draw's light");
        vkCmdPushConstants(cmd_, layout_, kDrawPushConstants.stageFlags, 0, sizeof(std::uint32_t), &draw.light);
    }

    if (draw.mesh == render::kFullscreenTriangle) {
        vkCmdDraw(cmd_, 3, draw.instance_count, 0, draw.first_instance);
        frame_.counters.add_draw(1, 3, draw.instance_count);
        return;
    }
    if (draw.mesh == render::kDynamicBatch) {
        ENGINE_ASSERT(std::size_t(draw.first_index) + draw.index_count <= plan_.batched_indices.size(),
                      "validate_plan checks every dynamic batch's indices");
        if (mesh_ != render::kDynamicBatch) {
            const VkDeviceSize offset = 0;
            const VkBuffer vertex_buffer = frame_.slot.batch_vertices.handle();
            vkCmdBindVertexBuffers(cmd_, 0, 1, &vertex_buffer, &offset);
            vkCmdBindIndexBuffer(cmd_, frame_.slot.batch_indices.handle(), 0, VK_INDEX_TYPE_UINT32);
            mesh_ = render::kDynamicBatch;
        }
        vkCmdDrawIndexed(cmd_, draw.index_count, draw.instance_count, draw.first_index,
                         static_cast<std::int32_t>(draw.vertex_offset), draw.first_instance);
        // The batch's vertices are the ones its indices reach (they count from vertex_offset).
        std::uint32_t vertex_count = 0;
        for (std::uint32_t i = 0; i < draw.index_count; ++i) {
            vertex_count = std::max(vertex_count, plan_.batched_indices[draw.first_index + i] + 1);
        }
        frame_.counters.add_draw(draw.index_count / 3, vertex_count, draw.instance_count);
        return;
    }

    const GpuMesh* mesh = &backend_.gpu_scene->mesh(draw.mesh);
    if (draw.mesh != mesh_) {
        const VkDeviceSize offset = 0;
        const VkBuffer vertex_buffer = mesh->vertices.handle();
        vkCmdBindVertexBuffers(cmd_, 0, 1, &vertex_buffer, &offset);
        vkCmdBindIndexBuffer(cmd_, mesh->indices.handle(), 0, VK_INDEX_TYPE_UINT32);
        mesh_ = draw.mesh;
    }
    vkCmdDrawIndexed(cmd_, mesh->index_count, draw.instance_count, 0, 0, draw.first_instance);
    frame_.counters.add_draw(mesh->index_count / 3, mesh->vertex_count, draw.instance_count);
}

void DrawRecorder::draw_fullscreen(std::uint32_t first_instance) {
    vkCmdDraw(cmd_, 3, 1, 0, first_instance);
    frame_.counters.add_draw(1, 3, 1);
}

} // namespace engine::vulkan
