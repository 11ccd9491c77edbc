// The output pipelines: full-screen passes from a sampled image (the pass's set 0) into the 8-bit
// output, no depth: the HDR resolve, FXAA, the frame debugger's shown map and shown cube map. And
// the features' own pipelines (feature_pipeline), kept by family, key and layout.
#include "engine/vulkan/backend_impl.hpp"

namespace engine::vulkan {

PipelineDesc Backend::Impl::output_pass_desc(const char* fragment_shader, VkPipelineLayout layout) const {
    PipelineDesc desc;
    desc.vertex_shader = "fullscreen.vert";
    desc.fragment_shader = fragment_shader;
    desc.layout = layout;
    desc.color_formats = {kOutputFormat};
    desc.mesh_vertices = false;
    desc.cull = VK_CULL_MODE_NONE;
    desc.depth_test = false;
    desc.depth_write = false;
    return desc;
}

VkPipeline Backend::Impl::feature_pipeline(std::string_view family, std::uint64_t key, VkPipelineLayout layout,
                                           const std::function<void(PipelineDesc&)>& describe) {
    std::tuple<std::string, std::uint64_t, VkPipelineLayout> name{family, key, layout};
    const auto found = feature_pipelines.find(name);
    if (found != feature_pipelines.end()) return found->second->handle();
    PipelineDesc desc;
    desc.layout = layout;
    describe(desc);
    desc.layout = layout; // the pass's, whatever `describe` did
    Pipeline& pipeline = pipelines.get(*context, shaders, desc);
    feature_pipelines.emplace(std::move(name), &pipeline);
    return pipeline.handle();
}

VkPipeline Backend::Impl::output_pipeline(const char* fragment_shader, VkPipelineLayout layout) {
    const std::pair key{std::string(fragment_shader), layout};
    if (auto found = output_pipelines.find(key); found != output_pipelines.end()) return found->second->handle();
    Pipeline& pipeline = pipelines.get(*context, shaders, output_pass_desc(fragment_shader, layout));
    output_pipelines.emplace(key, &pipeline);
    return pipeline.handle();
}

VkPipeline Backend::Impl::shown_cube_pipeline(std::uint32_t slot, std::uint32_t mip, VkPipelineLayout layout) {
    const std::pair key{slot << 8 | mip, layout};
    if (auto found = shown_cubes.find(key); found != shown_cubes.end()) return found->second->handle();
    PipelineDesc desc = output_pass_desc("show_cube.frag", layout);
    desc.fragment_constants = {slot, mip};
    Pipeline& pipeline = pipelines.get(*context, shaders, desc);
    shown_cubes.emplace(key, &pipeline);
    return pipeline.handle();
}

} // namespace engine::vulkan
