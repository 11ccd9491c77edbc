#pragma once
// Golden-image comparison with a tolerance each test declares (the Filament renderdiff shape):
// a pixel is "off" when any channel differs by more than max_channel_difference, and the image
// passes when at most max_fraction_off of its pixels are off. On failure the actual image and a
// difference image are written next to each other under the build's test-output folder.
#include <string>

#include "engine/assets/image_io.hpp"

namespace engine::testing {

struct ImageTolerance {
    int max_channel_difference = 4;  // out of 255
    double max_fraction_off = 0.001; // 0.1% of pixels
};

struct ImageComparison {
    bool passed = false;
    std::string message; // says how it differed and where the actual/diff images went
};

// Compares `actual` with tests/goldens/<name>.png. When ENGINE_UPDATE_GOLDENS=1 is set the golden
// is (re)written from `actual` instead and the comparison passes: review the image before committing.
ImageComparison compare_with_golden(const assets::RgbaImage& actual, const std::string& name,
                                    const ImageTolerance& tolerance);

// The pure comparison, for tests of the comparator itself. Fills `difference` (|a-b| * 8, opaque).
ImageComparison compare_images(const assets::RgbaImage& actual, const assets::RgbaImage& expected,
                               const ImageTolerance& tolerance, assets::RgbaImage* difference);

std::string source_path(const std::string& relative);  // relative to the repository root
std::string output_path(const std::string& file_name); // under build/test-output
// A real model: "assets/..." (the demo's own, e.g. the peer's armor) from the repository root, any
// other path under tests/data/models (the glTF sample models, see tests/data/README.md).
std::string model_path(const std::string& relative);

} // namespace engine::testing
