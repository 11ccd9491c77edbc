// The Khronos glTF-Validator suite (tests/data/gltf-validator): every case either loads or is
// refused with an engine::Error naming the file, and the valid cases that hold meshes load. A
// watchdog aborts the run, naming the case, if one takes longer than a few seconds (a hang).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "engine/assets/gltf_loader.hpp"
#include "gltf_test_files.hpp"

namespace engine::testing::gltf {
namespace {

namespace fs = std::filesystem;

constexpr auto kCaseTimeLimit = std::chrono::seconds(10);

// Aborts the process when the case in progress has run past kCaseTimeLimit: a hang would
// otherwise only show as ctest's timeout, without the case's name.
class Watchdog {
public:
    Watchdog()
        : thread_([this] {
              std::unique_lock lock(mutex_);
              while (!stop_) {
                  wake_.wait_for(lock, std::chrono::milliseconds(200));
                  if (!current_.empty() && std::chrono::steady_clock::now() - started_ > kCaseTimeLimit) {
                      std::fprintf(stderr, "gltf corpus: %s took longer than %lld s; aborting\n", current_.c_str(),
                                   static_cast<long long>(kCaseTimeLimit.count()));
                      std::abort();
                  }
              }
          }) {}
    ~Watchdog() {
        {
            std::lock_guard lock(mutex_);
            stop_ = true;
        }
        wake_.notify_all();
        thread_.join();
    }
    void begin(const std::string& name) {
        std::lock_guard lock(mutex_);
        current_ = name;
        started_ = std::chrono::steady_clock::now();
    }
    void end() {
        std::lock_guard lock(mutex_);
        current_.clear();
    }

private:
    std::mutex mutex_;
    std::condition_variable wake_;
    std::string current_;
    std::chrono::steady_clock::time_point started_;
    bool stop_ = false;
    std::thread thread_;
};

struct Case {
    fs::path file;
    std::string name; // relative to the corpus folder
    int errors = 0;   // the validator's issues.numErrors
    bool has_meshes = false;
};

// The document's JSON, from a .gltf or a GLB's first chunk; null when it cannot be read.
Json document_of(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string_view text = bytes;
    if (file.extension() == ".glb") {
        if (bytes.size() < 20) return nullptr;
        std::uint32_t length = 0;
        std::memcpy(&length, bytes.data() + 12, 4);
        if (length > bytes.size() - 20) return nullptr;
        text = text.substr(20, length);
    }
    return Json::parse(text, nullptr, false);
}

std::vector<Case> corpus_cases() {
    const fs::path root = source_path("tests/data/gltf-validator");
    std::vector<Case> cases;
    for (const auto& entry : fs::recursive_directory_iterator(root / "test")) {
        const std::string extension = entry.path().extension().string();
        if (!entry.is_regular_file() || (extension != ".gltf" && extension != ".glb")) continue;
        Case c;
        c.file = entry.path();
        c.name = fs::relative(entry.path(), root).string();
        std::ifstream report(entry.path().string() + ".report.json");
        const Json parsed = Json::parse(report, nullptr, false);
        c.errors = parsed.is_discarded() ? -1 : parsed["issues"]["numErrors"].get<int>();
        const Json document = document_of(c.file);
        c.has_meshes = document.is_object() && document.contains("meshes") && document["meshes"].is_array() &&
                       !document["meshes"].empty();
        cases.push_back(std::move(c));
    }
    std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.name < b.name; });
    return cases;
}

// "accessor 3 (POSITION of mesh 0 primitive 0) reads past ..." -> "accessor N (...) reads past": a
// rough kind of refusal, to print how the refusals spread.
std::string category(const std::string& message, const std::string& file) {
    std::string text = message;
    if (const std::size_t at = text.find(file + ": "); at != std::string::npos) {
        text = text.substr(at + file.size() + 2);
    }
    std::string out;
    bool digits = false;
    for (const char c : text.substr(0, 48)) {
        if (std::isdigit(static_cast<unsigned char>(c))) {
            if (!digits) out += 'N';
            digits = true;
        } else {
            out += c;
            digits = false;
        }
    }
    return out;
}

TEST(GltfCorpus, EveryCaseLoadsOrIsRefusedClearly) {
    const std::vector<Case> cases = corpus_cases();
    ASSERT_GE(cases.size(), 372u) << "the corpus is missing at " << source_path("tests/data/gltf-validator");
    Watchdog watchdog;
    int loaded = 0, refused = 0, valid_loaded = 0, invalid_refused = 0;
    std::map<std::string, int> categories;
    const auto started = std::chrono::steady_clock::now();
    for (const Case& c : cases) {
        watchdog.begin(c.name);
        try {
            const assets::SceneAsset scene = assets::load_gltf(c.file.string());
            ++loaded;
            valid_loaded += c.errors == 0;
            (void)scene;
        } catch (const Error& error) {
            ++refused;
            invalid_refused += c.errors != 0;
            const std::string message = error.what();
            const std::string file = c.file.filename().string();
            EXPECT_NE(message.find(file), std::string::npos)
                << c.name << ": the message does not name the file: " << message;
            EXPECT_FALSE(c.errors == 0 && c.has_meshes)
                << c.name << " is valid and has meshes, but was refused: " << message;
            ++categories[category(message, file)];
        } catch (const std::exception& error) {
            ADD_FAILURE() << c.name << ": threw something other than engine::Error: " << error.what();
        }
        watchdog.end();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::printf("gltf corpus: %zu cases in %.2f s: %d loaded (%d of them valid), %d refused (%d of them invalid)\n",
                cases.size(), seconds, loaded, valid_loaded, refused, invalid_refused);
    for (const auto& [kind, count] : categories) std::printf("  %3d refused: %s\n", count, kind.c_str());
}

} // namespace
} // namespace engine::testing::gltf
