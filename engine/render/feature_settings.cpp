#include "engine/render/feature_settings.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "engine/core/error.hpp"

namespace engine::render {
namespace {

std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.10g", value);
    return text;
}

std::string range_text(const SettingDecl& decl) {
    if (decl.type == SettingType::Bool) return "true or false";
    return format_setting_value(decl, decl.min) + " to " + format_setting_value(decl, decl.max);
}

std::string known_names(std::span<const SettingDecl> decls) {
    if (decls.empty()) return "no feature declares any setting";
    std::string names = "known: ";
    for (std::size_t i = 0; i < decls.size(); ++i) names += (i ? ", " : "") + decls[i].name;
    return names;
}

std::optional<double> parse_number(std::string_view text) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

} // namespace

std::string_view setting_type_name(SettingType type) {
    switch (type) {
        case SettingType::Bool:
            return "bool";
        case SettingType::Int:
            return "int";
        case SettingType::Float:
            break;
    }
    return "float";
}

double SettingDecl::default_for(int tier) const {
    if (tier < 1 || tier > 3) {
        throw Error("setting " + name, "quality tier " + std::to_string(tier) + " is not 1, 2 or 3");
    }
    return tier_default[static_cast<std::size_t>(tier - 1)];
}

void SettingValues::set(std::string_view name, double value) {
    const auto found = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.name == name; });
    if (found != entries_.end()) {
        found->value = value;
    } else {
        entries_.push_back({std::string(name), value});
    }
}

bool SettingValues::erase(std::string_view name) {
    const auto found = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.name == name; });
    if (found == entries_.end()) return false;
    entries_.erase(found);
    return true;
}

std::optional<double> SettingValues::find(std::string_view name) const {
    const auto found = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.name == name; });
    if (found == entries_.end()) return std::nullopt;
    return found->value;
}

double SettingValues::get(std::string_view name) const {
    if (const std::optional<double> value = find(name)) return *value;
    std::string held;
    for (const Entry& e : entries_) held += (held.empty() ? "" : ", ") + e.name;
    throw Error("setting " + std::string(name), "not declared by any feature of this frame (resolved: " +
                                                    (held.empty() ? std::string("none") : held) + ")");
}

int SettingValues::get_int(std::string_view name) const { return static_cast<int>(std::lround(get(name))); }

const SettingDecl* find_setting(std::span<const SettingDecl> decls, std::string_view name) {
    const auto found = std::find_if(decls.begin(), decls.end(), [&](const SettingDecl& d) { return d.name == name; });
    return found == decls.end() ? nullptr : &*found;
}

std::string setting_value_problem(const SettingDecl& decl, double value) {
    if (!std::isfinite(value)) return "not a number";
    switch (decl.type) {
        case SettingType::Bool:
            if (value != 0.0 && value != 1.0) return "not a bool (true or false)";
            return {};
        case SettingType::Int:
            if (value != std::trunc(value)) return "not an integer (" + range_text(decl) + ")";
            break;
        case SettingType::Float:
            break;
    }
    if (value < decl.min || value > decl.max) return "out of range, " + range_text(decl);
    return {};
}

void check_setting_decls(std::span<const SettingDecl> decls) {
    for (std::size_t i = 0; i < decls.size(); ++i) {
        const SettingDecl& d = decls[i];
        const std::string where = "setting declaration '" + d.name + "'";
        const std::size_t dot = d.name.find('.');
        if (dot == std::string::npos || dot == 0 || dot + 1 == d.name.size()) {
            throw Error(where, "a name is feature.setting, e.g. ssao.radius");
        }
        if (find_setting(decls.first(i), d.name)) throw Error(where, "declared twice");
        if (!(d.min <= d.max)) throw Error(where, "min " + number_text(d.min) + " above max " + number_text(d.max));
        if (d.type == SettingType::Bool && (d.min != 0.0 || d.max != 1.0)) {
            throw Error(where, "a bool's range is 0 to 1");
        }
        for (int tier = 1; tier <= 3; ++tier) {
            const std::string problem = setting_value_problem(d, d.default_for(tier));
            if (!problem.empty()) {
                throw Error(where, "tier " + std::to_string(tier) + "'s default " + number_text(d.default_for(tier)) +
                                       ": " + problem);
            }
        }
    }
}

SettingValues resolve_settings(std::span<const SettingDecl> decls, int tier, const SettingValues& overrides) {
    check_setting_decls(decls);
    for (const SettingValues::Entry& entry : overrides) {
        const std::string where = "setting " + entry.name + "=" + number_text(entry.value);
        const SettingDecl* decl = find_setting(decls, entry.name);
        if (!decl) throw Error(where, "no feature declares it (" + known_names(decls) + ")");
        const std::string problem = setting_value_problem(*decl, entry.value);
        if (!problem.empty()) throw Error(where, problem);
    }
    SettingValues resolved;
    for (const SettingDecl& decl : decls) {
        resolved.set(decl.name, overrides.find(decl.name).value_or(decl.default_for(tier)));
    }
    return resolved;
}

SettingAssignment parse_setting_assignment(std::string_view text, std::span<const SettingDecl> decls) {
    const std::string where = "--set " + std::string(text);
    const std::size_t equals = text.find('=');
    if (equals == std::string_view::npos) {
        throw Error(where,
                    "expected NAME=VALUE, e.g. " +
                        (decls.empty() ? std::string("ssao.radius=0.5 (") + known_names(decls) + ")"
                                       : decls.front().name + "=" +
                                             format_setting_value(decls.front(), decls.front().tier_default[2])));
    }
    const std::string_view name = text.substr(0, equals);
    const std::string_view value_text = text.substr(equals + 1);
    const SettingDecl* decl = find_setting(decls, name);
    if (!decl) throw Error(where, "no feature declares '" + std::string(name) + "' (" + known_names(decls) + ")");
    std::optional<double> value;
    if (decl->type == SettingType::Bool) {
        if (value_text == "true" || value_text == "on" || value_text == "1") value = 1.0;
        if (value_text == "false" || value_text == "off" || value_text == "0") value = 0.0;
        if (!value) throw Error(where, "expected true, false, on, off, 1 or 0");
    } else {
        value = parse_number(value_text);
        if (!value) {
            throw Error(where,
                        std::string(decl->type == SettingType::Int ? "expected an integer" : "expected a number") +
                            ", " + range_text(*decl));
        }
    }
    const std::string problem = setting_value_problem(*decl, *value);
    if (!problem.empty()) throw Error(where, problem);
    return {decl->name, *value};
}

std::string format_setting_value(const SettingDecl& decl, double value) {
    if (decl.type == SettingType::Bool) return value != 0.0 ? "true" : "false";
    if (decl.type == SettingType::Int && value == std::trunc(value) && std::abs(value) < 1e15) {
        return std::to_string(static_cast<long long>(value));
    }
    return number_text(value);
}

std::string describe_setting(const SettingDecl& decl) {
    std::string text = decl.name + " (" + std::string(setting_type_name(decl.type)) + ", " + range_text(decl) +
                       "; tiers " + format_setting_value(decl, decl.tier_default[0]) + " / " +
                       format_setting_value(decl, decl.tier_default[1]) + " / " +
                       format_setting_value(decl, decl.tier_default[2]) + ")";
    if (!decl.description.empty()) text += ": " + decl.description;
    return text;
}

} // namespace engine::render
