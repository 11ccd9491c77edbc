#include "editor/entity_fields.hpp"

#include <cmath>
#include <functional>
#include <map>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "builtin_scenes.hpp"
#include "engine/core/error.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/material.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/name.hpp"
#include "engine/scene/reflection_probe.hpp"
#include "engine/scene/transform.hpp"

namespace game::editor {
namespace {

using nlohmann::json;
using Problem = std::optional<std::string>;
using engine::scene::Camera;
using engine::scene::Decal;
using engine::scene::Light;
using engine::scene::Material;
using engine::scene::MeshRef;
using engine::scene::ReflectionProbe;
using engine::scene::Transform;

// Far beyond any scene here, near enough that a matrix built from it stays finite.
constexpr double kWorldLimit = 1.0e6;

std::string qualified(const FieldInfo& info) { return std::string(info.component) + "." + std::string(info.name); }

std::string shown(double value) {
    json v = value;
    return std::isnan(value) ? "NaN" : std::isinf(value) ? (value > 0 ? "inf" : "-inf") : v.dump();
}

// One number checked against the field's range.
Problem checked_number(const FieldInfo& info, const json& value, double& out) {
    if (!value.is_number()) return qualified(info) + " must be a number, got " + value.dump();
    const double x = value.get<double>();
    if (!std::isfinite(x)) return qualified(info) + " must be finite, got " + shown(x);
    if (info.type == FieldType::Integer && x != std::floor(x)) {
        return qualified(info) + " must be a whole number, got " + shown(x);
    }
    const bool below = info.min_exclusive ? x <= info.min : x < info.min;
    if (below || x > info.max) {
        return qualified(info) + " must be " + (info.min_exclusive ? "> " : ">= ") + shown(info.min) +
               " and <= " + shown(info.max) + ", got " + shown(x);
    }
    out = x;
    return std::nullopt;
}

// N numbers, each in the field's range.
template <int N>
Problem checked_numbers(const FieldInfo& info, const json& value, glm::vec<N, float>& out) {
    if (!value.is_array() || value.size() != N) {
        return qualified(info) + " must be an array of " + std::to_string(N) + " numbers, got " + value.dump();
    }
    glm::vec<N, float> result;
    for (int i = 0; i < N; ++i) {
        double x = 0.0;
        if (Problem problem = checked_number(info, value[i], x)) return problem;
        result[i] = static_cast<float>(x);
    }
    out = result;
    return std::nullopt;
}

template <int N>
json to_json(const glm::vec<N, float>& v) {
    json out = json::array();
    for (int i = 0; i < N; ++i) out.push_back(v[i]);
    return out;
}

// A field of component C: its description, how to read it and how to write it.
template <class C>
struct Field {
    FieldInfo info;
    std::function<json(const C&)> get;
    std::function<Problem(C&, const json&, const FieldInfo&)> set;
};

template <class C, class M>
Field<C> number(std::string_view component, std::string_view name, M C::*member, double min, double max,
                bool min_exclusive = false, FieldType type = FieldType::Number) {
    return {{component, name, type, min, max, min_exclusive, {}},
            [member](const C& c) { return json(c.*member); },
            [member](C& c, const json& v, const FieldInfo& info) -> Problem {
                double x = 0.0;
                if (Problem problem = checked_number(info, v, x)) return problem;
                c.*member = static_cast<M>(x);
                return std::nullopt;
            }};
}

template <class C>
Field<C> boolean(std::string_view component, std::string_view name, bool C::*member) {
    return {{component, name, FieldType::Bool},
            [member](const C& c) { return json(c.*member); },
            [member](C& c, const json& v, const FieldInfo& info) -> Problem {
                if (!v.is_boolean()) return qualified(info) + " must be true or false, got " + v.dump();
                c.*member = v.get<bool>();
                return std::nullopt;
            }};
}

template <class C, int N>
Field<C> vector(std::string_view component, std::string_view name, glm::vec<N, float> C::*member, double min,
                double max, FieldType type, bool min_exclusive = false) {
    return {{component, name, type, min, max, min_exclusive, {}},
            [member](const C& c) { return to_json(c.*member); },
            [member](C& c, const json& v, const FieldInfo& info) -> Problem {
                return checked_numbers<N>(info, v, c.*member);
            }};
}

// An enum by its names; `names[i]` is the value i.
template <class C, class E>
Field<C> choice(std::string_view component, std::string_view name, E C::*member, std::vector<std::string_view> names) {
    return {{component, name, FieldType::Choice, 0.0, 0.0, false, names},
            [member, names](const C& c) { return json(std::string(names[static_cast<std::size_t>(c.*member)])); },
            [member, names](C& c, const json& v, const FieldInfo& info) -> Problem {
                if (v.is_string()) {
                    for (std::size_t i = 0; i < names.size(); ++i) {
                        if (names[i] == v.get<std::string>()) {
                            c.*member = static_cast<E>(i);
                            return std::nullopt;
                        }
                    }
                }
                std::string known;
                for (std::string_view n : names) known += (known.empty() ? "" : ", ") + std::string(n);
                return qualified(info) + " must be one of " + known + ", got " + v.dump();
            }};
}

// A texture handle: an index of the world's textures, or null for none. The count is checked
// where the world is known (write_field).
template <class C>
Field<C> texture(std::string_view component, std::string_view name, engine::scene::TextureHandle C::*member) {
    return {{component, name, FieldType::Texture},
            [member](const C& c) { return (c.*member).valid() ? json((c.*member).id) : json(nullptr); },
            [member](C& c, const json& v, const FieldInfo& info) -> Problem {
                if (v.is_null()) {
                    c.*member = {};
                    return std::nullopt;
                }
                if (!v.is_number_unsigned())
                    return qualified(info) + " must be a texture index or null, got " + v.dump();
                c.*member = engine::scene::TextureHandle{v.get<std::uint32_t>()};
                return std::nullopt;
            }};
}

const std::vector<Field<engine::scene::Name>>& name_fields() {
    static const std::vector<Field<engine::scene::Name>> fields{
        {{"Name", "text", FieldType::Text},
         [](const engine::scene::Name& n) { return json(n.text); },
         [](engine::scene::Name& n, const json& v, const FieldInfo& info) -> Problem {
             if (!v.is_string()) return qualified(info) + " must be a string, got " + v.dump();
             n.text = v.get<std::string>();
             return std::nullopt;
         }}};
    return fields;
}

const std::vector<Field<Transform>>& transform_fields() {
    static const std::vector<Field<Transform>> fields{
        vector<Transform, 3>("Transform", "position", &Transform::position, -kWorldLimit, kWorldLimit, FieldType::Vec3),
        // glTF's order: [x, y, z, w]; normalised when written.
        {{"Transform", "rotation", FieldType::Quat, -1.0e3, 1.0e3},
         [](const Transform& t) {
             return json::array({t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w});
         },
         [](Transform& t, const json& v, const FieldInfo& info) -> Problem {
             glm::vec4 q;
             if (Problem problem = checked_numbers<4>(info, v, q)) return problem;
             if (glm::length(q) < 1.0e-6f) return qualified(info) + " must not be all zero, got " + v.dump();
             q = glm::normalize(q);
             t.rotation = glm::quat(q.w, q.x, q.y, q.z);
             return std::nullopt;
         }},
        // The same rotation as Euler angles in degrees (X, then Y, then Z, as glm's quat(vec3)).
        {{"Transform", "rotationDegrees", FieldType::Vec3, -3600.0, 3600.0},
         [](const Transform& t) { return to_json<3>(glm::degrees(glm::eulerAngles(t.rotation))); },
         [](Transform& t, const json& v, const FieldInfo& info) -> Problem {
             glm::vec3 degrees;
             if (Problem problem = checked_numbers<3>(info, v, degrees)) return problem;
             t.rotation = glm::quat(glm::radians(degrees));
             return std::nullopt;
         }},
        {{"Transform", "scale", FieldType::Vec3, -1.0e4, 1.0e4},
         [](const Transform& t) { return to_json<3>(t.scale); },
         [](Transform& t, const json& v, const FieldInfo& info) -> Problem {
             glm::vec3 scale;
             if (Problem problem = checked_numbers<3>(info, v, scale)) return problem;
             for (int i = 0; i < 3; ++i) {
                 // A zero scale makes the matrix singular: normals and bounds would be NaN.
                 if (std::abs(scale[i]) < 1.0e-6f) return qualified(info) + " must not be 0, got " + v.dump();
             }
             t.scale = scale;
             return std::nullopt;
         }},
    };
    return fields;
}

const std::vector<Field<MeshRef>>& mesh_fields() {
    static const std::vector<Field<MeshRef>> fields{
        boolean<MeshRef>("MeshRef", "castShadows", &MeshRef::cast_shadows),
        boolean<MeshRef>("MeshRef", "receiveShadows", &MeshRef::receive_shadows),
        boolean<MeshRef>("MeshRef", "receiveDecals", &MeshRef::receive_decals),
    };
    return fields;
}

const std::vector<Field<Material>>& material_fields() {
    static const std::vector<Field<Material>> fields{
        vector<Material, 4>("Material", "albedo", &Material::albedo, 0.0, 1.0, FieldType::Color4),
        texture<Material>("Material", "albedoTexture", &Material::albedo_texture),
        number<Material>("Material", "metallic", &Material::metallic, 0.0, 1.0),
        number<Material>("Material", "smoothness", &Material::smoothness, 0.0, 1.0),
        texture<Material>("Material", "normalMap", &Material::normal_map),
        number<Material>("Material", "normalScale", &Material::normal_scale, -10.0, 10.0),
        texture<Material>("Material", "occlusionMap", &Material::occlusion_map),
        number<Material>("Material", "occlusionStrength", &Material::occlusion_strength, 0.0, 1.0),
        vector<Material, 3>("Material", "emission", &Material::emission, 0.0, 1.0e3, FieldType::Color),
        texture<Material>("Material", "emissionMap", &Material::emission_map),
        choice<Material>("Material", "renderingMode", &Material::mode, {"opaque", "cutout", "fade", "transparent"}),
        number<Material>("Material", "alphaCutoff", &Material::alpha_cutoff, 0.0, 1.0),
        boolean<Material>("Material", "supportsDeferred", &Material::supports_deferred),
    };
    return fields;
}

const std::vector<Field<Light>>& light_fields() {
    static const std::vector<Field<Light>> fields{
        choice<Light>("Light", "type", &Light::type, {"directional", "point", "spot"}),
        vector<Light, 3>("Light", "color", &Light::color, 0.0, 1.0e3, FieldType::Color),
        number<Light>("Light", "intensity", &Light::intensity, 0.0, 1.0e4),
        number<Light>("Light", "range", &Light::range, 0.0, 1.0e4, true),
        number<Light>("Light", "spotAngle", &Light::spot_angle_degrees, 0.0, 179.0, true),
        choice<Light>("Light", "shadows", &Light::shadows, {"none", "hard", "soft"}),
        number<Light>("Light", "shadowStrength", &Light::shadow_strength, 0.0, 1.0),
        number<Light>("Light", "shadowBias", &Light::shadow_bias, 0.0, 10.0),
        number<Light>("Light", "shadowNormalBias", &Light::shadow_normal_bias, 0.0, 10.0),
    };
    return fields;
}

const std::vector<Field<ReflectionProbe>>& probe_fields() {
    using P = ReflectionProbe;
    static const std::vector<Field<P>> fields{
        vector<P, 3>("ReflectionProbe", "boxSize", &P::box_size, 0.0, kWorldLimit, FieldType::Vec3, true),
        vector<P, 3>("ReflectionProbe", "boxOffset", &P::center_offset, -kWorldLimit, kWorldLimit, FieldType::Vec3),
        number<P>("ReflectionProbe", "blendDistance", &P::blend_distance, 0.0, 1.0e3),
        number<P>("ReflectionProbe", "importance", &P::importance, 0.0, 1.0e6, false, FieldType::Integer),
        boolean<P>("ReflectionProbe", "boxProjection", &P::box_projection),
        {{"ReflectionProbe", "resolution", FieldType::Integer, 16.0, 2048.0},
         [](const P& p) { return json(p.resolution); },
         [](P& p, const json& v, const FieldInfo& info) -> Problem {
             double x = 0.0;
             if (Problem problem = checked_number(info, v, x)) return problem;
             const auto resolution = static_cast<std::uint32_t>(x);
             if ((resolution & (resolution - 1)) != 0) {
                 return qualified(info) + " must be a power of two, got " + v.dump();
             }
             p.resolution = resolution;
             return std::nullopt;
         }},
        choice<P>("ReflectionProbe", "type", &P::type, {"baked", "realtime"}),
        choice<P>("ReflectionProbe", "refresh", &P::refresh, {"onAwake", "everyFrame"}),
        choice<P>("ReflectionProbe", "timeSlicing", &P::time_slicing,
                  {"allFacesAtOnce", "individualFaces", "noTimeSlicing"}),
        number<P>("ReflectionProbe", "nearPlane", &P::near_plane, 0.0, 1.0e4, true),
        number<P>("ReflectionProbe", "farPlane", &P::far_plane, 0.0, 1.0e6, true),
    };
    return fields;
}

const std::vector<Field<Camera>>& camera_fields() {
    static const std::vector<Field<Camera>> fields{
        choice<Camera>("Camera", "path", &Camera::path, {"tier", "forward", "deferred"}),
        boolean<Camera>("Camera", "hdr", &Camera::hdr),
        number<Camera>("Camera", "fieldOfView", &Camera::fov_y_degrees, 0.0, 179.0, true),
        number<Camera>("Camera", "nearPlane", &Camera::near_plane, -1.0e6, 1.0e6),
        number<Camera>("Camera", "farPlane", &Camera::far_plane, -1.0e6, 1.0e7),
        boolean<Camera>("Camera", "orthographic", &Camera::orthographic),
        number<Camera>("Camera", "orthoSize", &Camera::ortho_size, 0.0, 1.0e6, true),
    };
    return fields;
}

const std::vector<Field<Decal>>& decal_fields() {
    static const std::vector<Field<Decal>> fields{
        vector<Decal, 4>("Decal", "color", &Decal::color, 0.0, 1.0, FieldType::Color4),
        texture<Decal>("Decal", "albedoTexture", &Decal::albedo_texture),
        texture<Decal>("Decal", "normalMap", &Decal::normal_map),
        number<Decal>("Decal", "opacity", &Decal::opacity, 0.0, 1.0),
        vector<Decal, 2>("Decal", "angleFade", &Decal::angle_fade, 0.0, 180.0, FieldType::Vec2),
    };
    return fields;
}

// A whole component's own rule, past each field's range (a far plane beyond the near one, ...).
Problem component_problem(const Camera& camera) { return engine::scene::camera_problem(camera); }
Problem component_problem(const Decal& decal) { return engine::scene::decal_problem(decal); }
Problem component_problem(const ReflectionProbe& probe) {
    if (probe.far_plane <= probe.near_plane) {
        return "ReflectionProbe.farPlane must be beyond nearPlane (" + shown(probe.near_plane) + "), got " +
               shown(probe.far_plane);
    }
    return std::nullopt;
}
template <class C>
Problem component_problem(const C&) {
    return std::nullopt;
}

// Texture fields must name one of the world's textures.
template <class C>
Problem texture_problem(const SceneWorld& world, const Field<C>& field, const C& component) {
    if (field.info.type != FieldType::Texture) return std::nullopt;
    const json index = field.get(component);
    if (index.is_null() || index.get<std::size_t>() < world.textures.size()) return std::nullopt;
    return qualified(field.info) + " names texture " + index.dump() + ", but the scene has " +
           std::to_string(world.textures.size());
}

template <class C>
const Field<C>* find_field(const std::vector<Field<C>>& fields, std::string_view name) {
    for (const Field<C>& field : fields) {
        if (field.info.name == name) return &field;
    }
    return nullptr;
}

// Calls fn(component pointer (null: the entity has none), its fields) for the named component.
template <class Fn>
auto with_component(SceneWorld& world, engine::ecs::Entity entity, std::string_view component, Fn&& fn) {
    auto& registry = world.registry;
    if (component == "Name") return fn(registry.try_get<engine::scene::Name>(entity), name_fields());
    if (component == "Transform") return fn(registry.try_get<Transform>(entity), transform_fields());
    if (component == "MeshRef") return fn(registry.try_get<MeshRef>(entity), mesh_fields());
    if (component == "Material") {
        const auto* ref = registry.try_get<engine::scene::MaterialRef>(entity);
        Material* material =
            ref && world.materials.contains(ref->material) ? &world.materials.get(ref->material) : nullptr;
        return fn(material, material_fields());
    }
    if (component == "Light") return fn(registry.try_get<Light>(entity), light_fields());
    if (component == "ReflectionProbe") return fn(registry.try_get<ReflectionProbe>(entity), probe_fields());
    if (component == "Camera") return fn(registry.try_get<Camera>(entity), camera_fields());
    if (component == "Decal") return fn(registry.try_get<Decal>(entity), decal_fields());
    throw engine::Error("editor: no component '" + std::string(component) + "'");
}

template <class C>
std::vector<FieldInfo> infos(const std::vector<Field<C>>& fields) {
    std::vector<FieldInfo> out;
    for (const Field<C>& field : fields) out.push_back(field.info);
    return out;
}

} // namespace

const std::vector<std::string_view>& component_names() {
    static const std::vector<std::string_view> names{"Name",  "Transform",       "MeshRef", "Material",
                                                     "Light", "ReflectionProbe", "Camera",  "Decal"};
    return names;
}

const std::vector<FieldInfo>& fields_of(std::string_view component) {
    static const std::map<std::string_view, std::vector<FieldInfo>> all{
        {"Name", infos(name_fields())},     {"Transform", infos(transform_fields())},
        {"MeshRef", infos(mesh_fields())},  {"Material", infos(material_fields())},
        {"Light", infos(light_fields())},   {"ReflectionProbe", infos(probe_fields())},
        {"Camera", infos(camera_fields())}, {"Decal", infos(decal_fields())}};
    static const std::vector<FieldInfo> none;
    const auto found = all.find(component);
    return found == all.end() ? none : found->second;
}

bool has_component(const SceneWorld& world, engine::ecs::Entity entity, std::string_view component) {
    try {
        return with_component(const_cast<SceneWorld&>(world), entity, component,
                              [](const auto* c, const auto&) { return c != nullptr; });
    } catch (const engine::Error&) {
        return false;
    }
}

nlohmann::json read_field(const SceneWorld& world, engine::ecs::Entity entity, std::string_view component,
                          std::string_view field) {
    // Reading changes nothing: the const_cast only shares with_component with write_field.
    return with_component(const_cast<SceneWorld&>(world), entity, component, [&](const auto* c, const auto& fields) {
        if (c == nullptr) throw engine::Error("editor: the entity has no " + std::string(component));
        const auto* found = find_field(fields, field);
        if (found == nullptr)
            throw engine::Error("editor: " + std::string(component) + " has no field '" + std::string(field) + "'");
        return found->get(*c);
    });
}

std::optional<std::string> write_field(SceneWorld& world, engine::ecs::Entity entity, std::string_view component,
                                       std::string_view field, const nlohmann::json& value) {
    if (fields_of(component).empty()) return "no component '" + std::string(component) + "'";
    return with_component(world, entity, component, [&](auto* c, const auto& fields) -> Problem {
        if (c == nullptr) return "the entity has no " + std::string(component);
        const auto* found = find_field(fields, field);
        if (found == nullptr) return std::string(component) + " has no field '" + std::string(field) + "'";
        auto edited = *c; // checked whole before it replaces the component
        if (Problem problem = found->set(edited, value, found->info)) return problem;
        if (Problem problem = texture_problem(world, *found, edited)) return problem;
        if (Problem problem = component_problem(edited)) return problem;
        *c = edited;
        return std::nullopt;
    });
}

} // namespace game::editor
