#include "engine/core/data_paths.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include "engine/core/error.hpp"

#ifndef ENGINE_VERSION
#error "ENGINE_VERSION (CMake's project VERSION) must be defined"
#endif

namespace engine {

std::filesystem::path executable_dir() {
    std::error_code error;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) throw Error("/proc/self/exe", "cannot find the running executable (" + error.message() + ")");
    return exe.parent_path();
}

std::filesystem::path data_dir() {
    if (const char* env = std::getenv("ENGINE_DATA_DIR"); env && *env) {
        const std::filesystem::path dir(env);
        std::error_code error;
        if (!std::filesystem::is_directory(dir, error)) throw Error("ENGINE_DATA_DIR=" + dir.string(), "not a folder");
        return dir;
    }
    const std::filesystem::path start = executable_dir();
    for (std::filesystem::path dir = start;; dir = dir.parent_path()) {
        const std::filesystem::path candidate = dir / kDataFolder;
        std::error_code error;
        if (std::filesystem::is_directory(candidate, error)) return candidate;
        if (dir == dir.root_path() || dir.empty()) break;
    }
    throw Error(start.string(), "no " + std::string(kDataFolder) +
                                    " folder here or in a parent (the engine's shaders and assets; set "
                                    "ENGINE_DATA_DIR to the folder that holds them)");
}

std::filesystem::path data_path(std::string_view relative) { return data_dir() / relative; }

std::string_view version() { return ENGINE_VERSION; }

} // namespace engine
