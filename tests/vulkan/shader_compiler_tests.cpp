// The glslang-library compiler and the shader folder watcher, without a device.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/vulkan/shader_compiler.hpp"
#include "expect_error.hpp"
#include "shader_test_files.hpp"

namespace engine::vulkan {
namespace {

namespace fs = std::filesystem;
using engine::testing::expect_error_containing;
using engine::testing::ScratchFolder;

constexpr std::uint32_t kSpirvMagic = 0x07230203u;

const std::string kGoodFragment = R"(#version 460
layout(location = 0) out vec4 out_color;
void main() { out_color = vec4(1.0, 0.5, 0.25, 1.0); }
)";

// A fragment shader that includes `header` (on line 3) and writes `colour`.
std::string including(const std::string& header, const std::string& colour = "vec4(1.0)") {
    return "#version 460\n#extension GL_GOOGLE_include_directive : require\n#include \"" + header +
           "\"\nlayout(location = 0) out vec4 c;\nvoid main() { c = " + colour + "; }\n";
}

std::vector<std::uint32_t> read_spirv(const fs::path& path) {
    std::ifstream file(path, std::ios::binary | std::ios::ate);
    std::vector<std::uint32_t> words(static_cast<std::size_t>(file.tellg()) / 4);
    file.seekg(0);
    file.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(words.size() * 4));
    return words;
}

TEST(ShaderCompiler, CompilesGoodSourceToSpirv) {
    ScratchFolder folder;
    folder.write("good.frag", kGoodFragment);
    const CompiledShader shader = compile_shader_file(folder.path(), "good.frag");
    ASSERT_GT(shader.spirv.size(), 5u);
    EXPECT_EQ(shader.spirv[0], kSpirvMagic);
    EXPECT_EQ(shader.spirv[1], 0x00010600u) << "SPIR-V 1.6, as --target-env vulkan1.3";
    EXPECT_TRUE(shader.includes.empty());
}

// The library compile mirrors the build's glslangValidator flags: same words for every shader.
TEST(ShaderCompiler, GivesTheBuildsSpirvForEveryProjectShader) {
    const fs::path sources = fs::path(ENGINE_SOURCE_DIR) / "shaders";
    int compared = 0;
    for (const auto& entry : fs::directory_iterator(sources)) {
        const std::string name = entry.path().filename().string();
        if (!is_shader_stage_file(name)) continue;
        const CompiledShader shader = compile_shader_file(sources, name, {ENGINE_SHADER_INCLUDE_DIR});
        EXPECT_EQ(shader.spirv, read_spirv(fs::path(ENGINE_SHADER_OUTPUT_DIR) / (name + ".spv"))) << name;
        ++compared;
    }
    EXPECT_GE(compared, 10);
}

TEST(ShaderCompiler, ABadSourceIsGlslangsMessageWithTheFileAndLine) {
    ScratchFolder folder;
    folder.write("bad.frag",
                 "#version 460\nlayout(location = 0) out vec4 out_color;\nvoid main() {\n"
                 "    out_color = vec4(undeclared_thing);\n}\n");
    expect_error_containing([&] { compile_shader_file(folder.path(), "bad.frag"); }, "shader bad.frag: ");
    expect_error_containing([&] { compile_shader_file(folder.path(), "bad.frag"); }, "bad.frag:4: 'undeclared_thing'");
}

TEST(ShaderCompiler, AnErrorInAnIncludedFileNamesThatFile) {
    ScratchFolder folder;
    folder.write("lib/helpers.glsl", "float helper() { return missing_value; }\n");
    folder.write("main.frag", including("lib/helpers.glsl", "vec4(helper())"));
    expect_error_containing([&] { compile_shader_file(folder.path(), "main.frag"); },
                            "lib/helpers.glsl:1: 'missing_value'");
}

TEST(ShaderCompiler, ResolvesNestedIncludesNextToTheIncludingFile) {
    ScratchFolder folder;
    folder.write("lib/outer.glsl", "#include \"inner.glsl\"\nfloat outer() { return inner() * 2.0; }\n");
    folder.write("lib/inner.glsl", "float inner() { return 0.25; }\n");
    folder.write("main.frag", including("lib/outer.glsl", "vec4(outer())"));
    const CompiledShader shader = compile_shader_file(folder.path(), "main.frag");
    EXPECT_EQ(shader.spirv.at(0), kSpirvMagic);
    EXPECT_EQ(shader.includes, (std::set<std::string>{"lib/inner.glsl", "lib/outer.glsl"}));
}

// The build's -I folders (the generated specialization_constants.h): after the shader folder, in
// order, confined to the folder each header is found in, and not among the shader's includes.
TEST(ShaderCompiler, LooksInTheIncludeFoldersForWhatTheShaderFolderLacks) {
    ScratchFolder outer;
    outer.write("shaders/main.frag", including("generated.h", "vec4(VALUE)"));
    outer.write("shaders/own.frag", including("own.h", "vec4(VALUE)"));
    outer.write("shaders/own.h", "#define VALUE 0.5\n");
    outer.write("first/generated.h", "#define VALUE 0.25\n");
    outer.write("second/generated.h", "#define VALUE not_compiled\n");
    outer.write("second/own.h", "#define VALUE not_compiled\n");
    outer.write("secret.h", "#define VALUE 1.0\n");
    outer.write("shaders/escape.frag", including("../secret.h", "vec4(VALUE)"));
    const fs::path shaders = outer.path() / "shaders";
    const std::vector<fs::path> dirs = {outer.path() / "first", outer.path() / "second"};
    const CompiledShader shader = compile_shader_file(shaders, "main.frag", dirs);
    EXPECT_EQ(shader.spirv.at(0), kSpirvMagic);
    EXPECT_TRUE(shader.includes.empty()) << "only the shader folder's files are its includes";
    EXPECT_EQ(compile_shader_file(shaders, "own.frag", dirs).includes, std::set<std::string>{"own.h"})
        << "the shader folder comes first";
    expect_error_containing([&] { compile_shader_file(shaders, "main.frag"); }, "cannot read 'generated.h'");
    expect_error_containing([&] { compile_shader_file(shaders, "escape.frag", {outer.path() / "first"}); },
                            "'../secret.h' is outside the shader folder");
}

TEST(ShaderCompiler, RefusesIncludesOutsideTheShaderFolder) {
    ScratchFolder outer;
    outer.write("secret.glsl", "float secret() { return 1.0; }\n");
    outer.write("shaders/escape.frag", including("../secret.glsl"));
    outer.write("shaders/absolute.frag", including((outer.path() / "secret.glsl").string()));
    const fs::path shaders = outer.path() / "shaders";
    fs::create_symlink(outer.path() / "secret.glsl", shaders / "link.glsl");
    outer.write("shaders/linked.frag", including("link.glsl"));
    expect_error_containing([&] { compile_shader_file(shaders, "escape.frag"); },
                            "'../secret.glsl' is outside the shader folder");
    expect_error_containing([&] { compile_shader_file(shaders, "absolute.frag"); }, "absolute include paths");
    expect_error_containing([&] { compile_shader_file(shaders, "linked.frag"); },
                            "'link.glsl' is outside the shader folder");
    expect_error_containing([&] { compile_shader_file(shaders, "../secret.glsl"); }, "not a shader stage");
}

TEST(ShaderCompiler, MissingFilesAndFoldersAreClearErrors) {
    ScratchFolder folder;
    folder.write("needs.frag", including("nowhere.glsl"));
    expect_error_containing([&] { compile_shader_file(folder.path(), "needs.frag"); }, "cannot read 'nowhere.glsl'");
    expect_error_containing([&] { compile_shader_file(folder.path(), "absent.frag"); }, "cannot read");
    expect_error_containing([&] { compile_shader_file(folder.path() / "nope", "a.frag"); }, "does not exist");
    expect_error_containing([&] { ShaderWatcher watcher(folder.path() / "nope"); }, "not a folder");
}

// A folder where common.glsl reaches a.frag directly and c.vert through nested.glsl; b.frag
// includes nothing.
struct WatchedFolder {
    ScratchFolder folder;
    WatchedFolder() {
        folder.write("common.glsl", "vec4 tint() { return vec4(0.5); }\n");
        folder.write("nested.glsl", "#include \"common.glsl\"\n");
        folder.write("a.frag", including("common.glsl", "tint()"));
        folder.write("b.frag", kGoodFragment);
        folder.write("c.vert",
                     "#version 460\n#extension GL_GOOGLE_include_directive : require\n"
                     "#include \"nested.glsl\"\nvoid main() { gl_Position = tint(); }\n");
    }
};

std::set<std::string> names(const ShaderWatcher::Update& update) {
    std::set<std::string> result;
    for (const auto& [name, code] : update.shaders) {
        EXPECT_EQ(code.at(0), kSpirvMagic) << name;
        result.insert(name);
    }
    return result;
}

TEST(ShaderWatcher, NothingChangedIsNoUpdate) {
    WatchedFolder watched;
    ShaderWatcher watcher(watched.folder.path());
    EXPECT_FALSE(watcher.poll());
    watched.folder.write("notes.txt", "not a shader, included by none");
    EXPECT_FALSE(watcher.poll()) << "a file no stage includes changes nothing";
}

TEST(ShaderWatcher, AChangedStageIsRecompiledAlone) {
    WatchedFolder watched;
    ShaderWatcher watcher(watched.folder.path());
    watched.folder.write("b.frag", kGoodFragment + "// edited\n");
    const auto update = watcher.poll();
    ASSERT_TRUE(update);
    EXPECT_EQ(update->error, "");
    EXPECT_EQ(names(*update), (std::set<std::string>{"b.frag"}));
    watcher.accept();
    EXPECT_FALSE(watcher.poll());
}

TEST(ShaderWatcher, AChangedIncludeRecompilesEveryStageThatIncludesIt) {
    WatchedFolder watched;
    ShaderWatcher watcher(watched.folder.path());
    watched.folder.write("common.glsl", "vec4 tint() { return vec4(0.25); }\n");
    auto update = watcher.poll();
    ASSERT_TRUE(update);
    EXPECT_EQ(names(*update), (std::set<std::string>{"a.frag", "c.vert"}));
    watcher.accept();
    // Now the includes are known: the nested one alone reaches c.vert only.
    watched.folder.write("nested.glsl", "#include \"common.glsl\"\n// edited\n");
    update = watcher.poll();
    ASSERT_TRUE(update);
    EXPECT_EQ(names(*update), (std::set<std::string>{"c.vert"}));
}

TEST(ShaderWatcher, AFailedUpdateSwapsNothingAndKeepsItsChangesPending) {
    WatchedFolder watched;
    ShaderWatcher watcher(watched.folder.path());
    watched.folder.write("a.frag", watched.folder.read("a.frag") + "// edited, still good\n");
    watched.folder.write("b.frag", "#version 460\nvoid main() { this is not glsl }\n");
    auto update = watcher.poll();
    ASSERT_TRUE(update);
    EXPECT_TRUE(update->shaders.empty()) << "all or nothing";
    EXPECT_NE(update->error.find("shader b.frag: "), std::string::npos) << update->error;
    EXPECT_NE(update->error.find("b.frag:2:"), std::string::npos) << update->error;
    EXPECT_EQ(update->error.find("shader a.frag"), std::string::npos) << update->error;
    // Not accepted; fixing b.frag brings a.frag's change along.
    watched.folder.write("b.frag", kGoodFragment);
    update = watcher.poll();
    ASSERT_TRUE(update);
    EXPECT_EQ(update->error, "");
    EXPECT_EQ(names(*update), (std::set<std::string>{"a.frag", "b.frag"}));
}

} // namespace
} // namespace engine::vulkan
