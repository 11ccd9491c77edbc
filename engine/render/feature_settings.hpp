#pragma once
// A feature's settings, declared once: each has a name ("ssao.radius": feature.setting), a type, a
// range and a default per quality tier. The declarations are data, so the demo's --set, its panel
// and its report show every feature's settings without code of their own, and a feature reads its
// values from the plan (FramePlan::settings) by name. No Vulkan here.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace engine::render {

enum class SettingType : std::uint8_t { Bool, Int, Float };
std::string_view setting_type_name(SettingType type); // "bool", "int", "float"

struct SettingDecl {
    std::string name; // "feature.setting", e.g. "ssao.radius"
    SettingType type = SettingType::Float;
    double min = 0.0; // the range, both ends included (a Bool's is 0 to 1)
    double max = 1.0;
    std::array<double, 3> tier_default{}; // tiers 1..3 (a Bool's 0 or 1)
    std::string description;              // one line: the panel's tooltip, --help

    double default_for(int tier) const; // tier 1..3; an Error outside
    bool operator==(const SettingDecl&) const = default;
};

// Values by name, bools as 0 / 1, in the order they were first set (a resolved set: declaration
// order). A handful of entries: a flat list, looked up by comparing names.
class SettingValues {
public:
    struct Entry {
        std::string name;
        double value = 0.0;
        bool operator==(const Entry&) const = default;
    };

    void set(std::string_view name, double value); // replaces the value, or adds it at the end
    bool erase(std::string_view name);             // true when it was there
    std::optional<double> find(std::string_view name) const;
    bool has(std::string_view name) const { return find(name).has_value(); }
    // The value of a setting this set holds; an engine::Error naming it (and what the set holds)
    // when it does not: a feature reading a setting no one declared.
    double get(std::string_view name) const;
    bool get_bool(std::string_view name) const { return get(name) != 0.0; }
    int get_int(std::string_view name) const;
    float get_float(std::string_view name) const { return static_cast<float>(get(name)); }

    std::size_t size() const { return entries_.size(); }
    bool empty() const { return entries_.empty(); }
    void clear() { entries_.clear(); }
    std::vector<Entry>::const_iterator begin() const { return entries_.begin(); }
    std::vector<Entry>::const_iterator end() const { return entries_.end(); }
    bool operator==(const SettingValues&) const = default;

private:
    std::vector<Entry> entries_;
};

// The declaration of `name`, or null.
const SettingDecl* find_setting(std::span<const SettingDecl> decls, std::string_view name);

// Why `value` is not a value of `decl` (a non-integer for Int, not 0 / 1 for Bool, outside [min,
// max]: "out of range, 0.05 to 5"), or empty when it is one.
std::string setting_value_problem(const SettingDecl& decl, double value);

// Throws engine::Error for a declaration list that cannot be resolved: an empty name or one
// without a '.', a name twice, min > max, a Bool's range other than 0 to 1, a default that is not
// one of its setting's values.
void check_setting_decls(std::span<const SettingDecl> decls);

// Every declared setting at the tier's default (tier 1..3) unless `overrides` names it, in
// declaration order. An override of an unknown setting, of the wrong type or out of range is an
// engine::Error naming the setting, the value and the range ("setting ssao.radius=9: out of range,
// 0.05 to 5").
SettingValues resolve_settings(std::span<const SettingDecl> decls, int tier, const SettingValues& overrides);

// "ssao.radius=0.5" (the demo's --set) -> the name and its value, checked against `decls` as
// resolve_settings checks it. Bools take true/false, on/off or 1/0; Ints an integer; Floats a
// number. An Error for a missing '=', an unknown name (listing the known ones) or a bad value.
struct SettingAssignment {
    std::string name;
    double value = 0.0;
};
SettingAssignment parse_setting_assignment(std::string_view text, std::span<const SettingDecl> decls);

// A value as the user writes it: "true" / "false", "12", "0.5".
std::string format_setting_value(const SettingDecl& decl, double value);
// One line for --help: "ssao.radius (float, 0.05 to 5; tiers 0.3 / 0.5 / 0.5): the description".
std::string describe_setting(const SettingDecl& decl);

} // namespace engine::render
