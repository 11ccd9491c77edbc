#include "engine/vulkan/render_graph.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace engine::vulkan {
namespace {

[[noreturn]] void graph_error(const std::string& message) { throw Error("render graph", message); }

VkImageAspectFlags aspect_of(VkFormat format) {
    if (!is_depth(format)) return VK_IMAGE_ASPECT_COLOR_BIT;
    return has_stencil(format) ? VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT : VK_IMAGE_ASPECT_DEPTH_BIT;
}

// The mips of a full chain from `size` down to 1.
std::uint32_t full_mip_levels(std::uint32_t size) {
    std::uint32_t levels = 1;
    while (size >> levels) ++levels;
    return levels;
}

void check_counts(const ResourceDesc& desc) {
    if (desc.layers == 0) graph_error("resource '" + desc.name + "' has no layers");
    if (desc.mip_levels == 0) graph_error("resource '" + desc.name + "' has no mips");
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
    check_counts(desc);
    Resource resource;
    resource.desc = desc;
    resources_.push_back(std::move(resource));
    return static_cast<ResourceId>(resources_.size() - 1);
}

ResourceId RenderGraph::import(const std::string& name, VkImage image, VkFormat format, VkExtent2D extent,
                               ImportedState arrives, ImportedState leaves, std::uint32_t layers,
                               std::uint32_t mip_levels) {
    Resource resource;
    resource.desc.name = name;
    resource.desc.format = format;
    resource.desc.extent = extent;
    resource.desc.layers = layers;
    resource.desc.mip_levels = mip_levels;
    check_counts(resource.desc);
    resource.imported = true;
    resource.imported_image = image;
    resource.imported_extent = extent;
    resource.arrives = arrives;
    resource.leaves = leaves;
    resources_.push_back(std::move(resource));
    return static_cast<ResourceId>(resources_.size() - 1);
}

ResourceId RenderGraph::import(const std::string& name, const Image& image, ImportedState arrives,
                               ImportedState leaves) {
    const ImageDesc& desc = image.desc();
    const ResourceId id =
        import(name, image.handle(), desc.format, desc.extent, arrives, leaves, desc.layers, desc.mip_levels);
    Resource& resource = resources_[id];
    resource.desc.shape = desc.cube                       ? ImageShape::Cube
                          : desc.array || desc.layers > 1 ? ImageShape::Array2D
                                                          : ImageShape::Image2D;
    resource.desc.samples = desc.samples;
    resource.imported_views = &image;
    return id;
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

VkExtent2D RenderGraph::extent_of(const Resource& resource) const {
    if (resource.imported) return resource.imported_extent;
    if (resource.desc.extent.width != 0 && resource.desc.extent.height != 0) return resource.desc.extent;
    const auto scaled = [&](std::uint32_t size) {
        return std::max(1u, static_cast<std::uint32_t>(std::lround(size * resource.desc.scale)));
    };
    return {scaled(output_.width), scaled(output_.height)};
}

std::vector<std::uint32_t> RenderGraph::order_passes(const std::vector<std::vector<SubresourceUse>>& uses) const {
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
            for (const SubresourceUse& u : uses[p]) {
                if (u.resource != id) continue;
                reads = reads || u.state.reads_contents || !u.state.writes;
                writes = writes || u.state.writes;
            }
            if (!reads && !writes) continue;
            if (reads && !last_writer && frame_resource) {
                for (std::uint32_t w = p + 1; w < n; ++w) {
                    const bool w_writes = std::any_of(uses[w].begin(), uses[w].end(), [&](const SubresourceUse& u) {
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

void RenderGraph::compile() {
    compiled_.clear();
    pass_sets_.clear();
    pass_set_layouts_.clear();
    final_barriers_.clear();
    for (const Resource& resource : resources_) {
        // Output-relative sizes are known only now.
        const VkExtent2D extent = extent_of(resource);
        if (resource.desc.mip_levels > full_mip_levels(std::max(extent.width, extent.height))) {
            graph_error("resource '" + resource.desc.name + "' has " + std::to_string(resource.desc.mip_levels) +
                        " mips, more than a " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                        " image has");
        }
    }
    const std::vector<std::vector<SubresourceUse>> uses = pass_uses();
    const std::vector<std::uint32_t> order = cull(order_passes(uses), uses);
    std::vector<std::vector<SubresourceState>> states(resources_.size());
    for (ResourceId id = 0; id < resources_.size(); ++id) states[id].resize(subresource_count(resources_[id].desc));
    first_use_.assign(resources_.size(), UINT32_MAX);
    stored_.assign(resources_.size(), false);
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
            if (access.resource != kNoResource && (access.use == Use::Storage || access.use == Use::StorageWrite))
                stored_[access.resource] = true;
        }
        compiled_.push_back(std::move(compiled));
    }
    finish_states(states);
}

ImageDesc RenderGraph::image_desc(const Resource& resource) const {
    ImageDesc desc;
    desc.format = resource.desc.format;
    desc.extent = extent_of(resource);
    desc.aspect = aspect_of(desc.format);
    desc.samples = resource.desc.samples;
    desc.layers = resource.desc.layers;
    desc.mip_levels = resource.desc.mip_levels;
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
        // Usage covers every use an image of this kind gets in any frame (storage aside), so switching paths or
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
            // Storage only where a compute shader stores into it this frame (the tiled lighting's
            // light buffer): a render target that may also be stored into is laid out for neither
            // on some GPUs (AMD's best practices), so a tiled frame's light buffer is an image apart.
            if (stored_[id]) resource.usage |= VK_IMAGE_USAGE_STORAGE_BIT;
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
    retire_replaced(by_first_use, retired);
}

void RenderGraph::retire_replaced(const std::vector<ResourceId>& realized, RetireQueue& retired) {
    // An idle image last used as a resource that got an image of another shape this frame was made
    // for settings that changed (a tier's shadow map size or cascade count): kept, it would hold its
    // memory for good, since nothing of that shape may come again. Idle images of other names stay
    // (a path or view switch back finds them).
    const auto replaced = [&](const PooledImage& pooled) {
        if (pooled.taken || !pooled.persistent_name.empty()) return false;
        return std::any_of(realized.begin(), realized.end(), [&](ResourceId id) {
            const Resource& resource = resources_[id];
            return resource.desc.name == pooled.named_as &&
                   !same_image(pool_[resource.pooled].image.desc(), pooled.image.desc());
        });
    };
    std::vector<std::size_t> new_index(pool_.size(), SIZE_MAX);
    std::vector<PooledImage> kept;
    for (std::size_t i = 0; i < pool_.size(); ++i) {
        if (replaced(pool_[i])) {
            retired.retire(std::move(pool_[i].image));
        } else {
            new_index[i] = kept.size();
            kept.push_back(std::move(pool_[i]));
        }
    }
    pool_ = std::move(kept);
    for (const ResourceId id : realized) resources_[id].pooled = new_index[resources_[id].pooled];
}

const Image& RenderGraph::image(ResourceId id) const {
    const Resource& resource = resources_.at(id);
    if (resource.imported_views) return *resource.imported_views;
    if (resource.imported || resource.pooled >= pool_.size()) {
        graph_error("resource '" + resource.desc.name +
                    "' has no image of the graph's (imported without its views, or not used)");
    }
    return pool_[resource.pooled].image;
}

VkImage RenderGraph::handle(ResourceId id) const {
    const Resource& resource = resources_.at(id);
    return resource.imported ? resource.imported_image : image(id).handle();
}

VkImageView RenderGraph::attachment_view(ResourceId id, std::uint32_t mip, std::uint32_t layer) const {
    return image(id).attachment_view(mip, layer);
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
            barrier.subresourceRange.baseMipLevel = b.first_mip;
            barrier.subresourceRange.levelCount = b.mip_count;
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
                    info.imageView = attachment_view(access.resource, access.first_mip, access.first_layer);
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
                            info.resolveImageView = attachment_view(access.resolve, 0, 0);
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
                const VkExtent2D full = image(access.resource).desc().extent;
                const VkExtent2D extent{std::max(full.width >> access.first_mip, 1u),
                                        std::max(full.height >> access.first_mip, 1u)};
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
