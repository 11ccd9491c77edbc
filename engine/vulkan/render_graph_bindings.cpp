// The render graph's culling and its shader bindings: which passes a frame needs, the descriptor
// set layouts their declarations make, and the writes of those sets after realize.
#include <algorithm>

#include "engine/vulkan/descriptors.hpp"
#include "engine/vulkan/render_graph.hpp"

namespace engine::vulkan {
namespace {

[[noreturn]] void graph_error(const std::string& message) { throw Error("render graph", message); }

bool is_bound(const Access& access) { return access.set != kNoSet; }

VkDescriptorType descriptor_type(Use use) {
    return use == Use::Storage || use == Use::StorageWrite ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE
                                                           : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
}

VkShaderStageFlags shader_stages(Use use) {
    return use == Use::Sampled ? VK_SHADER_STAGE_FRAGMENT_BIT : VK_SHADER_STAGE_COMPUTE_BIT;
}

} // namespace

Access sampled_or(ResourceId resource, Dummy dummy) {
    Access access = sampled(resource);
    access.dummy = dummy;
    return access;
}

Access sampled_external(VkImageView view) {
    Access access = sampled(kNoResource);
    access.external = view;
    return access;
}

void RenderGraph::keep(ResourceId resource) { resources_.at(resource).kept = true; }

std::vector<SetLayoutDesc> RenderGraph::set_layouts(const PassDesc& pass) {
    std::vector<SetLayoutDesc> sets;
    for (const Access& access : pass.accesses) {
        if (!is_bound(access)) continue;
        if (access.set >= kMaxPassSets) {
            graph_error("pass '" + pass.name + "' binds set " + std::to_string(access.set) + " (0 to " +
                        std::to_string(kMaxPassSets - 1) + ")");
        }
        if (access.use != Use::Sampled && access.use != Use::ComputeSampled && access.use != Use::Storage &&
            access.use != Use::StorageWrite) {
            graph_error("pass '" + pass.name + "' binds an image it does not read or store from a shader");
        }
        auto set = std::find_if(sets.begin(), sets.end(), [&](const SetLayoutDesc& s) { return s.set == access.set; });
        if (set == sets.end()) {
            sets.push_back({access.set, {}});
            set = sets.end() - 1;
        }
        const SetBinding wanted{access.binding, descriptor_type(access.use), access.array_element + 1,
                                shader_stages(access.use)};
        auto found = std::find_if(set->bindings.begin(), set->bindings.end(),
                                  [&](const SetBinding& b) { return b.binding == access.binding; });
        if (found == set->bindings.end()) {
            set->bindings.push_back(wanted);
        } else if (found->type != wanted.type) {
            graph_error("pass '" + pass.name + "' binds two kinds of image at set " + std::to_string(access.set) +
                        ", binding " + std::to_string(access.binding));
        } else {
            found->count = std::max(found->count, wanted.count);
            found->stages |= wanted.stages;
        }
    }
    for (SetLayoutDesc& set : sets) {
        std::sort(set.bindings.begin(), set.bindings.end(),
                  [](const SetBinding& a, const SetBinding& b) { return a.binding < b.binding; });
    }
    std::sort(sets.begin(), sets.end(), [](const SetLayoutDesc& a, const SetLayoutDesc& b) { return a.set < b.set; });
    return sets;
}

std::vector<std::uint32_t> RenderGraph::cull(const std::vector<std::uint32_t>& order,
                                             const std::vector<std::vector<SubresourceUse>>& uses) {
    // Backwards through the ordered passes: a pass is needed when it has effects of its own or
    // writes a subresource (a mip of a layer) that something needed after it reads (or that is
    // kept, persistent or imported); a needed pass's reads are then needed. A write that does not
    // read what was there ends the need for earlier writers of that subresource.
    std::vector<std::vector<bool>> wanted(resources_.size());
    for (ResourceId id = 0; id < resources_.size(); ++id) {
        const Resource& r = resources_[id];
        wanted[id].assign(subresource_count(r.desc), r.kept || r.imported || r.desc.persistent);
    }
    const auto want = [&](const SubresourceUse& u) -> std::vector<bool>::reference {
        return wanted[u.resource][u.index(resources_[u.resource].desc)];
    };
    std::vector<bool> needed(passes_.size(), false);
    for (auto position = order.rbegin(); position != order.rend(); ++position) {
        const std::uint32_t p = *position;
        const PassDesc& desc = passes_[p].desc;
        bool need = desc.host_reads || desc.side_effects;
        for (const SubresourceUse& u : uses[p]) need = need || (u.state.writes && want(u));
        if (!need) continue;
        needed[p] = true;
        for (const SubresourceUse& u : uses[p]) {
            const bool reads = u.state.reads_contents || !u.state.writes;
            want(u) = reads; // written whole: what was there before is not wanted
        }
    }
    std::vector<std::uint32_t> kept;
    culled_.clear();
    for (const std::uint32_t p : order) {
        if (needed[p]) kept.push_back(p);
    }
    for (std::uint32_t p = 0; p < passes_.size(); ++p) {
        if (!needed[p]) culled_.push_back(passes_[p].desc.name);
    }
    return kept;
}

void RenderGraph::bind(VkDevice device, DescriptorLayouts& layouts, DescriptorAllocator& allocator,
                       const BindingDefaults& defaults) {
    pass_sets_.assign(compiled_.size(), {});
    pass_set_layouts_.assign(compiled_.size(), {});
    std::vector<VkDescriptorImageInfo> images;
    std::vector<VkWriteDescriptorSet> writes;
    for (std::size_t c = 0; c < compiled_.size(); ++c) {
        const CompiledPass& compiled = compiled_[c];
        if (compiled.sets.empty()) continue;
        const PassDesc& desc = passes_[compiled.pass].desc;
        std::size_t bound = 0;
        for (const Access& access : desc.accesses) bound += is_bound(access) ? 1 : 0;
        images.clear();
        images.reserve(bound); // the writes point into it
        writes.clear();
        for (const SetLayoutDesc& set : compiled.sets) {
            const VkDescriptorSetLayout layout = layouts.set_layout(set.bindings);
            pass_set_layouts_[c][set.set] = layout;
            pass_sets_[c][set.set] = allocator.allocate(layout);
        }
        for (const Access& access : desc.accesses) {
            if (!is_bound(access)) continue;
            VkDescriptorImageInfo info{};
            const bool storage = descriptor_type(access.use) == VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
            info.sampler = storage ? VK_NULL_HANDLE : defaults.samplers[static_cast<std::size_t>(access.filter)];
            if (access.resource != kNoResource) {
                const Resource& resource = resources_[access.resource];
                if (resource.imported && !resource.imported_views) {
                    graph_error("pass '" + desc.name + "' binds imported image '" + resource.desc.name +
                                "', imported without its views");
                }
                const Image& target = image(access.resource);
                info.imageView = access.layer_view ? target.layer_view(access.first_layer) : target.sampled_view();
                info.imageLayout = use_state(access, resource.desc.format).layout;
            } else {
                info.imageView = access.external != VK_NULL_HANDLE
                                     ? access.external
                                     : defaults.dummies[static_cast<std::size_t>(access.dummy)];
                info.imageLayout = storage ? VK_IMAGE_LAYOUT_GENERAL : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
            }
            images.push_back(info);
            VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            write.dstSet = pass_sets_[c][access.set];
            write.dstBinding = access.binding;
            write.dstArrayElement = access.array_element;
            write.descriptorCount = 1;
            write.descriptorType = descriptor_type(access.use);
            write.pImageInfo = &images.back();
            writes.push_back(write);
        }
        // Every element of every binding must be written (lavapipe reads them all): a declared
        // array with an element missing is an error, not a crash in the driver.
        for (const SetLayoutDesc& set : compiled.sets) {
            for (const SetBinding& b : set.bindings) {
                for (std::uint32_t e = 0; e < b.count; ++e) {
                    const bool written = std::any_of(desc.accesses.begin(), desc.accesses.end(), [&](const Access& a) {
                        return is_bound(a) && a.set == set.set && a.binding == b.binding && a.array_element == e;
                    });
                    if (!written) {
                        graph_error("pass '" + desc.name + "' leaves element " + std::to_string(e) + " of set " +
                                    std::to_string(set.set) + ", binding " + std::to_string(b.binding) + " unbound");
                    }
                }
            }
        }
        vkUpdateDescriptorSets(device, static_cast<std::uint32_t>(writes.size()), writes.data(), 0, nullptr);
    }
}

} // namespace engine::vulkan
