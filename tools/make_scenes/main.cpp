// make-scenes: writes every stored built-in scene (all but peer) as glTF, NAME.gltf + NAME.bin, into
// assets/scenes of the repository or into the folder given. Run it after changing a scene in
// game/builtin_scenes.cpp; the scene tests fail while the committed files differ from the code.
// Exit codes: 0 written, 2 bad flags or a scene that cannot be written (message on stderr).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include "builtin_scenes.hpp"
#include "engine/assets/gltf_writer.hpp"
#include "engine/core/error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"Writes the built-in scenes to glTF files (assets/scenes)", "make-scenes"};
    std::string output = std::filesystem::path(game::builtin_scene_file("demo")).parent_path().string();
    std::vector<std::string> only;
    app.add_option("output", output, "Folder to write NAME.gltf and NAME.bin into")->capture_default_str();
    app.add_option("--scene", only, "Write only these scenes (default: every stored one)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        const int code = app.exit(error);
        return code == 0 ? 0 : 2;
    }

    try {
        std::error_code failed;
        std::filesystem::create_directories(output, failed);
        if (failed) throw engine::Error(output, "cannot create the folder (" + failed.message() + ")");
        const std::vector<std::string> names = only.empty() ? game::stored_scene_names() : only;
        const std::vector<std::string> stored = game::stored_scene_names();
        for (const std::string& name : names) {
            if (std::find(stored.begin(), stored.end(), name) == stored.end()) {
                throw engine::Error("--scene " + name, "not a stored built-in scene (peer is built at load time)");
            }
            const engine::assets::SceneAsset scene = game::build_builtin_scene(name);
            const std::string path = (std::filesystem::path(output) / (name + ".gltf")).string();
            engine::assets::write_gltf(scene, path);
            std::printf("make-scenes: wrote %s (%zu nodes, %zu meshes, %zu materials)\n", path.c_str(),
                        scene.nodes.size(), scene.meshes.size(), scene.materials.size());
        }
        return 0;
    } catch (const engine::Error& error) {
        std::fprintf(stderr, "make-scenes: %s\n", error.what());
        return 2;
    }
}
