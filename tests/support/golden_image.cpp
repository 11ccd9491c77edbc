#include "golden_image.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "engine/core/error.hpp"

namespace engine::testing {

std::string source_path(const std::string& relative) { return std::string(ENGINE_SOURCE_DIR) + "/" + relative; }
std::string output_path(const std::string& file_name) { return std::string(ENGINE_TEST_OUTPUT_DIR) + "/" + file_name; }
std::string model_path(const std::string& relative) {
    return source_path(relative.starts_with("assets/") ? relative : "tests/data/models/" + relative);
}

ImageComparison compare_images(const assets::RgbaImage& actual, const assets::RgbaImage& expected,
                               const ImageTolerance& tolerance, assets::RgbaImage* difference) {
    ImageComparison result;
    if (actual.width != expected.width || actual.height != expected.height) {
        std::ostringstream message;
        message << "size differs: actual " << actual.width << "x" << actual.height << ", expected " << expected.width
                << "x" << expected.height;
        result.message = message.str();
        return result;
    }
    const std::size_t pixel_count = std::size_t(actual.width) * actual.height;
    if (difference) {
        difference->width = actual.width;
        difference->height = actual.height;
        difference->pixels.assign(pixel_count * 4, 255);
    }
    std::size_t off = 0;
    int worst = 0;
    for (std::size_t p = 0; p < pixel_count; ++p) {
        int pixel_worst = 0;
        for (int c = 0; c < 4; ++c) {
            const int d = std::abs(int(actual.pixels[p * 4 + c]) - int(expected.pixels[p * 4 + c]));
            pixel_worst = std::max(pixel_worst, d);
            if (difference && c < 3) difference->pixels[p * 4 + c] = std::uint8_t(std::min(255, d * 8));
        }
        worst = std::max(worst, pixel_worst);
        if (pixel_worst > tolerance.max_channel_difference) ++off;
    }
    const double fraction = pixel_count ? double(off) / double(pixel_count) : 0.0;
    result.passed = fraction <= tolerance.max_fraction_off;
    std::ostringstream message;
    message << off << " of " << pixel_count << " pixels (" << fraction * 100.0 << "%) differ by more than "
            << tolerance.max_channel_difference << "/255 (allowed " << tolerance.max_fraction_off * 100.0
            << "%); largest channel difference " << worst << "/255";
    result.message = message.str();
    return result;
}

ImageComparison compare_with_golden(const assets::RgbaImage& actual, const std::string& name,
                                    const ImageTolerance& tolerance) {
    const std::string golden_path = source_path("tests/goldens/" + name + ".png");
    if (const char* update = std::getenv("ENGINE_UPDATE_GOLDENS"); update && std::string(update) == "1") {
        assets::write_png(golden_path, actual);
        return {true, "golden written to " + golden_path};
    }
    assets::RgbaImage expected;
    ImageComparison result;
    try {
        expected = assets::read_png(golden_path);
    } catch (const Error& error) {
        result.message = std::string(error.what()) + " (set ENGINE_UPDATE_GOLDENS=1 to create it)";
    }
    assets::RgbaImage difference;
    if (!expected.pixels.empty()) result = compare_images(actual, expected, tolerance, &difference);
    if (!result.passed) {
        const std::string actual_path = output_path(name + ".actual.png");
        assets::write_png(actual_path, actual);
        result.message += "; actual image: " + actual_path;
        if (!difference.pixels.empty()) {
            const std::string diff_path = output_path(name + ".diff.png");
            assets::write_png(diff_path, difference);
            result.message += ", difference image: " + diff_path;
        }
    }
    return result;
}

} // namespace engine::testing
