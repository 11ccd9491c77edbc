#include "engine/vulkan/pipelines.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <functional>
#include <utility>

#include "engine/geometry/mesh_data.hpp"

namespace engine::vulkan {

std::vector<std::uint32_t> load_spirv_file(const std::string& shader_dir, const std::string& name) {
    const std::string path = shader_dir + "/" + name + ".spv";
    std::ifstream file(path, std::ios::binary | std::ios::ate);
    if (!file) throw Error("shader: cannot open " + path + " (was the project built?)");
    const std::streamsize size = file.tellg();
    if (size <= 0 || size % 4 != 0)
        throw Error("shader: " + path + " is not SPIR-V (size " + std::to_string(size) + ")");
    std::vector<std::uint32_t> code(static_cast<std::size_t>(size) / 4);
    file.seekg(0);
    file.read(reinterpret_cast<char*>(code.data()), size);
    if (!file || code[0] != 0x07230203u) throw Error("shader: " + path + " is not SPIR-V (bad magic number)");
    return code;
}

const std::vector<std::uint32_t>& ShaderStore::code(const std::string& name) {
    if (auto found = code_.find(name); found != code_.end()) return found->second;
    return code_.emplace(name, load_spirv_file(dir_, name)).first->second;
}

void ShaderStore::replace(const std::map<std::string, std::vector<std::uint32_t>>& reloaded) {
    for (const auto& [name, code] : reloaded) code_[name] = code;
}

namespace {

VkShaderModule create_shader_module(VkDevice device, const std::vector<std::uint32_t>& code) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = code.size() * sizeof(std::uint32_t);
    info.pCode = code.data();
    VkShaderModule module = VK_NULL_HANDLE;
    VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
    return module;
}

// A map entry for each constant set, under its own id: the data is the whole values() array, so a
// constant's offset is its id's.
std::vector<VkSpecializationMapEntry> constant_entries(const SpecConstants& constants) {
    std::vector<VkSpecializationMapEntry> entries;
    for (std::uint32_t id = 0; id < kSpecConstantCount; ++id) {
        if (constants.set_mask() >> id & 1u) {
            entries.push_back({id, id * static_cast<std::uint32_t>(sizeof(std::uint32_t)), sizeof(std::uint32_t)});
        }
    }
    return entries;
}

VkSpecializationInfo specialization_of(const SpecConstants& constants,
                                       const std::vector<VkSpecializationMapEntry>& entries) {
    VkSpecializationInfo specialization{};
    specialization.mapEntryCount = static_cast<std::uint32_t>(entries.size());
    specialization.pMapEntries = entries.data();
    specialization.dataSize = sizeof(constants.values());
    specialization.pData = constants.values().data();
    return specialization;
}

VkPipeline create_compute_pipeline(VkDevice device, ShaderStore& shaders, const PipelineDesc& desc) {
    const VkShaderModule module = create_shader_module(device, shaders.code(desc.compute_shader));
    const std::vector<VkSpecializationMapEntry> entries = constant_entries(desc.constants);
    const VkSpecializationInfo specialization = specialization_of(desc.constants, entries);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    if (!entries.empty()) info.stage.pSpecializationInfo = &specialization;
    info.layout = desc.layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    const VkResult result = vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    vkDestroyShaderModule(device, module, nullptr);
    VK_CHECK(result);
    return pipeline;
}

// The input locations a SPIR-V module's entry reads (OpVariable in the Input storage class with a
// Location decoration; built-ins have none). The mesh layout offers only the attributes the
// vertex shader declares, so a shader that reads positions alone (the light volumes, the probe
// boxes) is not handed normals, UVs and tangents it would never consume.
std::vector<std::uint32_t> input_locations(const std::vector<std::uint32_t>& code) {
    constexpr std::uint32_t kOpDecorate = 71, kOpVariable = 59, kLocation = 30, kInput = 1;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> located; // (id, location)
    std::vector<std::uint32_t> inputs;
    for (std::size_t i = 5; i < code.size();) { // after the five-word header
        const std::uint32_t opcode = code[i] & 0xFFFFu, words = code[i] >> 16;
        if (words == 0 || i + words > code.size()) break; // malformed: the driver will say so
        if (opcode == kOpDecorate && words >= 4 && code[i + 2] == kLocation)
            located.emplace_back(code[i + 1], code[i + 3]);
        if (opcode == kOpVariable && words >= 4 && code[i + 3] == kInput) inputs.push_back(code[i + 2]);
        i += words;
    }
    std::vector<std::uint32_t> locations;
    for (const auto& [id, location] : located) {
        if (std::find(inputs.begin(), inputs.end(), id) != inputs.end()) locations.push_back(location);
    }
    return locations;
}

} // namespace

Pipeline::Pipeline(Context& context, ShaderStore& shaders, const PipelineDesc& desc)
    : device_(context.device), desc_(desc) {
    VkDevice device = device_;
    if (!desc.compute_shader.empty()) {
        pipeline_ = create_compute_pipeline(device, shaders, desc);
        context.name(VK_OBJECT_TYPE_PIPELINE, pipeline_, desc.compute_shader.c_str());
        tally_ = LiveTally(context.live.pipelines);
        return;
    }
    // Both stages' code first: a missing file throws before any Vulkan object exists.
    const std::vector<std::uint32_t>& vertex_code = shaders.code(desc.vertex_shader);
    const std::vector<std::uint32_t>* fragment_code =
        desc.fragment_shader.empty() ? nullptr : &shaders.code(desc.fragment_shader);
    const VkShaderModule vertex = create_shader_module(device, vertex_code);
    VkShaderModule fragment = VK_NULL_HANDLE;
    try {
        if (fragment_code) fragment = create_shader_module(device, *fragment_code);
    } catch (...) {
        vkDestroyShaderModule(device, vertex, nullptr);
        throw;
    }

    std::array<VkPipelineShaderStageCreateInfo, 2> stages{};
    stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = vertex;
    stages[0].pName = "main";
    stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = fragment;
    stages[1].pName = "main";
    const std::vector<VkSpecializationMapEntry> entries = constant_entries(desc.constants);
    const VkSpecializationInfo specialization = specialization_of(desc.constants, entries);
    if (!entries.empty()) stages[1].pSpecializationInfo = &specialization;

    // The one mesh vertex layout (geometry::Vertex): position, normal, uv, tangent.
    const VkVertexInputBindingDescription binding{0, sizeof(geometry::Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    const std::array<VkVertexInputAttributeDescription, 4> mesh_attributes = {{
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(geometry::Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(geometry::Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(geometry::Vertex, uv)},
        {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(geometry::Vertex, tangent)},
    }};
    std::vector<VkVertexInputAttributeDescription> attributes;
    const std::vector<std::uint32_t> read = input_locations(vertex_code);
    for (const VkVertexInputAttributeDescription& attribute : mesh_attributes) {
        if (std::find(read.begin(), read.end(), attribute.location) != read.end()) attributes.push_back(attribute);
    }
    VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    if (desc.mesh_vertices) {
        vertex_input.vertexBindingDescriptionCount = 1;
        vertex_input.pVertexBindingDescriptions = &binding;
        vertex_input.vertexAttributeDescriptionCount = static_cast<std::uint32_t>(attributes.size());
        vertex_input.pVertexAttributeDescriptions = attributes.data();
    }

    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;

    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;

    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.depthClampEnable = desc.depth_clamp ? VK_TRUE : VK_FALSE;
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = desc.cull;
    // Projection flips Y for Vulkan, which keeps counter-clockwise triangles front-facing.
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;

    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = desc.samples;

    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = desc.depth_test ? VK_TRUE : VK_FALSE;
    depth.depthWriteEnable = desc.depth_write ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = desc.depth_compare;
    depth.stencilTestEnable = desc.stencil_test ? VK_TRUE : VK_FALSE;
    depth.front = desc.stencil_front;
    depth.back = desc.stencil_back;

    if (!desc.attachment_blends.empty() && desc.attachment_blends.size() != desc.color_formats.size()) {
        throw Error("pipeline " + desc.vertex_shader + " + " + desc.fragment_shader + ": " +
                    std::to_string(desc.attachment_blends.size()) + " attachment blends for " +
                    std::to_string(desc.color_formats.size()) + " colour attachments");
    }
    const bool differ = std::any_of(desc.attachment_blends.begin(), desc.attachment_blends.end(),
                                    [&](const AttachmentBlend& a) { return !(a == desc.attachment_blends.front()); });
    if (differ && !context.independent_blend) {
        throw Error("pipeline " + desc.vertex_shader + " + " + desc.fragment_shader +
                    ": its attachments blend differently, and the device has no independentBlend");
    }
    std::vector<VkPipelineColorBlendAttachmentState> blends(desc.color_formats.size());
    for (std::size_t i = 0; i < blends.size(); ++i) {
        const AttachmentBlend a =
            desc.attachment_blends.empty()
                ? AttachmentBlend{desc.blend,          desc.src_color,       desc.dst_color,
                                  VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ZERO, desc.color_write_mask}
                : desc.attachment_blends[i];
        VkPipelineColorBlendAttachmentState& b = blends[i];
        b.blendEnable = a.blend ? VK_TRUE : VK_FALSE;
        b.srcColorBlendFactor = a.src_color;
        b.dstColorBlendFactor = a.dst_color;
        b.colorBlendOp = VK_BLEND_OP_ADD;
        b.srcAlphaBlendFactor = a.src_alpha;
        b.dstAlphaBlendFactor = a.dst_alpha;
        b.alphaBlendOp = VK_BLEND_OP_ADD;
        b.colorWriteMask = a.write_mask;
    }
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = static_cast<std::uint32_t>(blends.size());
    blend.pAttachments = blends.data();

    // Front face is dynamic (core in Vulkan 1.3) so mirrored objects flip it per draw.
    const std::array<VkDynamicState, 3> dynamic_states = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                                          VK_DYNAMIC_STATE_FRONT_FACE};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = static_cast<std::uint32_t>(dynamic_states.size());
    dynamic.pDynamicStates = dynamic_states.data();

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = static_cast<std::uint32_t>(desc.color_formats.size());
    rendering.pColorAttachmentFormats = desc.color_formats.data();
    rendering.depthAttachmentFormat = desc.depth_format;
    rendering.stencilAttachmentFormat = desc.stencil_format;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
    info.stageCount = fragment ? 2u : 1u;
    info.pStages = stages.data();
    info.pVertexInputState = &vertex_input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = desc.layout;
    const VkResult result = vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_);
    vkDestroyShaderModule(device, vertex, nullptr);
    if (fragment) vkDestroyShaderModule(device, fragment, nullptr);
    VK_CHECK(result);
    const std::string name = desc.vertex_shader + (desc.fragment_shader.empty() ? "" : " + " + desc.fragment_shader);
    context.name(VK_OBJECT_TYPE_PIPELINE, pipeline_, name.c_str());
    tally_ = LiveTally(context.live.pipelines);
}

Pipeline& Pipeline::operator=(Pipeline&& other) noexcept {
    if (this != &other) {
        reset();
        device_ = std::exchange(other.device_, VK_NULL_HANDLE);
        pipeline_ = std::exchange(other.pipeline_, VK_NULL_HANDLE);
        desc_ = std::move(other.desc_);
        tally_ = std::move(other.tally_);
    }
    return *this;
}

void Pipeline::reset() {
    if (device_ && pipeline_) vkDestroyPipeline(device_, pipeline_, nullptr);
    pipeline_ = VK_NULL_HANDLE;
    device_ = VK_NULL_HANDLE;
    tally_.release();
}

namespace {

bool same_stencil(const VkStencilOpState& a, const VkStencilOpState& b) {
    return a.failOp == b.failOp && a.passOp == b.passOp && a.depthFailOp == b.depthFailOp &&
           a.compareOp == b.compareOp && a.compareMask == b.compareMask && a.writeMask == b.writeMask &&
           a.reference == b.reference;
}

void mix(std::size_t& seed, std::size_t value) { seed ^= value + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2); }

void mix_stencil(std::size_t& seed, const VkStencilOpState& s) {
    for (const std::uint32_t v : {std::uint32_t(s.failOp), std::uint32_t(s.passOp), std::uint32_t(s.depthFailOp),
                                  std::uint32_t(s.compareOp), s.compareMask, s.writeMask, s.reference}) {
        mix(seed, v);
    }
}

} // namespace

bool same_pipeline(const PipelineDesc& a, const PipelineDesc& b) {
    return a.compute_shader == b.compute_shader && a.vertex_shader == b.vertex_shader &&
           a.fragment_shader == b.fragment_shader && a.layout == b.layout && a.color_formats == b.color_formats &&
           a.depth_format == b.depth_format && a.stencil_format == b.stencil_format &&
           a.mesh_vertices == b.mesh_vertices && a.cull == b.cull && a.depth_test == b.depth_test &&
           a.depth_write == b.depth_write && a.depth_compare == b.depth_compare && a.samples == b.samples &&
           a.blend == b.blend && a.src_color == b.src_color && a.dst_color == b.dst_color &&
           a.color_write_mask == b.color_write_mask && a.attachment_blends == b.attachment_blends &&
           a.depth_clamp == b.depth_clamp && a.stencil_test == b.stencil_test &&
           same_stencil(a.stencil_front, b.stencil_front) && same_stencil(a.stencil_back, b.stencil_back) &&
           a.constants == b.constants;
}

std::size_t hash_pipeline(const PipelineDesc& d) {
    std::size_t seed = std::hash<std::string>{}(d.vertex_shader);
    mix(seed, std::hash<std::string>{}(d.compute_shader));
    mix(seed, std::hash<std::string>{}(d.fragment_shader));
    mix(seed, std::hash<VkPipelineLayout>{}(d.layout));
    for (const VkFormat format : d.color_formats) mix(seed, std::size_t(format));
    for (const std::size_t v :
         {std::size_t(d.depth_format), std::size_t(d.stencil_format), std::size_t(d.mesh_vertices), std::size_t(d.cull),
          std::size_t(d.depth_test), std::size_t(d.depth_write), std::size_t(d.depth_compare), std::size_t(d.samples),
          std::size_t(d.blend), std::size_t(d.src_color), std::size_t(d.dst_color), std::size_t(d.color_write_mask),
          std::size_t(d.depth_clamp), std::size_t(d.stencil_test)}) {
        mix(seed, v);
    }
    for (const AttachmentBlend& a : d.attachment_blends) {
        for (const std::size_t v : {std::size_t(a.blend), std::size_t(a.src_color), std::size_t(a.dst_color),
                                    std::size_t(a.src_alpha), std::size_t(a.dst_alpha), std::size_t(a.write_mask)}) {
            mix(seed, v);
        }
    }
    mix_stencil(seed, d.stencil_front);
    mix_stencil(seed, d.stencil_back);
    mix(seed, std::size_t(d.constants.set_mask()));
    for (const std::uint32_t c : d.constants.values()) mix(seed, c);
    return seed;
}

Pipeline& PipelineCache::get(Context& context, ShaderStore& shaders, const PipelineDesc& desc) {
    if (const auto found = pipelines_.find(desc); found != pipelines_.end()) return *found->second;
    auto pipeline = std::make_unique<Pipeline>(context, shaders, desc);
    return *pipelines_.emplace(desc, std::move(pipeline)).first->second;
}

} // namespace engine::vulkan
