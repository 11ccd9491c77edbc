#pragma once
// SceneAsset: what a scene file holds, decoded into plain data the engine understands, before
// anything enters the ECS. The glTF loader (gltf_loader.hpp) produces it; instantiate_scene
// (scene_instantiate.hpp) turns it into entities; the scene writer (tools/) produces files from it.
// Indices refer to positions in the vectors here; -1 / kNone means "none".
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/ext/quaternion_float.hpp>
#include <glm/vec3.hpp>

#include "engine/assets/image_io.hpp"
#include "engine/assets/texture_compression.hpp"
#include "engine/geometry/mesh_data.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/decal.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/material.hpp"
#include "engine/scene/reflection_probe.hpp"

namespace engine::assets {

inline constexpr std::uint32_t kNone = 0xFFFFFFFFu;

enum class TextureWrap : std::uint8_t { Repeat, ClampToEdge, MirroredRepeat };
enum class TextureFilter : std::uint8_t { Nearest, Linear };

struct TextureAsset {
    std::string name;
    std::vector<RgbaImage> mips; // mips[0] is the full image; each next level halves (>= 1x1)
    bool srgb = true;            // colour data (albedo, emission); false for normal/occlusion maps
    TextureWrap wrap_u = TextureWrap::Repeat;
    TextureWrap wrap_v = TextureWrap::Repeat;
    TextureFilter mag_filter = TextureFilter::Linear;
    TextureFilter min_filter = TextureFilter::Linear;
    bool mipmaps = true;
    // How the device stores it (texture_compression.hpp): None keeps RGBA8; a BCn format is made at
    // upload where the device samples it (textureCompressionBC), RGBA8 elsewhere. A BC5 normal map
    // holds x and y only: the shaders rebuild z.
    TextureCompression compression = TextureCompression::None;
    // Once the backend holds a texture nothing in the engine reads its pixels again (the GPU
    // samples its own copy; a scene reload decodes the file again), so TextureLibrary::
    // release_pixels frees them unless this is set: for whoever reads them after the upload
    // (a tool writing the world out, a test comparing them).
    bool keep_pixels = false;
    // Set by release_pixels: every mip's pixels are gone; its width and height stay.
    bool pixels_released = false;
};

// One drawable piece: a glTF primitive (triangles) with its material. A node's mesh is a list of these.
struct MeshAsset {
    geometry::MeshData data;
    std::uint32_t material = kNone; // index into SceneAsset::materials; kNone = the default material
};

struct NodeAsset {
    std::string name;
    std::uint32_t parent = kNone;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    std::vector<std::uint32_t> meshes;           // indices into SceneAsset::meshes
    std::optional<scene::Light> light;           // KHR_lights_punctual
    std::optional<scene::Camera> camera;         // glTF camera
    std::optional<scene::ReflectionProbe> probe; // our extras (assets/README.md)
    // A deferred decal projected from the node's unit box (our extras.decal); its texture handles
    // index SceneAsset::textures, as scene::Material's do.
    std::optional<scene::Decal> decal;
    // The renderer's switches for the node's meshes (extras.castShadows / receiveShadows /
    // receiveDecals).
    bool cast_shadows = true;
    bool receive_shadows = true;
    bool receive_decals = true;
};

// Scene-wide lighting from our extras (assets/README.md).
struct EnvironmentAsset {
    glm::vec3 ambient{0.2f}; // colour times intensity
    glm::vec3 sky_zenith{0.25f, 0.45f, 0.85f};
    glm::vec3 sky_horizon{0.75f, 0.8f, 0.9f};
    glm::vec3 ground{0.3f, 0.28f, 0.25f};
    float reflection_intensity = 1.0f; // the sky's reflection on surfaces (Unity: environment reflections)
    // Unity's ambient source: "skybox" takes the ambient from the sky (times its intensity),
    // "color" (false) is `ambient`.
    bool ambient_from_sky = false;
    float sky_ambient_intensity = 1.0f;
};

struct SceneAsset {
    std::string source; // the file it came from
    std::vector<MeshAsset> meshes;
    std::vector<scene::Material> materials; // texture handles index `textures`
    std::vector<TextureAsset> textures;
    std::vector<NodeAsset> nodes; // parents come before children
    EnvironmentAsset environment;
    std::vector<std::string> notes; // what the loader dropped or approximated, one line each, for tools to show
};

} // namespace engine::assets
