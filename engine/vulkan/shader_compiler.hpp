#pragma once
// GLSL -> SPIR-V at run time with the glslang library (Debian's glslang-dev), the same way the build
// runs glslangValidator (-V --target-env vulkan1.3 -I<shaders> -I<generated>), and the watcher that shader hot
// reload polls. Neither Vulkan nor glslang headers appear here: glslang stays in shader_compiler.cpp,
// so this library (engine_shader_compiler) and its tests need no device.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace engine::vulkan {

struct CompiledShader {
    std::vector<std::uint32_t> spirv;
    // Every file of the shader folder it included, directly or not, relative to the folder (the
    // include folders' headers are not listed: the build writes them, no one edits them).
    std::set<std::string> includes;
};

// Compiles `<source_dir>/<file_name>`; the stage follows the extension (.vert, .frag, .comp).
// #include "x.glsl" resolves next to the including file and must stay inside source_dir (absolute
// paths, `..` out of it and links pointing outside are refused); a header not found there is looked
// for in `include_dirs`, in order, and must stay inside the one it is found in (the build's
// generated headers: specialization_constants.h, default_shader_include_dir()). Throws
// engine::Error starting with "shader <file_name>: " followed by glslang's own log (file names and
// lines) on any failure.
CompiledShader compile_shader_file(const std::filesystem::path& source_dir, const std::string& file_name,
                                   const std::vector<std::filesystem::path>& include_dirs = {});

// True for the files the build compiles (a shader stage): .vert, .frag, .comp.
bool is_shader_stage_file(const std::string& file_name);

// Watches a GLSL folder by polling file modification times and sizes (no thread, no OS hooks; a
// poll of ~20 files is a few stat calls). A change to a stage file recompiles it; a change to any
// other file (an included .glsl) recompiles every stage that included it in its last compile,
// and every stage not compiled here yet (its includes are unknown until then).
class ShaderWatcher {
public:
    // Takes the first snapshot; nothing is compiled until a file changes. Throws engine::Error
    // when `source_dir` is not a folder. `include_dirs`: compile_shader_file's, not watched (their
    // headers change with a build, which rebuilds the program that reads their ids too).
    explicit ShaderWatcher(std::filesystem::path source_dir, std::vector<std::filesystem::path> include_dirs = {});

    struct Update {
        std::map<std::string, std::vector<std::uint32_t>> shaders; // stage file name -> SPIR-V; empty on error
        std::string error; // empty, or every failing shader's message (glslang's text)
    };
    // nullopt when no file changed since the last poll. Otherwise every affected stage is compiled,
    // together with those still pending from an update that was not accepted: the update is
    // all-or-nothing (any error -> no shaders), so a fix to one file never drops another's change.
    std::optional<Update> poll();
    // The caller swapped the last update's shaders in: they are no longer pending.
    void accept();

    const std::filesystem::path& source_dir() const { return source_dir_; }

private:
    struct FileStamp {
        std::filesystem::file_time_type modified;
        std::uintmax_t size = 0;
        bool operator==(const FileStamp&) const = default;
    };
    std::map<std::string, FileStamp> snapshot() const;

    std::filesystem::path source_dir_;
    std::vector<std::filesystem::path> include_dirs_;
    std::map<std::string, FileStamp> stamps_;
    std::map<std::string, std::set<std::string>> includes_; // stage -> includes of its last good compile
    std::set<std::string> pending_;                         // stages changed but not swapped in yet
};

} // namespace engine::vulkan
