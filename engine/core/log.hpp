#pragma once

// Line-oriented logging to stderr with a severity prefix ("[engine] warn: ..."). Each call writes one
// whole line in one write, so lines from different threads do not interleave mid-line.

#include <string_view>

namespace engine::log {

void info(std::string_view message);
void warn(std::string_view message);
void error(std::string_view message);

} // namespace engine::log
