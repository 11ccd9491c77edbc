#pragma once

// gtest helpers for glm values: component-wise comparison with a tolerance, readable failures.

#include <gtest/gtest.h>

#include <cmath>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace engine::scene::testing {

inline constexpr float tolerance = 1e-5f;

inline ::testing::AssertionResult near(const glm::vec3& actual, const glm::vec3& expected, float epsilon = tolerance) {
    for (int i = 0; i < 3; ++i) {
        if (std::abs(actual[i] - expected[i]) > epsilon) {
            return ::testing::AssertionFailure() << "(" << actual.x << ", " << actual.y << ", " << actual.z << ") != ("
                                                 << expected.x << ", " << expected.y << ", " << expected.z << ")";
        }
    }
    return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult near(const glm::mat4& actual, const glm::mat4& expected, float epsilon = tolerance) {
    for (int column = 0; column < 4; ++column) {
        for (int row = 0; row < 4; ++row) {
            if (std::abs(actual[column][row] - expected[column][row]) > epsilon) {
                return ::testing::AssertionFailure() << "matrices differ at [" << column << "][" << row
                                                     << "]: " << actual[column][row] << " vs " << expected[column][row];
            }
        }
    }
    return ::testing::AssertionSuccess();
}

} // namespace engine::scene::testing
