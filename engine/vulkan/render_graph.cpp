#include "engine/vulkan/render_graph.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace engine::vulkan {
namespace {

constexpr VkAccessFlags2 kWriteAccess = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                                        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                                        VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_WRITE_BIT |
                                        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

[[noreturn]] void graph_error(const std::string& message) { throw Error("render graph", message); }

VkImageAspectFlags aspect_of(VkFormat format) {
    if (!is_depth(format)) return VK_IMAGE_ASPECT_COLOR_BIT;
    return has_stencil(format) ? VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT : VK_IMAGE_ASPECT_DEPTH_BIT;
}

} // namespace

void RenderGraph::begin_frame(VkExtent2D output) {
    output_ = output;
    resources_.clear();
    passes_.clear();
    compiled_.clear();
    culled_.clear();
    pass_sets_.clear();
    pass_set_layouts_.clear();
    final_barriers_.clear();
    for (PooledImage& pooled : pool_) pooled.taken = false;
}

ResourceId RenderGraph::create(const ResourceDesc& desc) {
    if (desc.format == VK_FORMAT_UNDEFINED) graph_error("resource '" + desc.name + "' has no format");
    if (desc.shape == ImageShape::Cube && desc.layers != 6) {
        graph_error("cube resource '" + desc.name + "' has " + std::to_string(desc.layers) + " layers, not 6");
    }
    if (desc.layers == 0) graph_error("resource '" + desc.name + "' has no layers");
    Resource resource;
    resource.desc = desc;
    resources_.push_back(std::move(resource));
    return static_cast<ResourceId>(resources_.size() - 1);
}

ResourceId RenderGraph::import(const std::string& name, VkImage image, VkFormat format, VkExtent2D extent,
                               ImportedState arrives, ImportedState leaves, std::uint32_t layers) {
    Resource resource;
    resource.desc.name = name;
    resource.desc.format = format;
    resource.desc.extent = extent;
    resource.desc.layers = layers;
    resource.imported = true;
    resource.imported_image = image;
    resource.imported_extent = extent;
    resource.arrives = arrives;
    resource.leaves = leaves;
    resources_.push_back(std::move(resource));
    return static_cast<ResourceId>(resources_.size() - 1);
}

void RenderGraph::add_pass(PassDesc desc, RecordPass record) {
    for (const Access& access : desc.accesses) {
        // A binding may stand for an image the frame does not have (a dummy) or the graph does not track.
        if (access.resource == kNoResource && access.set != kNoSet) continue;
        if (access.resource >= resources_.size() ||
            (access.resolve != kNoResource && access.resolve >= resources_.size())) {
            graph_error("pass '" + desc.name + "' names a resource the graph does not hold");
        }
    }
    passes_.push_back(Pass{std::move(desc), std::move(record)});
}

std::uint32_t RenderGraph::layer_count(const Resource& resource) const { return resource.desc.layers; }

VkExtent2D RenderGraph::extent_of(const Resource& resource) const {
    if (resource.imported) return resource.imported_extent;
    if (resource.desc.extent.width != 0 && resource.desc.extent.height != 0) return resource.desc.extent;
    const auto scaled = [&](std::uint32_t size) {
        return std::max(1u, static_cast<std::uint32_t>(std::lround(size * resource.desc.scale)));
    };
    return {scaled(output_.width), scaled(output_.height)};
}

namespace {

// The layers an access touches, checked against the resource.
std::pair<std::uint32_t, std::uint32_t> layer_range(const Access& access, std::uint32_t layers, const std::string& pass,
                                                    const std::string& resource) {
    const std::uint32_t count =
        access.layer_count == kAllLayers ? layers - std::min(layers, access.first_layer) : access.layer_count;
    if (count == 0 || access.first_layer + count > layers) {
        graph_error("pass '" + pass + "' uses layers " + std::to_string(access.first_layer) + ".." +
                    std::to_string(access.first_layer + count) + " of '" + resource + "', which has " +
                    std::to_string(layers));
    }
    return {access.first_layer, count};
}

} // namespace

// The pass's accesses per (resource, layer), merged: a pass that tests against a depth image and
// samples it uses it once, in one layout.
std::vector<RenderGraph::LayerUse> RenderGraph::layer_uses(const PassDesc& pass,
                                                           const std::vector<ResourceDesc>& descs) {
    std::vector<LayerUse> uses;
    const auto add = [&](ResourceId id, const Access& access) {
        const ResourceDesc& desc = descs[id];
        const UseState state = use_state(access, desc.format);
        const auto [first, count] = layer_range(access, desc.layers, pass.name, desc.name);
        for (std::uint32_t layer = first; layer < first + count; ++layer) {
            auto found = std::find_if(uses.begin(), uses.end(),
                                      [&](const LayerUse& u) { return u.resource == id && u.layer == layer; });
            if (found == uses.end()) {
                uses.push_back({id, layer, state});
                continue;
            }
            if (found->state.layout != state.layout) {
                graph_error("pass '" + pass.name + "' uses '" + desc.name + "' in two layouts at once");
            }
            found->state.stages |= state.stages;
            found->state.access |= state.access;
            found->state.writes = found->state.writes || state.writes;
            found->state.reads_contents = found->state.reads_contents || state.reads_contents;
        }
    };
    for (const Access& access : pass.accesses) {
        if (access.resource == kNoResource) continue; // a dummy or external binding: nothing to order
        add(access.resource, access);
        if (access.resolve != kNoResource) {
            Access resolve;
            resolve.resource = access.resolve;
            resolve.use = Use::ResolveTarget;
            add(access.resolve, resolve);
        }
    }
    return uses;
}

std::vector<std::vector<RenderGraph::LayerUse>> RenderGraph::pass_uses() const {
    std::vector<ResourceDesc> descs;
    descs.reserve(resources_.size());
    for (const Resource& r : resources_) descs.push_back(r.desc);
    std::vector<std::vector<LayerUse>> uses(passes_.size());
    for (std::size_t p = 0; p < passes_.size(); ++p) uses[p] = layer_uses(passes_[p].desc, descs);
    return uses;
}

std::vector<std::uint32_t> RenderGraph::order_passes(const std::vector<std::vector<LayerUse>>& uses) const {
    // Edges between passes from each resource's uses in declaration order: a read depends on the
    // last write declared before it (or, with none, on the first write declared after it: a
    // frame resource must be written before it is read), a write on the write and the reads before it.
    const std::size_t n = passes_.size();
    std::vector<std::vector<bool>> after(n, std::vector<bool>(n, false)); // after[a][b]: b runs after a
    for (ResourceId id = 0; id < resources_.size(); ++id) {
        const bool frame_resource = !resources_[id].imported && !resources_[id].desc.persistent;
        std::optional<std::uint32_t> last_writer;
        std::vector<std::uint32_t> readers;
        for (std::uint32_t p = 0; p < n; ++p) {
            bool reads = false, writes = false;
            for (const LayerUse& u : uses[p]) {
                if (u.resource != id) continue;
                reads = reads || u.state.reads_contents || !u.state.writes;
                writes = writes || u.state.writes;
            }
            if (!reads && !writes) continue;
            if (reads && !last_writer && frame_resource) {
                for (std::uint32_t w = p + 1; w < n; ++w) {
                    const bool w_writes = std::any_of(uses[w].begin(), uses[w].end(), [&](const LayerUse& u) {
                        return u.resource == id && u.state.writes;
                    });
                    if (w_writes) {
                        after[w][p] = true; // a forward reference: not a reader before that write
                        break;
                    }
                }
                if (!writes) continue;
            }
            if (last_writer) after[*last_writer][p] = true;
            if (writes) {
                for (const std::uint32_t reader : readers) after[reader][p] = true;
                readers.clear();
                last_writer = p;
            } else {
                readers.push_back(p);
            }
        }
    }
    // Kahn's algorithm, the earliest declared ready pass first: declaration order wherever the
    // dependencies allow it.
    std::vector<std::uint32_t> waiting(n, 0);
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = 0; b < n; ++b) waiting[b] += (after[a][b] && a != b) ? 1 : 0;
    }
    std::vector<std::uint32_t> order;
    std::vector<bool> done(n, false);
    while (order.size() < n) {
        std::optional<std::uint32_t> next;
        for (std::uint32_t p = 0; p < n; ++p) {
            if (!done[p] && waiting[p] == 0) {
                next = p;
                break;
            }
        }
        if (!next) graph_error("the passes' reads and writes form a cycle");
        done[*next] = true;
        order.push_back(*next);
        for (std::uint32_t b = 0; b < n; ++b) {
            if (after[*next][b] && b != *next) --waiting[b];
        }
    }
    return order;
}

RenderGraph::LayerState RenderGraph::first_state(const Resource& resource, std::uint32_t layer) const {
    LayerState state;
    state.known = true;
    if (resource.imported) {
        state.layout = resource.arrives.layout;
        state.write_stages = resource.arrives.stages;
        state.write_access = resource.arrives.access;
        state.written = true;
        return state;
    }
    if (resource.desc.persistent) {
        for (const auto& [name, layers] : persistent_states_) {
            if (name == resource.desc.name && layer < layers.size()) return layers[layer];
        }
    }
    // Nothing this frame yet: the previous frame (or another resource sharing the image) may still
    // be using it, so the first barrier waits for everything before it.
    state.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    state.write_stages = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    state.write_access = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    state.written = false;
    return state;
}

bool RenderGraph::holds(const std::string& name, std::uint32_t layer) const {
    for (const auto& [held, layers] : persistent_states_) {
        if (held == name) return layer < layers.size() && layers[layer].written;
    }
    return false;
}

void RenderGraph::add_barriers(const PassDesc& pass, const std::vector<LayerUse>& uses,
                               std::vector<std::vector<LayerState>>& states, std::vector<ImageBarrier>& out) const {
    for (const LayerUse& use : uses) {
        const Resource& resource = resources_[use.resource];
        LayerState& state = states[use.resource][use.layer];
        if (!state.known) state = first_state(resource, use.layer);
        const UseState& u = use.state;
        if (u.reads_contents && !state.written) {
            graph_error("pass '" + pass.name + "' reads '" + resource.desc.name +
                        "' before any pass wrote it this frame");
        }
        const bool first_touch = !state.written && state.layout == VK_IMAGE_LAYOUT_UNDEFINED;
        bool needed = false;
        if (state.layout != u.layout || first_touch) {
            needed = true; // a layout transition (or the first use of a dropped image)
        } else if (u.writes) {
            needed = state.write_stages != 0 || state.read_stages != 0; // write after write or read
        } else {
            // A read: the last write must be visible to this stage and access.
            needed = state.write_stages != 0 &&
                     ((u.stages & ~state.visible_stages) != 0 || (u.access & ~state.visible_access) != 0);
        }
        if (needed) {
            ImageBarrier barrier;
            barrier.resource = use.resource;
            barrier.first_layer = use.layer;
            barrier.layer_count = 1;
            // Contents nobody reads are dropped: the old layout may be left undefined.
            barrier.old_layout = u.reads_contents ? state.layout : VK_IMAGE_LAYOUT_UNDEFINED;
            barrier.new_layout = u.layout;
            barrier.src_stages = state.write_stages | state.read_stages;
            // Only writes need making available; the first barrier of a frame covers whatever the
            // image was used for before.
            barrier.src_access = first_touch ? state.write_access : (state.write_access & kWriteAccess);
            barrier.dst_stages = u.stages;
            barrier.dst_access = u.access;
            if (barrier.src_stages == 0) barrier.src_stages = VK_PIPELINE_STAGE_2_NONE;
            // Merge with the barrier of the layer before, when it is the same one.
            if (!out.empty()) {
                ImageBarrier& last = out.back();
                ImageBarrier extended = last;
                extended.layer_count = barrier.layer_count;
                extended.first_layer = barrier.first_layer;
                if (extended == barrier && last.first_layer + last.layer_count == barrier.first_layer) {
                    ++last.layer_count;
                    needed = false;
                }
            }
            if (needed) out.push_back(barrier);
            if (state.layout != u.layout || u.writes || first_touch) {
                state.visible_stages = u.stages;
                state.visible_access = u.access;
            } else {
                state.visible_stages |= u.stages;
                state.visible_access |= u.access;
            }
        }
        state.layout = u.layout;
        if (u.writes) {
            state.write_stages = u.stages;
            state.write_access = u.access & kWriteAccess;
            state.read_stages = VK_PIPELINE_STAGE_2_NONE;
            state.visible_stages = VK_PIPELINE_STAGE_2_NONE;
            state.visible_access = VK_ACCESS_2_NONE;
            state.written = true;
        } else {
            state.read_stages |= u.stages;
        }
    }
}

void RenderGraph::compile() {
    compiled_.clear();
    pass_sets_.clear();
    pass_set_layouts_.clear();
    final_barriers_.clear();
    const std::vector<std::vector<LayerUse>> uses = pass_uses();
    const std::vector<std::uint32_t> order = cull(order_passes(uses), uses);
    std::vector<std::vector<LayerState>> states(resources_.size());
    for (ResourceId id = 0; id < resources_.size(); ++id) states[id].resize(layer_count(resources_[id]));
    first_use_.assign(resources_.size(), UINT32_MAX);
    for (std::uint32_t position = 0; position < order.size(); ++position) {
        CompiledPass compiled;
        compiled.pass = order[position];
        add_barriers(passes_[compiled.pass].desc, uses[compiled.pass], states, compiled.barriers);
        compiled.sets = set_layouts(passes_[compiled.pass].desc);
        for (const Access& access : passes_[compiled.pass].desc.accesses) {
            for (const ResourceId id : {access.resource, access.resolve}) {
                if (id == kNoResource) continue;
                first_use_[id] = std::min(first_use_[id], position);
            }
        }
        compiled_.push_back(std::move(compiled));
    }
    // Imported images leave as they must; persistent ones remember where they stand.
    for (ResourceId id = 0; id < resources_.size(); ++id) {
        const Resource& resource = resources_[id];
        if (resource.imported) {
            for (std::uint32_t layer = 0; layer < states[id].size(); ++layer) {
                LayerState state = states[id][layer];
                if (!state.known) state = first_state(resource, layer);
                if (state.layout == resource.leaves.layout) continue;
                ImageBarrier barrier;
                barrier.resource = id;
                barrier.first_layer = layer;
                barrier.old_layout = state.layout;
                barrier.new_layout = resource.leaves.layout;
                barrier.src_stages = state.write_stages | state.read_stages;
                barrier.src_access = state.write_access & kWriteAccess;
                barrier.dst_stages = resource.leaves.stages;
                barrier.dst_access = resource.leaves.access;
                final_barriers_.push_back(barrier);
            }
        } else if (resource.desc.persistent) {
            auto found = std::find_if(persistent_states_.begin(), persistent_states_.end(),
                                      [&](const auto& entry) { return entry.first == resource.desc.name; });
            std::vector<LayerState> end = states[id];
            for (std::uint32_t layer = 0; layer < end.size(); ++layer) {
                if (!end[layer].known) end[layer] = first_state(resource, layer);
            }
            if (found == persistent_states_.end()) {
                persistent_states_.emplace_back(resource.desc.name, std::move(end));
            } else {
                found->second = std::move(end);
            }
        }
    }
}

ImageDesc RenderGraph::image_desc(const Resource& resource) const {
    ImageDesc desc;
    desc.format = resource.desc.format;
    desc.extent = extent_of(resource);
    desc.aspect = aspect_of(desc.format);
    desc.samples = resource.desc.samples;
    desc.layers = resource.desc.layers;
    desc.cube = resource.desc.shape == ImageShape::Cube;
    desc.array = resource.desc.shape == ImageShape::Array2D;
    desc.usage = resource.usage;
    return desc;
}

void RenderGraph::realize(Context& context, RetireQueue& retired) {
    // Pool images made for another output size are of no more use.
    for (std::size_t i = 0; i < pool_.size();) {
        PooledImage& pooled = pool_[i];
        if (pooled.output_relative &&
            (pooled.made_for.width != output_.width || pooled.made_for.height != output_.height)) {
            retired.retire(std::move(pooled.image));
            pool_.erase(pool_.begin() + static_cast<std::ptrdiff_t>(i));
        } else {
            ++i;
        }
    }
    // Resources in order of first use, so a freed image goes to the next resource that fits.
    std::vector<ResourceId> by_first_use;
    for (ResourceId id = 0; id < resources_.size(); ++id) {
        if (!resources_[id].imported && first_use_[id] != UINT32_MAX) by_first_use.push_back(id);
    }
    std::stable_sort(by_first_use.begin(), by_first_use.end(),
                     [&](ResourceId a, ResourceId b) { return first_use_[a] < first_use_[b]; });
    for (const ResourceId id : by_first_use) {
        Resource& resource = resources_[id];
        // Usage covers every use an image of this kind gets in any frame, so switching paths or
        // views reuses it instead of making it again.
        const VkFormat format = resource.desc.format;
        if (resource.desc.samples != VK_SAMPLE_COUNT_1_BIT) {
            resource.usage =
                is_depth(format) ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
        } else if (is_depth(format)) {
            // Transfers too: the frame debugger reads depth maps back.
            resource.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
            if (context.format_supports(format, VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT)) {
                resource.usage |= VK_IMAGE_USAGE_SAMPLED_BIT;
            }
        } else {
            resource.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                             VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
            // Compute shaders store into the formats that allow it (the tiled lighting's light buffer).
            if (context.format_supports(format, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT)) {
                resource.usage |= VK_IMAGE_USAGE_STORAGE_BIT;
            }
        }
        ImageDesc desc = image_desc(resource);
        if (is_depth(format) && (desc.usage & VK_IMAGE_USAGE_SAMPLED_BIT))
            desc.sampled_aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
        const bool persistent = resource.desc.persistent;
        std::size_t chosen = SIZE_MAX;
        for (std::size_t i = 0; i < pool_.size(); ++i) {
            PooledImage& pooled = pool_[i];
            if (!same_image(pooled.image.desc(), desc)) continue;
            if (persistent ? pooled.persistent_name != resource.desc.name : !pooled.persistent_name.empty()) continue;
            if (pooled.taken) continue; // one resource an image a frame (see the header)
            chosen = i;
            break;
        }
        if (chosen == SIZE_MAX) {
            if (persistent) {
                // Its description changed (a new size): the old contents are gone.
                for (std::size_t i = 0; i < pool_.size(); ++i) {
                    if (pool_[i].persistent_name == resource.desc.name) {
                        retired.retire(std::move(pool_[i].image));
                        pool_.erase(pool_.begin() + static_cast<std::ptrdiff_t>(i));
                        break;
                    }
                }
                std::erase_if(persistent_states_, [&](const auto& entry) { return entry.first == resource.desc.name; });
            }
            PooledImage pooled;
            pooled.image = Image(context, desc);
            pooled.persistent_name = persistent ? resource.desc.name : std::string();
            pooled.output_relative = resource.desc.extent.width == 0 || resource.desc.extent.height == 0;
            pooled.made_for = output_;
            pool_.push_back(std::move(pooled));
            chosen = pool_.size() - 1;
        }
        PooledImage& pooled = pool_[chosen];
        pooled.taken = true;
        resource.pooled = chosen;
        if (pooled.named_as != resource.desc.name) {
            context.name(VK_OBJECT_TYPE_IMAGE, pooled.image.handle(), resource.desc.name.c_str());
            pooled.named_as = resource.desc.name;
        }
    }
}

const Image& RenderGraph::image(ResourceId id) const {
    const Resource& resource = resources_.at(id);
    if (resource.imported || resource.pooled >= pool_.size()) {
        graph_error("resource '" + resource.desc.name + "' has no image of the graph's (imported, or not used)");
    }
    return pool_[resource.pooled].image;
}

VkImage RenderGraph::handle(ResourceId id) const {
    const Resource& resource = resources_.at(id);
    return resource.imported ? resource.imported_image : image(id).handle();
}

VkImageView RenderGraph::attachment_view(ResourceId id, std::uint32_t layer) const {
    const Image& target = image(id);
    return target.desc().layers > 1 ? target.layer_view(layer) : target.view();
}

void RenderGraph::execute(VkCommandBuffer cmd, PassObserver& observer) {
    const auto record_barriers = [&](const std::vector<ImageBarrier>& barriers) {
        if (barriers.empty()) return;
        std::vector<VkImageMemoryBarrier2> vk;
        vk.reserve(barriers.size());
        for (const ImageBarrier& b : barriers) {
            VkImageMemoryBarrier2 barrier =
                image_barrier(handle(b.resource), aspect_of(resources_[b.resource].desc.format), b.old_layout,
                              b.new_layout, b.src_stages, b.src_access, b.dst_stages, b.dst_access);
            barrier.subresourceRange.baseArrayLayer = b.first_layer;
            barrier.subresourceRange.layerCount = b.layer_count;
            vk.push_back(barrier);
        }
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.imageMemoryBarrierCount = static_cast<std::uint32_t>(vk.size());
        dependency.pImageMemoryBarriers = vk.data();
        vkCmdPipelineBarrier2(cmd, &dependency);
    };

    for (std::size_t c = 0; c < compiled_.size(); ++c) {
        const CompiledPass& compiled = compiled_[c];
        Pass& pass = passes_[compiled.pass];
        observer.begin(cmd, pass.desc.name);
        record_barriers(compiled.barriers);
        PassContext context{cmd, output_};
        if (c < pass_sets_.size()) {
            context.sets = pass_sets_[c];
            context.set_layouts = pass_set_layouts_[c];
        } else if (!compiled.sets.empty()) {
            graph_error("pass '" + pass.desc.name + "' binds images but the graph was not bound before execute");
        }
        if (pass.desc.renders) {
            std::vector<VkRenderingAttachmentInfo> colors;
            VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            VkRenderingAttachmentInfo stencil{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
            bool has_depth = false, has_stencil_aspect = false;
            std::optional<VkExtent2D> area;
            for (const Access& access : pass.desc.accesses) {
                if (access.resource == kNoResource) continue; // a bound dummy or external image
                const Resource& resource = resources_[access.resource];
                const UseState state = use_state(access, resource.desc.format);
                const auto attachment = [&](VkAttachmentLoadOp load, VkAttachmentStoreOp store) {
                    VkRenderingAttachmentInfo info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
                    info.imageView = attachment_view(access.resource, access.first_layer);
                    info.imageLayout = state.layout;
                    info.loadOp = load;
                    info.storeOp = store;
                    info.clearValue = access.clear;
                    return info;
                };
                switch (access.use) {
                    case Use::ColorAttachment: {
                        VkRenderingAttachmentInfo info = attachment(access.load, access.store);
                        if (access.resolve != kNoResource) {
                            info.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
                            info.resolveImageView = attachment_view(access.resolve, 0);
                            info.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
                        }
                        colors.push_back(info);
                        break;
                    }
                    case Use::DepthStencilWrite:
                    case Use::DepthReadStencilWrite:
                    case Use::DepthRead:
                        depth = attachment(access.load, access.store);
                        has_depth = true;
                        if (has_stencil(resource.desc.format)) {
                            stencil = attachment(access.stencil_load, access.stencil_store);
                            has_stencil_aspect = true;
                        }
                        break;
                    default:
                        continue; // not an attachment
                }
                const VkExtent2D extent = image(access.resource).desc().extent;
                if (area && (area->width != extent.width || area->height != extent.height)) {
                    graph_error("pass '" + pass.desc.name + "' has attachments of different sizes");
                }
                area = extent;
            }
            if (!area) graph_error("pass '" + pass.desc.name + "' renders but has no attachment");
            context.extent = *area;
            VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
            info.renderArea = {{0, 0}, *area};
            info.layerCount = 1;
            info.colorAttachmentCount = static_cast<std::uint32_t>(colors.size());
            info.pColorAttachments = colors.data();
            info.pDepthAttachment = has_depth ? &depth : nullptr;
            info.pStencilAttachment = has_stencil_aspect ? &stencil : nullptr;
            vkCmdBeginRendering(cmd, &info);
            const VkViewport viewport{0.0f, 0.0f, static_cast<float>(area->width), static_cast<float>(area->height),
                                      0.0f, 1.0f};
            const VkRect2D scissor{{0, 0}, *area};
            vkCmdSetViewport(cmd, 0, 1, &viewport);
            vkCmdSetScissor(cmd, 0, 1, &scissor);
            pass.record(context);
            vkCmdEndRendering(cmd);
        } else {
            pass.record(context);
        }
        if (pass.desc.host_reads) host_read_barrier(cmd);
        observer.end(cmd);
    }
    record_barriers(final_barriers_);
}

std::uint64_t RenderGraph::pooled_bytes() const {
    std::uint64_t bytes = 0;
    for (const PooledImage& pooled : pool_) bytes += pooled.image.bytes();
    return bytes;
}

} // namespace engine::vulkan
