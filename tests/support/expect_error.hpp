#pragma once
// EXPECT that running `action` throws engine::Error whose message contains `fragment`: the check
// every "bad input gets a clear error naming what and where" test makes.
#include <gtest/gtest.h>

#include <string>

#include "engine/core/error.hpp"

namespace engine::testing {

template <class Action>
void expect_error_containing(Action&& action, const std::string& fragment) {
    try {
        action();
        ADD_FAILURE() << "expected an engine::Error containing '" << fragment << "'";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
}

} // namespace engine::testing
