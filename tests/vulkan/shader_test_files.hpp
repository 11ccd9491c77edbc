#pragma once
// Scratch shader folders for the hot-reload tests: a fresh temporary folder per test, files written
// with a modification time that always moves forward (two writes within one clock tick must still
// look like a change to a watcher that compares times and sizes).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

namespace engine::testing {

class ScratchFolder {
public:
    ScratchFolder() {
        const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("engine-" + std::string(test->test_suite_name()) + "-" + test->name() + "-" +
                 std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
        std::filesystem::create_directories(path_);
    }
    ~ScratchFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;

    const std::filesystem::path& path() const { return path_; }

    void write(const std::string& name, const std::string& content) {
        const std::filesystem::path file = path_ / name;
        std::filesystem::create_directories(file.parent_path());
        {
            std::ofstream out(file, std::ios::binary | std::ios::trunc);
            out << content;
            ASSERT_TRUE(out.good()) << "cannot write " << file;
        }
        ++writes_;
        std::filesystem::last_write_time(file,
                                         std::filesystem::file_time_type::clock::now() + std::chrono::seconds(writes_));
    }

    std::string read(const std::string& name) const {
        std::ifstream in(path_ / name, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    // Copies every file of `source` (not recursive) into this folder.
    void copy_files_from(const std::filesystem::path& source) {
        for (const auto& entry : std::filesystem::directory_iterator(source)) {
            if (entry.is_regular_file()) std::filesystem::copy_file(entry.path(), path_ / entry.path().filename());
        }
    }

private:
    std::filesystem::path path_;
    int writes_ = 0;
};

} // namespace engine::testing
