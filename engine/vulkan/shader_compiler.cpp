// The only translation unit that includes glslang.
#include "engine/vulkan/shader_compiler.hpp"

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>
#include <system_error>
#include <utility>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include "engine/core/error.hpp"

namespace engine::vulkan {
namespace fs = std::filesystem;
namespace {

// glslang's process-wide tables, set up once and torn down at exit.
struct GlslangProcess {
    GlslangProcess() { glslang::InitializeProcess(); }
    ~GlslangProcess() { glslang::FinalizeProcess(); }
};

void ensure_glslang() { static const GlslangProcess process; }

std::optional<EShLanguage> stage_of(const std::string& file_name) {
    const std::string extension = fs::path(file_name).extension().string();
    if (extension == ".vert") return EShLangVertex;
    if (extension == ".frag") return EShLangFragment;
    if (extension == ".comp") return EShLangCompute;
    return std::nullopt;
}

std::optional<std::string> read_file(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) return std::nullopt;
    std::ostringstream content;
    content << file.rdbuf();
    if (file.bad()) return std::nullopt;
    return std::move(content).str();
}

std::string trimmed(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '\r')) text.pop_back();
    return text;
}

// `path` (made absolute and free of links) relative to `root`, or nullopt when it lies outside.
std::optional<fs::path> inside(const fs::path& root, const fs::path& path) {
    std::error_code error;
    const fs::path resolved = fs::weakly_canonical(path, error);
    if (error) return std::nullopt;
    const fs::path relative = resolved.lexically_relative(root);
    if (relative.empty() || *relative.begin() == "..") return std::nullopt;
    return relative;
}

// Resolves #include "name" next to the including file, confined to the shader folder, then in the
// include folders, as glslangValidator's -I folders. Failures go back to glslang as an empty header
// name plus the reason, which it reports at the #include line.
class FolderIncluder final : public glslang::TShader::Includer {
public:
    FolderIncluder(fs::path root, std::vector<fs::path> include_dirs)
        : root_(std::move(root)), include_dirs_(std::move(include_dirs)) {}

    IncludeResult* includeLocal(const char* header, const char* includer, std::size_t) override {
        const fs::path requested(header);
        if (requested.is_absolute()) return fail_local(header, "absolute include paths are not allowed");
        const fs::path from = fs::path(includer ? includer : "").parent_path();
        const std::optional<fs::path> relative = inside(root_, root_ / from / requested);
        std::error_code error;
        if (relative && fs::exists(root_ / *relative, error)) {
            std::optional<std::string> content = read_file(root_ / *relative);
            if (!content)
                return fail_local(header, "cannot read '" + relative->generic_string() + "' in " + root_.string());
            includes_.insert(relative->generic_string());
            return result(relative->generic_string(), std::move(*content));
        }
        // Named by its whole path: it is no file of the shader folder (and a message shows where it is).
        for (const fs::path& dir : include_dirs_) {
            const std::optional<fs::path> in_dir = inside(dir, dir / requested);
            if (!in_dir || !fs::exists(dir / *in_dir, error)) continue;
            std::optional<std::string> content = read_file(dir / *in_dir);
            if (!content) return fail_local(header, "cannot read '" + (dir / *in_dir).string() + "'");
            return result((dir / *in_dir).generic_string(), std::move(*content));
        }
        if (!relative) {
            return fail_local(header,
                              "'" + requested.generic_string() + "' is outside the shader folder " + root_.string());
        }
        return fail_local(header, "cannot read '" + relative->generic_string() + "' in " + root_.string());
    }
    // glslang asks here for <name> includes, and again for "name" ones that includeLocal refused
    // (the second answer is the one it reports, so it repeats the first). No system folders exist.
    IncludeResult* includeSystem(const char* header, const char*, std::size_t) override {
        if (const auto refused = local_failures_.find(header); refused != local_failures_.end()) {
            return fail(refused->second);
        }
        return fail(std::string("<") + header + "> includes are not supported; use \"" + header + "\"");
    }
    void releaseInclude(IncludeResult* result) override { delete result; }

    std::set<std::string> take_includes() { return std::move(includes_); }

private:
    IncludeResult* result(const std::string& name, std::string content) {
        auto& stored = contents_.emplace_back(std::make_unique<std::string>(std::move(content)));
        return new IncludeResult(name, stored->data(), stored->size(), nullptr);
    }
    IncludeResult* fail_local(const std::string& header, std::string reason) {
        local_failures_[header] = reason;
        return fail(std::move(reason));
    }
    IncludeResult* fail(std::string reason) {
        auto& stored = contents_.emplace_back(std::make_unique<std::string>(std::move(reason)));
        return new IncludeResult("", stored->data(), stored->size(), nullptr);
    }

    fs::path root_;
    std::vector<fs::path> include_dirs_;
    std::set<std::string> includes_;
    std::map<std::string, std::string> local_failures_;  // header -> why includeLocal refused it
    std::vector<std::unique_ptr<std::string>> contents_; // alive until the compile is done
};

} // namespace

bool is_shader_stage_file(const std::string& file_name) { return stage_of(file_name).has_value(); }

CompiledShader compile_shader_file(const fs::path& source_dir, const std::string& file_name,
                                   const std::vector<fs::path>& include_dirs) {
    const std::string where = "shader " + file_name;
    const std::optional<EShLanguage> stage = stage_of(file_name);
    if (!stage) throw Error(where, "not a shader stage (expected .vert, .frag or .comp)");
    std::error_code error;
    const fs::path root = fs::canonical(source_dir, error);
    if (error || !fs::is_directory(root, error))
        throw Error(where, "the shader folder " + source_dir.string() + " does not exist");
    const std::optional<fs::path> relative = inside(root, root / file_name);
    if (!relative) throw Error(where, "outside the shader folder " + root.string());
    const std::optional<std::string> source = read_file(root / *relative);
    if (!source) throw Error(where, "cannot read " + (root / *relative).string());

    ensure_glslang();
    // What glslangValidator -V --target-env vulkan1.3 does: Vulkan 1.3 semantics, SPIR-V 1.6.
    glslang::TShader shader(*stage);
    const char* text = source->c_str();
    const int length = static_cast<int>(source->size());
    const char* name = file_name.c_str();
    shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, *stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
    const auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
    std::vector<fs::path> dirs;
    for (const fs::path& dir : include_dirs) {
        const fs::path resolved = fs::weakly_canonical(dir, error);
        if (!error) dirs.push_back(resolved);
    }
    FolderIncluder includer(root, std::move(dirs));
    if (!shader.parse(GetDefaultResources(), 100, false, messages, includer)) {
        throw Error(where, trimmed(shader.getInfoLog()));
    }
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) throw Error(where, trimmed(program.getInfoLog()));

    CompiledShader compiled;
    spv::SpvBuildLogger logger;
    glslang::GlslangToSpv(*program.getIntermediate(*stage), compiled.spirv, &logger);
    if (compiled.spirv.empty()) throw Error(where, "glslang produced no SPIR-V: " + trimmed(logger.getAllMessages()));
    compiled.includes = includer.take_includes();
    return compiled;
}

ShaderWatcher::ShaderWatcher(fs::path source_dir, std::vector<fs::path> include_dirs)
    : source_dir_(std::move(source_dir)), include_dirs_(std::move(include_dirs)) {
    std::error_code error;
    if (!fs::is_directory(source_dir_, error)) {
        throw Error("watch shaders " + source_dir_.string(), "not a folder");
    }
    stamps_ = snapshot();
}

std::map<std::string, ShaderWatcher::FileStamp> ShaderWatcher::snapshot() const {
    std::map<std::string, FileStamp> stamps;
    std::error_code error;
    // Errors (a file removed mid-scan, a folder gone) end the scan early; the next poll sees the rest.
    for (fs::recursive_directory_iterator it(source_dir_, error), end; !error && it != end; it.increment(error)) {
        const std::string file = it->path().filename().string();
        if (file.empty() || file.front() == '.' || file.back() == '~') continue; // editors' backup and swap files
        std::error_code stat_error;
        if (!it->is_regular_file(stat_error)) continue;
        FileStamp stamp{it->last_write_time(stat_error), it->file_size(stat_error)};
        if (stat_error) continue;
        stamps.emplace(it->path().lexically_relative(source_dir_).generic_string(), stamp);
    }
    return stamps;
}

std::optional<ShaderWatcher::Update> ShaderWatcher::poll() {
    std::map<std::string, FileStamp> now = snapshot();
    if (now == stamps_) return std::nullopt;
    std::set<std::string> changed;
    for (const auto& [file, stamp] : now) {
        const auto before = stamps_.find(file);
        if (before == stamps_.end() || !(before->second == stamp)) changed.insert(file);
    }
    for (const auto& [file, stamp] : stamps_) {
        if (!now.contains(file)) changed.insert(file);
    }
    stamps_ = std::move(now);

    // Stages are the folder's own .vert/.frag/.comp files, as in the build.
    std::set<std::string> stages;
    for (const auto& [file, stamp] : stamps_) {
        if (file.find('/') == std::string::npos && is_shader_stage_file(file)) stages.insert(file);
    }
    std::erase_if(pending_, [&](const std::string& s) { return !stages.contains(s); }); // deleted since
    const auto includes_a_change = [&](const std::set<std::string>& includes) {
        for (const std::string& file : changed) {
            if (includes.contains(file)) return true;
        }
        return false;
    };
    const bool header_changed =
        std::any_of(changed.begin(), changed.end(), [&](const std::string& file) { return !stages.contains(file); });

    Update update;
    for (const std::string& stage : stages) {
        const auto known = includes_.find(stage);
        const bool affected = pending_.contains(stage) || changed.contains(stage) ||
                              (known != includes_.end() && includes_a_change(known->second));
        // A stage never compiled here may include the changed file: compile it to find out.
        const bool maybe_affected = header_changed && known == includes_.end();
        if (!affected && !maybe_affected) continue;
        try {
            CompiledShader compiled = compile_shader_file(source_dir_, stage, include_dirs_);
            includes_[stage] = compiled.includes;
            if (affected || includes_a_change(compiled.includes)) {
                pending_.insert(stage);
                update.shaders.emplace(stage, std::move(compiled.spirv));
            }
        } catch (const Error& error) {
            pending_.insert(stage);
            if (!update.error.empty()) update.error += '\n';
            update.error += error.what();
        }
    }
    if (!update.error.empty()) update.shaders.clear();                       // all or nothing
    if (update.error.empty() && update.shaders.empty()) return std::nullopt; // nothing a stage uses changed
    return update;
}

void ShaderWatcher::accept() { pending_.clear(); }

} // namespace engine::vulkan
