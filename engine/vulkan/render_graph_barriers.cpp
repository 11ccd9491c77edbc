// The render graph's barrier derivation (compile's step 2, plain data): each pass's accesses per
// subresource (a mip of a layer), where each subresource stands as the passes run, the barriers
// that takes, and the imported and persistent images' states after the last pass.
#include <algorithm>

#include "engine/vulkan/render_graph.hpp"

namespace engine::vulkan {
namespace {

constexpr VkAccessFlags2 kWriteAccess = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                                        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                                        VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_SHADER_WRITE_BIT |
                                        VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

[[noreturn]] void graph_error(const std::string& message) { throw Error("render graph", message); }

// The layers or mips (`what`) an access touches, checked against the resource's `total`.
std::pair<std::uint32_t, std::uint32_t> checked_range(std::uint32_t first, std::uint32_t count, std::uint32_t all,
                                                      std::uint32_t total, const char* what, const std::string& pass,
                                                      const std::string& resource) {
    const std::uint32_t n = count == all ? total - std::min(total, first) : count;
    if (n == 0 || first > total || n > total - first) {
        graph_error("pass '" + pass + "' uses " + what + " " + std::to_string(first) + ".." +
                    std::to_string(std::uint64_t(first) + n) + " of '" + resource + "', which has " +
                    std::to_string(total));
    }
    return {first, n};
}

bool is_attachment(Use use) {
    return use == Use::ColorAttachment || use == Use::ResolveTarget || use == Use::DepthStencilWrite ||
           use == Use::DepthReadStencilWrite || use == Use::DepthRead;
}

// Extends `last` over `next` when `next` is the same barrier on the range (`first`, `count`: layers
// or mips) right after `last`'s.
bool extend(ImageBarrier& last, const ImageBarrier& next, std::uint32_t ImageBarrier::*first,
            std::uint32_t ImageBarrier::*count) {
    ImageBarrier extended = last;
    extended.*first = next.*first;
    extended.*count = next.*count;
    if (extended != next || last.*first + last.*count != next.*first) return false;
    last.*count += next.*count;
    return true;
}

// Adds a barrier on one subresource, extending the last one when it is the same barrier on the
// layer before (of the same mips): the layers of a cascade array or a cube arrive together.
void append_layer(std::vector<ImageBarrier>& out, const ImageBarrier& barrier) {
    if (out.empty() || !extend(out.back(), barrier, &ImageBarrier::first_layer, &ImageBarrier::layer_count)) {
        out.push_back(barrier);
    }
}

// Joins the barriers from `first` on that are the same on the same layers of neighbouring mips
// (uses come mip by mip, so a mip range's rows follow each other): a chain's mips in one barrier.
void join_mips(std::vector<ImageBarrier>& barriers, std::size_t first) {
    std::size_t kept = first;
    for (std::size_t i = first; i < barriers.size(); ++i) {
        if (kept > first && extend(barriers[kept - 1], barriers[i], &ImageBarrier::first_mip, &ImageBarrier::mip_count))
            continue;
        barriers[kept++] = barriers[i];
    }
    barriers.resize(kept);
}

} // namespace

// The pass's accesses per (resource, mip, layer), merged: a pass that tests against a depth image
// and samples it uses it once, in one layout.
std::vector<RenderGraph::SubresourceUse> RenderGraph::subresource_uses(const PassDesc& pass,
                                                                       const std::vector<ResourceDesc>& descs) {
    std::vector<SubresourceUse> uses;
    const auto add = [&](ResourceId id, const Access& access) {
        const ResourceDesc& desc = descs[id];
        const UseState state = use_state(access, desc.format);
        const auto [first_layer, layers] = checked_range(access.first_layer, access.layer_count, kAllLayers,
                                                         desc.layers, "layers", pass.name, desc.name);
        const auto [first_mip, mips] =
            checked_range(access.first_mip, access.mip_count, kAllMips, desc.mip_levels, "mips", pass.name, desc.name);
        const std::string range = std::to_string(first_mip) + ".." + std::to_string(first_mip + mips);
        if (is_attachment(access.use) && mips != 1) {
            graph_error("pass '" + pass.name + "' draws into mips " + range + " of '" + desc.name +
                        "' at once (an attachment is one mip)");
        }
        if (access.set != kNoSet && mips != desc.mip_levels) {
            graph_error("pass '" + pass.name + "' binds mips " + range + " of '" + desc.name + "', which has " +
                        std::to_string(desc.mip_levels) + " (a binding sees every mip)");
        }
        for (std::uint32_t mip = first_mip; mip < first_mip + mips; ++mip) {
            for (std::uint32_t layer = first_layer; layer < first_layer + layers; ++layer) {
                auto found = std::find_if(uses.begin(), uses.end(), [&](const SubresourceUse& u) {
                    return u.resource == id && u.mip == mip && u.layer == layer;
                });
                if (found == uses.end()) {
                    uses.push_back({id, mip, layer, state});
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

std::vector<std::vector<RenderGraph::SubresourceUse>> RenderGraph::pass_uses() const {
    std::vector<ResourceDesc> descs;
    descs.reserve(resources_.size());
    for (const Resource& r : resources_) descs.push_back(r.desc);
    std::vector<std::vector<SubresourceUse>> uses(passes_.size());
    for (std::size_t p = 0; p < passes_.size(); ++p) uses[p] = subresource_uses(passes_[p].desc, descs);
    return uses;
}

RenderGraph::SubresourceState RenderGraph::first_state(const Resource& resource, std::uint32_t subresource) const {
    SubresourceState state;
    state.known = true;
    if (resource.imported) {
        state.layout = resource.arrives.layout;
        state.write_stages = resource.arrives.stages;
        state.write_access = resource.arrives.access;
        state.written = true;
        return state;
    }
    if (resource.desc.persistent) {
        for (const auto& [name, subresources] : persistent_states_) {
            if (name == resource.desc.name && subresource < subresources.size()) return subresources[subresource];
        }
    }
    // Nothing this frame yet: the previous frame (or another resource sharing the image) may still
    // be using it, so the first barrier waits for everything before it.
    state.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    state.write_stages = kEveryFrameStage;
    state.write_access = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
    state.written = false;
    return state;
}

bool RenderGraph::holds(const std::string& name, std::uint32_t layer) const {
    for (const auto& [held, subresources] : persistent_states_) {
        if (held == name) return layer < subresources.size() && subresources[layer].written; // mip 0's
    }
    return false;
}

void RenderGraph::add_barriers(const PassDesc& pass, const std::vector<SubresourceUse>& uses,
                               std::vector<std::vector<SubresourceState>>& states,
                               std::vector<ImageBarrier>& out) const {
    const std::size_t first_barrier = out.size();
    for (const SubresourceUse& use : uses) {
        const Resource& resource = resources_[use.resource];
        const std::uint32_t subresource = use.index(resource.desc);
        SubresourceState& state = states[use.resource][subresource];
        if (!state.known) state = first_state(resource, subresource);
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
            barrier.first_mip = use.mip;
            barrier.mip_count = 1;
            // Contents nobody reads are dropped: the old layout may be left undefined.
            barrier.old_layout = u.reads_contents ? state.layout : VK_IMAGE_LAYOUT_UNDEFINED;
            barrier.new_layout = u.layout;
            barrier.src_stages = state.write_stages | state.read_stages;
            // Only writes need making available, once; the first barrier of a frame covers whatever
            // the image was used for before.
            barrier.src_access = first_touch             ? state.write_access
                                 : state.write_available ? VK_ACCESS_2_NONE
                                                         : (state.write_access & kWriteAccess);
            barrier.dst_stages = u.stages;
            barrier.dst_access = u.access;
            if (barrier.src_stages == 0) barrier.src_stages = VK_PIPELINE_STAGE_2_NONE;
            append_layer(out, barrier);
            state.write_available = true;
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
            state.write_available = false;
        } else {
            state.read_stages |= u.stages;
        }
    }
    join_mips(out, first_barrier);
}

void RenderGraph::finish_states(std::vector<std::vector<SubresourceState>>& states) {
    // Imported images leave as they must, every mip and layer; persistent ones remember where they stand.
    for (ResourceId id = 0; id < resources_.size(); ++id) {
        const Resource& resource = resources_[id];
        std::vector<SubresourceState>& end = states[id];
        for (std::uint32_t s = 0; s < end.size(); ++s) {
            if (!end[s].known) end[s] = first_state(resource, s);
        }
        if (resource.imported) {
            for (std::uint32_t s = 0; s < end.size(); ++s) {
                const SubresourceState& state = end[s];
                if (state.layout == resource.leaves.layout) continue;
                ImageBarrier barrier;
                barrier.resource = id;
                barrier.first_layer = s % resource.desc.layers;
                barrier.first_mip = s / resource.desc.layers;
                barrier.old_layout = state.layout;
                barrier.new_layout = resource.leaves.layout;
                barrier.src_stages = state.write_stages | state.read_stages;
                barrier.src_access = state.write_available ? VK_ACCESS_2_NONE : state.write_access & kWriteAccess;
                barrier.dst_stages = resource.leaves.stages;
                barrier.dst_access = resource.leaves.access;
                append_layer(final_barriers_, barrier);
            }
        } else if (resource.desc.persistent) {
            auto found = std::find_if(persistent_states_.begin(), persistent_states_.end(),
                                      [&](const auto& entry) { return entry.first == resource.desc.name; });
            if (found == persistent_states_.end()) {
                persistent_states_.emplace_back(resource.desc.name, std::move(end));
            } else {
                found->second = std::move(end);
            }
        }
    }
    join_mips(final_barriers_, 0);
}

} // namespace engine::vulkan
