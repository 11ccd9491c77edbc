#include "engine/core/log.hpp"

#include <cstdio>
#include <string>

namespace engine::log {
namespace {

void write_line(std::string_view severity, std::string_view message) {
    std::string line;
    line.reserve(severity.size() + message.size() + 12);
    line.append("[engine] ").append(severity).append(": ").append(message).push_back('\n');
    std::fwrite(line.data(), 1, line.size(), stderr);
}

} // namespace

void info(std::string_view message) { write_line("info", message); }
void warn(std::string_view message) { write_line("warn", message); }
void error(std::string_view message) { write_line("error", message); }

} // namespace engine::log
