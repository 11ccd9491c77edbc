#include "engine/assets/gltf_loader.hpp"

// tinygltf's implementation is compiled in this file only (engine/assets/gltf/reader.hpp says
// which of its parts are switched off, and why).
#define TINYGLTF_IMPLEMENTATION
#include "engine/assets/gltf/reader.hpp"

namespace engine::assets {

SceneAsset load_gltf(const std::string& path, const GltfLimits& limits) {
    try {
        return gltf::Reader(path, limits).read();
    } catch (const Error&) {
        throw;
    } catch (const gltf::MissingData& missing) {
        throw Error(path, missing.what);
    } catch (const std::bad_alloc&) {
        throw Error(path, "ran out of memory while loading");
    } catch (const std::exception& error) {
        throw Error(path, std::string("cannot be loaded: ") + error.what());
    }
}

} // namespace engine::assets
