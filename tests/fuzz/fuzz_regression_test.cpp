// Every committed fuzz input (tests/data/fuzz/<target>/: the seeds we wrote and every input a fuzz
// run found a problem with) through its target, in the ordinary build: a fixed finding stays fixed
// without libFuzzer. Under the `fuzz` preset the same test runs with the sanitizers.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_targets.hpp"

namespace engine::fuzz {

// gtest names each case by its target (not the struct's bytes).
void PrintTo(const Target& target, std::ostream* out) { *out << target.name; }

namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> read_bytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class FuzzRegression : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzRegression, EveryCommittedInputRunsCleanly) {
    const fs::path folder = fs::path(ENGINE_SOURCE_DIR) / "tests/data/fuzz" / GetParam().name;
    ASSERT_TRUE(fs::is_directory(folder)) << folder << " is missing: every target keeps its inputs there";
    std::size_t inputs = 0;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(folder)) {
        if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
        SCOPED_TRACE(entry.path().string());
        const std::vector<std::uint8_t> bytes = read_bytes(entry.path());
        GetParam().run(Input(bytes.data(), bytes.size())); // a crash or a sanitizer report fails the run
        ++inputs;
    }
    EXPECT_GT(inputs, 0u) << "no inputs under " << folder;
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzRegression, ::testing::ValuesIn(kTargets),
                         [](const ::testing::TestParamInfo<Target>& info) { return std::string(info.param.name); });

} // namespace
} // namespace engine::fuzz
