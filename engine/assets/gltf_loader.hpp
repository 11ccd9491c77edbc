#pragma once
// glTF 2.0 scenes (.gltf with its .bin and images, or .glb) -> SceneAsset.
//
// The loader treats every file as untrusted: a file it cannot read safely is refused with an
// engine::Error whose message starts with the path and names the object and the problem, e.g.
// "scenes/Duck.gltf: accessor 3 reads past the end of bufferView 1 (needs 4800 bytes, the view has 4000)".
// It never reads outside a buffer, never follows a URI out of the asset's folder, and caps what a
// file may make it allocate (GltfLimits). A node listed as the child of several parents is copied
// under each (glTF forbids it, but sample files use it for instances); a node loop is refused.
// What it drops or approximates on the way (points and lines, skins, a second UV set, ...) is listed
// in SceneAsset::notes.
//
// Supported: KHR_draco_mesh_compression, KHR_mesh_quantization, KHR_lights_punctual,
// KHR_materials_emissive_strength, and our extras (engine/assets/README.md, "Our glTF extras").
// A file that requires any other extension is refused.
#include <cstdint>
#include <string>

#include "engine/assets/scene_asset.hpp"

namespace engine::assets {

// Ceilings on what one file may cost. The defaults suit scenes for this engine; tests lower them.
struct GltfLimits {
    std::uint64_t max_file_bytes = 512ull << 20;      // any one file read: the .gltf/.glb, a .bin, an image
    std::uint64_t max_resource_bytes = 1024ull << 20; // all files read for one scene together
    std::uint64_t max_vertex_bytes = 512ull << 20;    // decoded vertices (48 B each) + indices (4 B each)
    std::uint64_t max_texture_bytes = 1024ull << 20;  // decoded texture pixels, mip levels included
    std::uint32_t max_json_depth = 64;                // nesting of JSON arrays/objects
    std::uint64_t max_json_values = 10'000'000;       // JSON values (each costs tens of bytes once parsed)
    std::uint32_t max_nodes = 1u << 18;               // nodes, after copying shared ones under each parent
};

// Loads the default scene of the file (or scene 0, or, without scenes, every root node). Meshes and
// materials are loaded whether a node uses them or not; textures are decoded only when a material
// uses them. Throws engine::Error as described above.
SceneAsset load_gltf(const std::string& path, const GltfLimits& limits = {});

} // namespace engine::assets
