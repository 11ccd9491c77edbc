#include "engine/vulkan/device_profile.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"

namespace engine::vulkan {
namespace {

struct NamedFormat {
    const char* name;
    VkFormat format;
};
// The formats a profile may take features from: the ones the engine chooses between.
constexpr NamedFormat kFormats[] = {
    {"D24_UNORM_S8_UINT", VK_FORMAT_D24_UNORM_S8_UINT},
    {"D32_SFLOAT_S8_UINT", VK_FORMAT_D32_SFLOAT_S8_UINT},
    {"D32_SFLOAT", VK_FORMAT_D32_SFLOAT},
    {"B10G11R11_UFLOAT_PACK32", VK_FORMAT_B10G11R11_UFLOAT_PACK32},
    {"R16G16B16A16_SFLOAT", VK_FORMAT_R16G16B16A16_SFLOAT},
    {"A2B10G10R10_UNORM_PACK32", VK_FORMAT_A2B10G10R10_UNORM_PACK32},
};

[[noreturn]] void profile_error(const std::string& path, const std::string& what) {
    throw Error("device profile " + path + ": " + what);
}

std::uint32_t unsigned_field(const nlohmann::json& value, const std::string& path, const std::string& field) {
    if (!value.is_number_unsigned()) profile_error(path, field + " must be a whole number >= 0");
    return value.get<std::uint32_t>();
}

} // namespace

DeviceProfile load_device_profile(const std::string& path) {
    std::ifstream in(path);
    if (!in) profile_error(path, "cannot be read");
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        profile_error(path, std::string("is not JSON: ") + e.what());
    }
    if (!json.is_object()) profile_error(path, "must be an object");
    DeviceProfile profile;
    for (const auto& [key, value] : json.items()) {
        if (key == "name") {
            if (!value.is_string()) profile_error(path, "name must be a string");
            profile.name = value.get<std::string>();
        } else if (key == "limits") {
            if (!value.is_object()) profile_error(path, "limits must be an object");
            for (const auto& [limit, v] : value.items()) {
                const std::string field = "limits." + limit;
                if (limit == "minUniformBufferOffsetAlignment") {
                    const std::uint32_t a = unsigned_field(v, path, field);
                    if (a == 0 || (a & (a - 1)) != 0) profile_error(path, field + " must be a power of two");
                    profile.min_uniform_buffer_offset_alignment = a;
                } else if (limit == "maxMemoryAllocationCount") {
                    profile.max_memory_allocation_count = unsigned_field(v, path, field);
                } else if (limit == "maxPushConstantsSize") {
                    profile.max_push_constants_size = unsigned_field(v, path, field);
                } else if (limit == "maxImageDimension2D") {
                    profile.max_image_dimension_2d = unsigned_field(v, path, field);
                } else if (limit == "sampleCounts") {
                    if (!v.is_array() || v.empty()) profile_error(path, field + " must be a list of sample counts");
                    VkSampleCountFlags counts = 0;
                    for (const nlohmann::json& count : v) {
                        const std::uint32_t c = unsigned_field(count, path, field);
                        if (c == 0 || c > 64 || (c & (c - 1)) != 0)
                            profile_error(path, field + " holds " + std::to_string(c) + ", not a sample count");
                        counts |= c; // VK_SAMPLE_COUNT_N_BIT is N
                    }
                    if (!(counts & VK_SAMPLE_COUNT_1_BIT)) profile_error(path, field + " must hold 1");
                    profile.sample_counts = counts;
                } else {
                    profile_error(path, "unknown limit '" + limit + "'");
                }
            }
        } else if (key == "timestampValidBits") {
            profile.timestamp_valid_bits = unsigned_field(value, path, key);
        } else if (key == "hostVisibleDeviceLocal") {
            if (!value.is_boolean()) profile_error(path, key + " must be true or false");
            profile.host_visible_device_local = value.get<bool>();
        } else if (key == "formats") {
            if (!value.is_object()) profile_error(path, "formats must be an object");
            for (const auto& [format_name, what] : value.items()) {
                const std::string name = format_name; // a lambda cannot capture a structured binding (clang 14)
                const auto* found = std::find_if(std::begin(kFormats), std::end(kFormats),
                                                 [&](const NamedFormat& f) { return name == f.name; });
                if (found == std::end(kFormats)) profile_error(path, "formats: unknown format '" + name + "'");
                const std::string removal = what.is_string() ? what.get<std::string>() : "";
                VkFormatFeatureFlags removed = 0;
                if (removal == "unsupported") removed = ~VkFormatFeatureFlags(0);
                if (removal == "no-storage") removed = VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT;
                if (removed == 0) profile_error(path, "formats." + name + " must be \"unsupported\" or \"no-storage\"");
                profile.removed_features.emplace_back(found->format, removed);
            }
        } else {
            profile_error(path, "unknown field '" + key + "'");
        }
    }
    if (profile.name.empty()) profile.name = path;
    return profile;
}

std::optional<DeviceProfile> device_profile_from_environment() {
#if ENGINE_FAULT_INJECTION
    const char* path = std::getenv("ENGINE_DEVICE_PROFILE");
    if (path && *path) return load_device_profile(path);
#endif
    return std::nullopt;
}

void apply_limits(const DeviceProfile& profile, VkPhysicalDeviceLimits& limits) {
    if (profile.min_uniform_buffer_offset_alignment) {
        limits.minUniformBufferOffsetAlignment =
            std::max(limits.minUniformBufferOffsetAlignment, *profile.min_uniform_buffer_offset_alignment);
    }
    const auto lower = [](std::uint32_t& limit, const std::optional<std::uint32_t>& to) {
        if (to) limit = std::min(limit, *to);
    };
    lower(limits.maxMemoryAllocationCount, profile.max_memory_allocation_count);
    lower(limits.maxPushConstantsSize, profile.max_push_constants_size);
    lower(limits.maxImageDimension2D, profile.max_image_dimension_2d);
    if (profile.sample_counts) {
        limits.framebufferColorSampleCounts &= *profile.sample_counts;
        limits.framebufferDepthSampleCounts &= *profile.sample_counts;
        limits.framebufferStencilSampleCounts &= *profile.sample_counts;
    }
}

VkFormatFeatureFlags apply_format(const DeviceProfile& profile, VkFormat format, VkFormatFeatureFlags features) {
    for (const auto& [removed_from, removed] : profile.removed_features) {
        if (removed_from == format) features &= ~removed;
    }
    return features;
}

ProfiledMemoryTypes apply_memory(const DeviceProfile* profile, const VkPhysicalDeviceMemoryProperties& device) {
    ProfiledMemoryTypes out;
    out.properties = device;
    out.properties.memoryTypeCount = 0;
    constexpr VkMemoryPropertyFlags kHost =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
    const auto add = [&](VkMemoryType type, std::uint32_t from) {
        if (out.properties.memoryTypeCount == VK_MAX_MEMORY_TYPES) return;
        out.properties.memoryTypes[out.properties.memoryTypeCount++] = type;
        out.device_type.push_back(from);
    };
    for (std::uint32_t t = 0; t < device.memoryTypeCount; ++t) {
        const VkMemoryType type = device.memoryTypes[t];
        const bool both = (type.propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) &&
                          (type.propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
        if (profile && !profile->host_visible_device_local && both) {
            add({type.propertyFlags & ~kHost, type.heapIndex}, t); // device-local
            add({type.propertyFlags & ~VkMemoryPropertyFlags(VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT), type.heapIndex},
                t); // host
        } else {
            add(type, t);
        }
    }
    return out;
}

} // namespace engine::vulkan
