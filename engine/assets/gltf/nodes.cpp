#include "engine/assets/gltf/reader.hpp"

// Cameras, lights, nodes (transforms, probes, mesh instances) and the scene's environment.
namespace engine::assets::gltf {

void Reader::load_cameras_and_lights() {
    constexpr double kPi = std::numbers::pi;
    for (std::size_t i = 0; i < model_.cameras.size(); ++i) {
        const tinygltf::Camera& source = model_.cameras[i];
        const std::string who = "camera " + str(std::uint64_t{i});
        scene::Camera camera;
        if (source.type == "perspective") {
            const tinygltf::PerspectiveCamera& p = source.perspective;
            double yfov = p.yfov;
            if (!(yfov > 0.0 && yfov < kPi)) {
                if (!std::isfinite(yfov) || yfov <= 0.0) {
                    fail(who + ": yfov " + str(yfov) + " is not a positive angle");
                }
                yfov = std::min(yfov, kPi * 179.0 / 180.0);
                note(who + ": yfov " + str(p.yfov) + " is not below pi; using 179 degrees");
            }
            if (!(p.znear > 0.0 && std::isfinite(p.znear))) {
                fail(who + ": znear " + str(p.znear) + " is not positive");
            }
            camera.fov_y_degrees = static_cast<float>(yfov * 180.0 / kPi);
            camera.near_plane = static_cast<float>(p.znear);
            if (p.zfar == 0.0) {
                // glTF's infinite projection: the engine's cameras have a far plane, so pick one far away.
                camera.far_plane = static_cast<float>(std::max(1000.0, p.znear * 1.0e5));
                note(who + " has no zfar (infinite); using " + str(double{camera.far_plane}));
            } else if (!(p.zfar > p.znear && std::isfinite(p.zfar))) {
                fail(who + ": zfar " + str(p.zfar) + " is not greater than znear " + str(p.znear));
            } else {
                camera.far_plane = static_cast<float>(p.zfar);
            }
        } else if (source.type == "orthographic") {
            const tinygltf::OrthographicCamera& o = source.orthographic;
            if (!(o.ymag != 0.0 && std::isfinite(o.ymag))) fail(who + ": ymag must be a non-zero number");
            if (!(o.znear >= 0.0 && o.zfar > o.znear && std::isfinite(o.zfar))) {
                fail(who + ": znear " + str(o.znear) + " and zfar " + str(o.zfar) + " must satisfy 0 <= znear < zfar");
            }
            camera.orthographic = true;
            camera.ortho_size = static_cast<float>(std::fabs(o.ymag));
            camera.near_plane = static_cast<float>(o.znear);
            camera.far_plane = static_cast<float>(o.zfar);
        } else {
            fail(who + ": type " + in_quotes(source.type) + " is not perspective or orthographic");
        }
        // Checked again in single precision: a znear of 1e-50 or a zfar a hair beyond it survives
        // the checks above in double and is degenerate as a float.
        if (const std::optional<std::string> problem = scene::camera_problem(camera)) fail(who + ": " + *problem);
        cameras_.push_back(camera);
    }

    for (std::size_t i = 0; i < model_.lights.size(); ++i) {
        const tinygltf::Light& source = model_.lights[i];
        const std::string who = "KHR_lights_punctual light " + str(std::uint64_t{i});
        scene::Light light;
        if (source.type == "directional") {
            light.type = scene::LightType::Directional;
        } else if (source.type == "point") {
            light.type = scene::LightType::Point;
        } else if (source.type == "spot") {
            light.type = scene::LightType::Spot;
            const double inner = source.spot.innerConeAngle, outer = source.spot.outerConeAngle;
            if (!(outer > 0.0 && outer <= kPi / 2 && inner >= 0.0 && inner < outer)) {
                fail(who + ": spot angles must satisfy 0 <= innerConeAngle < outerConeAngle <= pi/2 (got " +
                     str(inner) + ", " + str(outer) + ")");
            }
            light.spot_angle_degrees = static_cast<float>(2.0 * outer * 180.0 / kPi);
        } else {
            // Light types may be added by later versions of the extension; such a light is left out.
            note(who + ": type " + in_quotes(source.type) +
                 " is not directional, point or spot; the light is left out");
            lights_.emplace_back();
            continue;
        }
        if (!source.color.empty()) {
            if (source.color.size() != 3 || !finite(source.color)) fail(who + ": color must be 3 numbers");
            light.color = glm::vec3(source.color[0], source.color[1], source.color[2]);
        }
        if (!(source.intensity >= 0.0 && std::isfinite(source.intensity))) fail(who + ": intensity must be >= 0");
        // glTF's units are kept: candela for point and spot lights, lux for directional ones.
        light.intensity = static_cast<float>(source.intensity);
        if (!(source.range >= 0.0 && std::isfinite(source.range))) fail(who + ": range must be > 0");
        if (source.range > 0.0) {
            light.range = static_cast<float>(source.range);
        } else if (light.type != scene::LightType::Directional) {
            // No range means the inverse-square falloff never ends; the engine's lights need an end.
            // Cut where I/d^2 of the brightest channel falls to 1/256, one step of an 8-bit output.
            const double peak = source.intensity * std::max({light.color.r, light.color.g, light.color.b, 0.0f});
            light.range = static_cast<float>(std::clamp(std::sqrt(peak * 256.0), 0.1, 10000.0));
        }
        read_light_shadows(source.extras, who + ": extras", light);
        lights_.push_back(light);
    }
}

void Reader::decompose(const std::vector<double>& m, NodeAsset& node, bool& exact) {
    const glm::vec3 c0(m[0], m[1], m[2]), c1(m[4], m[5], m[6]), c2(m[8], m[9], m[10]);
    node.translation = glm::vec3(m[12], m[13], m[14]);
    glm::vec3 scale(glm::length(c0), glm::length(c1), glm::length(c2));
    exact = m[3] == 0.0 && m[7] == 0.0 && m[11] == 0.0 && m[15] == 1.0;
    if (scale.x <= 0.0f || scale.y <= 0.0f || scale.z <= 0.0f) {
        node.scale = scale;
        node.rotation = glm::quat(1, 0, 0, 0);
        return;
    }
    if (glm::dot(glm::cross(c0, c1), c2) < 0.0f) scale.x = -scale.x;
    const glm::mat3 rotation(c0 / scale.x, c1 / scale.y, c2 / scale.z);
    // A sheared matrix has no exact TRS form.
    const float shear = std::fabs(glm::dot(rotation[0], rotation[1])) + std::fabs(glm::dot(rotation[0], rotation[2])) +
                        std::fabs(glm::dot(rotation[1], rotation[2]));
    if (shear > 1e-3f) exact = false;
    node.scale = scale;
    node.rotation = glm::normalize(glm::quat_cast(rotation));
}

void Reader::load_nodes() {
    const std::size_t count = model_.nodes.size();
    std::vector<std::uint32_t> parents(count, 0);
    std::vector<int> first_parent(count, -1);
    for (std::size_t i = 0; i < count; ++i) {
        for (const int child : model_.nodes[i].children) {
            if (child < 0 || static_cast<std::size_t>(child) >= count) {
                fail("node " + str(std::uint64_t{i}) + ": child " + str(child) + " does not exist");
            }
            if (parents[child]++ == 0) first_parent[child] = static_cast<int>(i);
        }
    }
    find_loops();
    for (std::size_t i = 0; i < count; ++i) {
        if (parents[i] > 1) {
            note("node " + str(std::uint64_t{i}) + " has " + str(std::uint64_t{parents[i]}) +
                 " parents; it and its children are copied under each");
        }
    }

    std::vector<int> roots;
    const int scene_index = selected_scene();
    if (scene_index >= 0) {
        std::set<int> seen;
        for (const int node : model_.scenes[static_cast<std::size_t>(scene_index)].nodes) {
            const std::string who = "scene " + str(scene_index);
            if (node < 0 || static_cast<std::size_t>(node) >= count) {
                fail(who + ": node " + str(node) + " does not exist");
            }
            if (parents[node] != 0) {
                fail(who + " lists node " + str(node) + " as a root, but it is a child of node " +
                     str(first_parent[node]));
            }
            if (seen.insert(node).second) roots.push_back(node);
        }
    } else {
        for (std::size_t i = 0; i < count; ++i) {
            if (parents[i] == 0) roots.push_back(static_cast<int>(i));
        }
    }

    // Depth-first, parents before children, children in the file's order.
    std::vector<std::optional<NodeAsset>> converted(count);
    std::vector<std::pair<int, std::uint32_t>> stack; // glTF node, index of its parent's copy
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, kNone);
    while (!stack.empty()) {
        const auto [index, parent] = stack.back();
        stack.pop_back();
        if (scene_.nodes.size() >= limits_.max_nodes) {
            fail("the node hierarchy has more than " + str(std::uint64_t{limits_.max_nodes}) +
                 " nodes once nodes shared by several parents are copied under each");
        }
        std::optional<NodeAsset>& node = converted[static_cast<std::size_t>(index)];
        if (!node) node = convert_node(index);
        const std::uint32_t copy = static_cast<std::uint32_t>(scene_.nodes.size());
        scene_.nodes.push_back(*node);
        scene_.nodes.back().parent = parent;
        const std::vector<int>& children = model_.nodes[static_cast<std::size_t>(index)].children;
        for (auto it = children.rbegin(); it != children.rend(); ++it) stack.emplace_back(*it, copy);
    }
}

void Reader::find_loops() const {
    const std::size_t count = model_.nodes.size();
    std::vector<std::uint8_t> state(count, 0);     // 0 not seen, 1 on the current walk, 2 done
    std::vector<std::pair<int, std::size_t>> walk; // node, next child to visit
    for (std::size_t start = 0; start < count; ++start) {
        if (state[start] != 0) continue;
        walk.emplace_back(static_cast<int>(start), 0);
        state[start] = 1;
        while (!walk.empty()) {
            auto& [node, next] = walk.back();
            const std::vector<int>& children = model_.nodes[static_cast<std::size_t>(node)].children;
            if (next == children.size()) {
                state[node] = 2;
                walk.pop_back();
                continue;
            }
            const int child = children[next++];
            if (state[child] == 1) {
                std::string chain;
                auto it = std::find_if(walk.begin(), walk.end(), [&](const auto& step) { return step.first == child; });
                for (; it != walk.end(); ++it) chain += "node " + str(it->first) + " -> ";
                fail("node loop: " + chain + "node " + str(child) + " (each is the parent of the next)");
            }
            if (state[child] == 0) {
                state[child] = 1;
                walk.emplace_back(child, 0);
            }
        }
    }
}

int Reader::selected_scene() const {
    if (model_.defaultScene >= 0 && static_cast<std::size_t>(model_.defaultScene) < model_.scenes.size()) {
        return model_.defaultScene;
    }
    if (model_.defaultScene != -1) fail("the default scene " + str(model_.defaultScene) + " does not exist");
    return model_.scenes.empty() ? -1 : 0;
}

NodeAsset Reader::convert_node(int index) {
    const tinygltf::Node& source = model_.nodes[static_cast<std::size_t>(index)];
    const std::string who = "node " + str(index);
    NodeAsset node;
    node.name = source.name.empty() ? who : source.name;
    if (!source.matrix.empty()) {
        if (source.matrix.size() != 16 || !finite(source.matrix)) fail(who + ": matrix must be 16 numbers");
        bool exact = true;
        decompose(source.matrix, node, exact);
        if (!exact) {
            note(who + ": its matrix is not a pure translation/rotation/scale; shear or projection dropped");
        }
    } else {
        if (!source.translation.empty()) {
            if (source.translation.size() != 3 || !finite(source.translation)) {
                fail(who + ": translation must be 3 numbers");
            }
            node.translation = glm::vec3(source.translation[0], source.translation[1], source.translation[2]);
        }
        if (!source.rotation.empty()) {
            if (source.rotation.size() != 4 || !finite(source.rotation)) fail(who + ": rotation must be 4 numbers");
            const glm::quat q(static_cast<float>(source.rotation[3]), static_cast<float>(source.rotation[0]),
                              static_cast<float>(source.rotation[1]), static_cast<float>(source.rotation[2]));
            const float length = glm::length(q);
            if (!(length > 1e-6f)) fail(who + ": rotation is not a unit quaternion");
            node.rotation = q / length;
        }
        if (!source.scale.empty()) {
            if (source.scale.size() != 3 || !finite(source.scale)) fail(who + ": scale must be 3 numbers");
            node.scale = glm::vec3(source.scale[0], source.scale[1], source.scale[2]);
        }
    }
    if (source.mesh < -1 || source.mesh >= static_cast<int>(model_.meshes.size())) {
        fail(who + ": mesh " + str(source.mesh) + " does not exist");
    }
    if (source.mesh >= 0) node.meshes = mesh_primitives_[static_cast<std::size_t>(source.mesh)];
    if (source.camera < -1 || source.camera >= static_cast<int>(cameras_.size())) {
        fail(who + ": camera " + str(source.camera) + " does not exist");
    }
    if (source.camera >= 0) node.camera = cameras_[static_cast<std::size_t>(source.camera)];
    if (const tinygltf::Value* lights = extension(source.extensions, "KHR_lights_punctual")) {
        const auto light = integer(member(*lights, "light"));
        if (!light || *light < 0 || *light >= static_cast<std::int64_t>(lights_.size())) {
            fail(who + ": KHR_lights_punctual light does not exist");
        }
        node.light = lights_[static_cast<std::size_t>(*light)];
    }
    for (const auto& [name, flag] : {std::pair{"castShadows", &node.cast_shadows},
                                     {"receiveShadows", &node.receive_shadows},
                                     {"receiveDecals", &node.receive_decals}}) {
        if (const tinygltf::Value* v = member(source.extras, name)) {
            if (!v->IsBool()) fail(who + ": extras." + name + " must be true or false");
            *flag = v->Get<bool>();
        }
    }
    if (const tinygltf::Value* probe = member(source.extras, "reflectionProbe")) {
        node.probe = read_probe(*probe, who + ": extras.reflectionProbe");
    }
    if (const std::optional<DecalSource>& source_decal = decals_[static_cast<std::size_t>(index)]) {
        scene::Decal decal = source_decal->decal;
        decal.albedo_texture = texture_handle(source_decal->texture, true);
        decal.normal_map = texture_handle(source_decal->normal_texture, false);
        node.decal = decal;
    }
    return node;
}

void Reader::read_decals() {
    // Every node's, as every material is read whether or not the scene draws it.
    decals_.assign(model_.nodes.size(), std::nullopt);
    for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
        if (const tinygltf::Value* decal = member(model_.nodes[i].extras, "decal")) {
            decals_[i] = read_decal(*decal, "node " + str(std::uint64_t{i}) + ": extras.decal");
        }
    }
}

int Reader::decal_texture(const tinygltf::Value& decal, const char* key, bool srgb, const std::string& who) {
    const tinygltf::Value* v = member(decal, key);
    if (!v) return -1;
    const auto index = integer(v);
    if (!index || *index < 0) fail(who + "." + key + " must be a texture index (an integer >= 0)");
    // The same slot check as a material's: the index in range, the texture made in this colour space.
    use_texture(static_cast<int>(*index), 0, {}, srgb, who + "." + key);
    return static_cast<int>(*index);
}

DecalSource Reader::read_decal(const tinygltf::Value& value, const std::string& who) {
    if (!value.IsObject()) fail(who + " is not an object");
    DecalSource out;
    // Linear RGBA, as a material's baseColorFactor.
    const tinygltf::Value* color = member(value, "color");
    if (!color) fail(who + ".color is missing (4 numbers, linear RGBA)");
    if (!color->IsArray() || color->ArrayLen() != 4) fail(who + ".color must be 4 numbers (linear RGBA)");
    for (int c = 0; c < 4; ++c) {
        const auto component = number(&color->Get(c));
        if (!component) fail(who + ".color must be 4 numbers (linear RGBA)");
        out.decal.color[c] = static_cast<float>(*component);
    }
    // The albedo is colour data (sRGB), the normal map is not (linear): as a material's slots.
    out.texture = decal_texture(value, "texture", true, who);
    out.normal_texture = decal_texture(value, "normalTexture", false, who);
    if (const tinygltf::Value* v = member(value, "opacity")) {
        const auto opacity = number(v);
        if (!opacity) fail(who + ".opacity must be a number in 0..1");
        out.decal.opacity = static_cast<float>(*opacity);
    }
    if (const tinygltf::Value* v = member(value, "angleFade")) {
        const auto start = v->IsArray() && v->ArrayLen() == 2 ? number(&v->Get(0)) : std::nullopt;
        const auto end = v->IsArray() && v->ArrayLen() == 2 ? number(&v->Get(1)) : std::nullopt;
        if (!start || !end) fail(who + ".angleFade must be 2 numbers ([start, end] in degrees)");
        out.decal.angle_fade = glm::vec2(static_cast<float>(*start), static_cast<float>(*end));
    }
    // The values' ranges are scene::Decal's own.
    if (const std::optional<std::string> problem = scene::decal_problem(out.decal)) fail(who + ": " + *problem);
    return out;
}

void Reader::read_light_shadows(const tinygltf::Value& extras, const std::string& who, scene::Light& light) const {
    if (!extras.IsObject()) return;
    if (const tinygltf::Value* v = member(extras, "shadows")) {
        const std::optional<scene::ShadowMode> mode =
            v->IsString() ? scene::shadow_mode_from_name(v->Get<std::string>()) : std::nullopt;
        if (!mode) fail(who + ".shadows must be \"none\", \"hard\" or \"soft\"");
        light.shadows = *mode;
    }
    const auto read = [&](const char* name, float& into, double low, double high, const char* range) {
        if (const tinygltf::Value* v = member(extras, name)) {
            const auto value = number(v);
            if (!value || !(*value >= low && *value <= high)) fail(who + "." + name + " must be a number " + range);
            into = static_cast<float>(*value);
        }
    };
    read("shadowStrength", light.shadow_strength, 0.0, 1.0, "in 0..1");
    read("shadowBias", light.shadow_bias, 0.0, 10.0, "in 0..10");
    read("shadowNormalBias", light.shadow_normal_bias, 0.0, 10.0, "in 0..10");
}

scene::ReflectionProbe Reader::read_probe(const tinygltf::Value& value, const std::string& who) const {
    if (!value.IsObject()) fail(who + " is not an object");
    scene::ReflectionProbe probe;
    if (const tinygltf::Value* v = member(value, "boxSize")) {
        const auto size = vec3(v);
        if (!size || size->x <= 0 || size->y <= 0 || size->z <= 0) {
            fail(who + ".boxSize must be 3 positive numbers");
        }
        probe.box_size = *size;
    }
    if (const tinygltf::Value* v = member(value, "centerOffset")) {
        const auto offset = vec3(v);
        if (!offset) fail(who + ".centerOffset must be 3 numbers");
        probe.center_offset = *offset;
    }
    if (const tinygltf::Value* v = member(value, "importance")) {
        const auto importance = integer(v);
        if (!importance) fail(who + ".importance must be an integer");
        probe.importance = static_cast<int>(*importance);
    }
    if (const tinygltf::Value* v = member(value, "blendDistance")) {
        const auto distance = number(v);
        if (!distance || *distance < 0) fail(who + ".blendDistance must be a number >= 0");
        probe.blend_distance = static_cast<float>(*distance);
    }
    if (const tinygltf::Value* v = member(value, "boxProjection")) {
        if (!v->IsBool()) fail(who + ".boxProjection must be true or false");
        probe.box_projection = v->Get<bool>();
    }
    if (const tinygltf::Value* v = member(value, "resolution")) {
        const auto resolution = integer(v);
        if (!resolution || *resolution < 0 || !scene::valid_probe_resolution(static_cast<std::uint32_t>(*resolution))) {
            fail(who + ".resolution must be a power of two from " + std::to_string(scene::kMinProbeResolution) +
                 " to " + std::to_string(scene::kMaxProbeResolution));
        }
        probe.resolution = static_cast<std::uint32_t>(*resolution);
    }
    const auto read_name = [&](const char* name, auto parse, auto& into, const char* choices) {
        if (const tinygltf::Value* v = member(value, name)) {
            const auto parsed = v->IsString() ? parse(v->Get<std::string>()) : std::nullopt;
            if (!parsed) fail(who + "." + name + " must be " + choices);
            into = *parsed;
        }
    };
    read_name("type", scene::probe_type_from_name, probe.type, "\"baked\" or \"realtime\"");
    read_name("refresh", scene::probe_refresh_from_name, probe.refresh, "\"onAwake\" or \"everyFrame\"");
    read_name("timeSlicing", scene::probe_time_slicing_from_name, probe.time_slicing,
              "\"allFacesAtOnce\", \"individualFaces\" or \"noTimeSlicing\"");
    return probe;
}

void Reader::apply_environment(const tinygltf::Value& extras, const std::string& who, glm::vec3& ambient,
                               float& intensity) {
    if (!extras.IsObject()) return;
    if (const tinygltf::Value* v = member(extras, "ambientSource")) {
        const std::string source = v->IsString() ? v->Get<std::string>() : std::string();
        if (source != "color" && source != "skybox") fail(who + ".ambientSource must be \"color\" or \"skybox\"");
        scene_.environment.ambient_from_sky = source == "skybox";
    }
    if (const tinygltf::Value* v = member(extras, "ambient")) {
        const auto colour = vec3(v);
        if (!colour) fail(who + ".ambient must be 3 numbers");
        ambient = *colour;
    }
    if (const tinygltf::Value* v = member(extras, "ambientIntensity")) {
        const auto k = number(v);
        if (!k || *k < 0) fail(who + ".ambientIntensity must be a number >= 0");
        intensity = static_cast<float>(*k);
    }
    if (const tinygltf::Value* v = member(extras, "reflectionIntensity")) {
        const auto k = number(v);
        if (!k || *k < 0) fail(who + ".reflectionIntensity must be a number >= 0");
        scene_.environment.reflection_intensity = static_cast<float>(*k);
    }
    if (const tinygltf::Value* sky = member(extras, "sky")) {
        if (!sky->IsObject()) fail(who + ".sky is not an object");
        const std::pair<const char*, glm::vec3*> colours[] = {{"zenith", &scene_.environment.sky_zenith},
                                                              {"horizon", &scene_.environment.sky_horizon},
                                                              {"ground", &scene_.environment.ground}};
        for (const auto& [key, target] : colours) {
            if (const tinygltf::Value* v = member(*sky, key)) {
                const auto colour = vec3(v);
                if (!colour) fail(who + ".sky." + key + " must be 3 numbers");
                *target = *colour;
            }
        }
    }
}

void Reader::load_environment() {
    glm::vec3 ambient = scene_.environment.ambient;
    float intensity = 1.0f;
    apply_environment(model_.asset.extras, "asset.extras", ambient, intensity);
    if (const int scene_index = selected_scene(); scene_index >= 0) {
        apply_environment(model_.scenes[static_cast<std::size_t>(scene_index)].extras,
                          "scene " + str(scene_index) + " extras", ambient, intensity);
    }
    // The intensity scales the ambient's source: the colour, or the sky's ambient.
    if (scene_.environment.ambient_from_sky) {
        scene_.environment.ambient = ambient;
        scene_.environment.sky_ambient_intensity = intensity;
    } else {
        scene_.environment.ambient = ambient * intensity;
    }
}

} // namespace engine::assets::gltf
