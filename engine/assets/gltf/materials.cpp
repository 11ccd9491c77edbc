#include "engine/assets/gltf/reader.hpp"

// Images, samplers, textures (with their mip chains) and materials.
namespace engine::assets::gltf {

const RgbaImage& Reader::image(int index, const std::string& who) {
    if (const auto it = images_.find(index); it != images_.end()) return it->second;
    if (index < 0 || static_cast<std::size_t>(index) >= images_json_.size()) {
        fail(who + ": image " + str(index) + " does not exist");
    }
    const std::string label = "image " + str(index);
    const Json& object = images_json_[static_cast<std::size_t>(index)];
    if (!object.is_object()) fail(label + " is not a JSON object");
    const auto uri = object.find("uri");
    const auto view = object.find("bufferView");
    if (uri != object.end() && view != object.end()) fail(label + " has both a uri and a bufferView");
    std::vector<std::uint8_t> owned;
    std::span<const std::uint8_t> bytes;
    if (view != object.end()) {
        if (!view->is_number_integer() || view->get<std::int64_t>() > INT_MAX) {
            fail(label + ": bufferView is not a valid index");
        }
        bytes = view_bytes(static_cast<int>(view->get<std::int64_t>()), label);
    } else if (uri != object.end()) {
        if (!uri->is_string()) fail(label + ": uri is not a string");
        owned = read_uri(uri->get<std::string>(), label);
        bytes = owned;
    } else {
        fail(label + " has neither a uri nor a bufferView");
    }
    return images_.emplace(index, decode_image(bytes, path_ + ": " + label)).first->second;
}

TextureWrap Reader::wrap_mode(int mode) {
    if (mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return TextureWrap::ClampToEdge;
    if (mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return TextureWrap::MirroredRepeat;
    return TextureWrap::Repeat;
}

void Reader::use_texture(int index, int tex_coord, const tinygltf::ExtensionMap& extensions, bool srgb,
                         const std::string& who) {
    if (index == -1) return;
    if (index < 0 || static_cast<std::size_t>(index) >= model_.textures.size()) {
        fail(who + ": texture " + str(index) + " does not exist");
    }
    if (tex_coord != 0) note(who + " uses TEXCOORD_" + str(tex_coord) + "; it is sampled with TEXCOORD_0");
    if (extensions.contains("KHR_texture_transform")) note("KHR_texture_transform is ignored");
    texture_uses_.insert({index, srgb});
}

scene::TextureHandle Reader::texture_handle(int index, bool srgb) const {
    return index == -1 ? scene::TextureHandle{} : textures_.at({index, srgb});
}

void Reader::create_texture(int index, bool srgb) {
    const tinygltf::Texture& source = model_.textures[static_cast<std::size_t>(index)];
    const std::string label = "texture " + str(index);
    if (source.source == -1) {
        note(label + " has no PNG/JPEG image (only extension sources); materials use it as if absent");
        textures_[{index, srgb}] = scene::TextureHandle{};
        return;
    }
    if (source.sampler < -1 || source.sampler >= static_cast<int>(model_.samplers.size())) {
        fail(label + ": sampler " + str(source.sampler) + " does not exist");
    }
    const std::tuple<int, int, bool> key{source.source, source.sampler, srgb};
    if (const auto it = shared_textures_.find(key); it != shared_textures_.end()) {
        textures_[{index, srgb}] = it->second;
        return;
    }
    TextureAsset asset;
    asset.srgb = srgb;
    if (source.sampler >= 0) {
        const tinygltf::Sampler& sampler = model_.samplers[static_cast<std::size_t>(source.sampler)];
        asset.wrap_u = wrap_mode(sampler.wrapS);
        asset.wrap_v = wrap_mode(sampler.wrapT);
        asset.mag_filter =
            sampler.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? TextureFilter::Nearest : TextureFilter::Linear;
        switch (sampler.minFilter) {
            case TINYGLTF_TEXTURE_FILTER_NEAREST:
                asset.min_filter = TextureFilter::Nearest;
                asset.mipmaps = false;
                break;
            case TINYGLTF_TEXTURE_FILTER_LINEAR:
                asset.min_filter = TextureFilter::Linear;
                asset.mipmaps = false;
                break;
            case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
            case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
                asset.min_filter = TextureFilter::Nearest;
                break;
            default:
                asset.min_filter = TextureFilter::Linear;
                break;
        }
    }
    const RgbaImage* found = nullptr;
    try {
        found = &image(source.source, label);
    } catch (const MissingData& missing) {
        note(label + " reads " + missing.what + "; materials use it as if absent");
        textures_[{index, srgb}] = scene::TextureHandle{};
        return;
    }
    const RgbaImage& pixels = *found;
    // A full mip chain costs a third more than the image.
    const std::uint64_t base = pixels.pixels.size();
    const std::uint64_t cost = asset.mipmaps ? base + base / 3 + 4 : base;
    if (texture_bytes_ + cost > limits_.max_texture_bytes) {
        fail(label + ": the scene's textures would take more than the " + size_text(limits_.max_texture_bytes) +
             " this loader accepts");
    }
    texture_bytes_ += cost;
    asset.name = !source.name.empty() ? source.name : image_name(source.source);
    if (asset.mipmaps) {
        asset.mips = build_mips(pixels, srgb);
    } else {
        asset.mips.push_back(pixels);
    }
    const scene::TextureHandle handle{static_cast<std::uint32_t>(scene_.textures.size())};
    scene_.textures.push_back(std::move(asset));
    shared_textures_[key] = handle;
    textures_[{index, srgb}] = handle;
}

std::string Reader::image_name(int index) const {
    const Json& object = images_json_[static_cast<std::size_t>(index)];
    const auto name = object.find("name");
    if (name != object.end() && name->is_string() && !name->get_ref<const std::string&>().empty()) {
        return name->get<std::string>();
    }
    const auto uri = object.find("uri");
    if (uri != object.end() && uri->is_string() && uri->get_ref<const std::string&>().rfind("data:", 0) != 0) {
        return uri->get<std::string>();
    }
    return "image " + str(index);
}

void Reader::load_materials() {
    // First the slots, so that textures are made in the file's order, whichever material uses them first.
    for (std::size_t i = 0; i < model_.materials.size(); ++i) {
        const tinygltf::Material& source = model_.materials[i];
        const std::string who = "material " + str(std::uint64_t{i});
        const tinygltf::TextureInfo& base = source.pbrMetallicRoughness.baseColorTexture;
        use_texture(base.index, base.texCoord, base.extensions, true, who + " baseColorTexture");
        use_texture(source.normalTexture.index, source.normalTexture.texCoord, source.normalTexture.extensions, false,
                    who + " normalTexture");
        use_texture(source.occlusionTexture.index, source.occlusionTexture.texCoord, source.occlusionTexture.extensions,
                    false, who + " occlusionTexture");
        use_texture(source.emissiveTexture.index, source.emissiveTexture.texCoord, source.emissiveTexture.extensions,
                    true, who + " emissiveTexture");
        if (source.pbrMetallicRoughness.metallicRoughnessTexture.index >= 0) {
            note("metallicRoughnessTexture is not used (scene::Material has no metallic/roughness map)");
        }
    }
    for (const auto& [index, srgb] : texture_uses_) create_texture(index, srgb);

    for (std::size_t i = 0; i < model_.materials.size(); ++i) {
        const tinygltf::Material& source = model_.materials[i];
        const std::string who = "material " + str(std::uint64_t{i});
        const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
        scene::Material material;
        if (pbr.baseColorFactor.size() != 4 || !finite(pbr.baseColorFactor)) {
            fail(who + ": baseColorFactor must be 4 numbers");
        }
        material.albedo =
            glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
        material.albedo_texture = texture_handle(pbr.baseColorTexture.index, true);
        const double metallic = pbr.metallicFactor, roughness = pbr.roughnessFactor;
        if (!std::isfinite(metallic) || !std::isfinite(roughness)) {
            fail(who + ": metallic/roughness factor is not a number");
        }
        material.metallic = static_cast<float>(std::clamp(metallic, 0.0, 1.0));
        material.smoothness = static_cast<float>(1.0 - std::clamp(roughness, 0.0, 1.0));
        material.normal_map = texture_handle(source.normalTexture.index, false);
        material.normal_scale = static_cast<float>(source.normalTexture.scale);
        material.occlusion_map = texture_handle(source.occlusionTexture.index, false);
        material.occlusion_strength = static_cast<float>(std::clamp(source.occlusionTexture.strength, 0.0, 1.0));
        if (!source.emissiveFactor.empty()) {
            if (source.emissiveFactor.size() != 3 || !finite(source.emissiveFactor)) {
                fail(who + ": emissiveFactor must be 3 numbers");
            }
            material.emission = glm::vec3(source.emissiveFactor[0], source.emissiveFactor[1], source.emissiveFactor[2]);
        }
        if (const tinygltf::Value* strength = extension(source.extensions, "KHR_materials_emissive_strength")) {
            const tinygltf::Value* value = member(*strength, "emissiveStrength");
            if (value) {
                const auto k = number(value);
                if (!k || *k < 0) {
                    fail(who + ": KHR_materials_emissive_strength.emissiveStrength must be a number >= 0");
                }
                material.emission *= static_cast<float>(*k);
            }
        }
        material.emission_map = texture_handle(source.emissiveTexture.index, true);
        if (!std::isfinite(source.normalTexture.scale) || !std::isfinite(source.alphaCutoff)) {
            fail(who + ": normalTexture.scale or alphaCutoff is not a number");
        }

        const tinygltf::Value* mode_extra = member(source.extras, "renderingMode");
        if (source.alphaMode == "OPAQUE") {
            material.mode = scene::RenderingMode::Opaque;
        } else if (source.alphaMode == "MASK") {
            material.mode = scene::RenderingMode::Cutout;
            material.alpha_cutoff = static_cast<float>(std::max(source.alphaCutoff, 0.0));
        } else if (source.alphaMode == "BLEND") {
            material.mode = scene::RenderingMode::Fade;
            if (mode_extra && mode_extra->IsString() && mode_extra->Get<std::string>() == "transparent") {
                material.mode = scene::RenderingMode::Transparent;
            }
        } else {
            fail(who + ": alphaMode " + in_quotes(source.alphaMode) + " is not OPAQUE, MASK or BLEND");
        }
        if (mode_extra) {
            const bool known = mode_extra->IsString() && (mode_extra->Get<std::string>() == "transparent" ||
                                                          mode_extra->Get<std::string>() == "fade");
            if (!known) {
                note(who + ": extras.renderingMode must be \"transparent\" or \"fade\"; ignored");
            } else if (source.alphaMode != "BLEND") {
                note(who + ": extras.renderingMode applies to alphaMode BLEND only; ignored");
            }
        }
        if (const tinygltf::Value* deferred = member(source.extras, "deferred")) {
            if (deferred->IsBool()) {
                material.supports_deferred = deferred->Get<bool>();
            } else {
                note(who + ": extras.deferred must be true or false; ignored");
            }
        }
        if (source.doubleSided) {
            note("double-sided materials are drawn one-sided (scene::Material has no flag for it)");
        }
        scene_.materials.push_back(material);
    }
}

} // namespace engine::assets::gltf
