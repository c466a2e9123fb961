#pragma once
// Private to the io layer: the pieces the loader, the writer, the docs and key-path access share.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "seareq/io/config_schema.hpp"

namespace seareq::io::detail {

// ---- Accessors for the table: ref(f) where f(StudyConfig&, int index) returns a reference to the field. ----

inline ConfigValue to_value(double v) { return v; }
inline ConfigValue to_value(bool v) { return v; }
inline ConfigValue to_value(int v) { return std::int64_t{v}; }
inline ConfigValue to_value(std::int64_t v) { return v; }
inline ConfigValue to_value(const std::string& v) { return v; }
inline ConfigValue to_value(const sampling::ParameterRange& r) { return std::array<double, 2>{r.lo, r.hi}; }
inline ConfigValue to_value(const study::ValueSource& v) {
  return v.from_round.empty() ? ConfigValue{v.value} : ConfigValue{v.from_round};
}
template <class E>
  requires std::is_enum_v<E>
ConfigValue to_value(E e) {
  return static_cast<std::int64_t>(e);
}

inline void from_value(const ConfigValue& v, double& out) { out = std::get<double>(v); }
inline void from_value(const ConfigValue& v, bool& out) { out = std::get<bool>(v); }
inline void from_value(const ConfigValue& v, int& out) { out = static_cast<int>(std::get<std::int64_t>(v)); }
inline void from_value(const ConfigValue& v, std::int64_t& out) { out = std::get<std::int64_t>(v); }
inline void from_value(const ConfigValue& v, std::string& out) { out = std::get<std::string>(v); }
inline void from_value(const ConfigValue& v, sampling::ParameterRange& r) {
  r.lo = std::get<std::array<double, 2>>(v)[0];
  r.hi = std::get<std::array<double, 2>>(v)[1];
}
inline void from_value(const ConfigValue& v, study::ValueSource& out) {
  if (const auto* s = std::get_if<std::string>(&v)) out = {0.0, *s};
  else out = {std::get<double>(v), ""};
}
template <class E>
  requires std::is_enum_v<E>
void from_value(const ConfigValue& v, E& out) {
  out = static_cast<E>(std::get<std::int64_t>(v));
}

// An accessor from a captureless lambda returning a reference to the field (read through a const_cast: the
// getter never writes).
template <class F>
KeyAccess ref(F) {
  return {[](const study::StudyConfig& c, int k) -> ConfigValue {
            return to_value(F{}(const_cast<study::StudyConfig&>(c), k));
          },
          [](study::StudyConfig& c, int k, const ConfigValue& v) { from_value(v, F{}(c, k)); }};
}

// ---- Paths ----

// "rounds[].x.min" with index 1 → "rounds[1].x.min".
std::string concrete(std::string_view table_path, int index);
// The table path of a concrete path and its index: "rounds[1].x.min" → {"rounds[].x.min", 1}.
std::pair<std::string, int> normalize(std::string_view path);
// "a.b.c" → "a.b" (the enclosing table), "" at the top.
std::string_view parent_of(std::string_view path);
// "a.b.c" → "c".
std::string_view leaf_of(std::string_view path);
// The table array a table path belongs to ("rounds[].x.min" → "rounds"), or "".
std::string_view array_of(std::string_view table_path);

// ---- Checking one value ----

// What is wrong with a value and what is allowed; `suffix` names an element ("[0]" of a range).
struct Problem {
  std::string what;
  std::string expected;
  std::string suffix;
};

// "a string", "an integer", "a float", … as the messages name what was given.
std::string type_name(const ConfigValue& v);
std::string in_quotes(std::string_view s);

// The "expected …" text of a key (for a number_or_round key, with the bounds of its axis).
std::string expected_text(const ConfigKey& key, const std::optional<Bounds>& bounds);

// The bounds a key's value must be within in `config` at `index` (its own, or those its `needs` key sets);
// nullopt when the key is not used there.
std::optional<Bounds> bounds_for(const ConfigKey& key, const study::StudyConfig& config, int index);

// Checks `given` (whose kind is `given_type`, e.g. "a float") against the key and converts it to what the
// key's setter takes (a choice to its index, an integer to a number). nullopt when fine.
std::optional<Problem> accept(const ConfigKey& key, const std::optional<Bounds>& bounds, const ConfigValue& given,
                              const std::string& given_type, ConfigValue& out);

// ---- Across keys ----

// What the checks across keys see of the keys given: whether a concrete path was given, whether its value was
// refused (its relations are then not checked again), and where to report.
struct KeyReport {
  std::function<bool(const std::string& path)> given;
  std::function<bool(const std::string& path)> failed;
  std::function<void(const std::string& path, const std::string& what, const std::string& expected)> error;
  bool actuator_file = false;  // an actuator file's tables (io/actuator_file.cpp): every value of a model required
};

// min < max, initial ≤ max step, IHS's n bound, a link's COM on the link, and the rounds' references,
// parameters and criteria: every check `run` would make, with the public key names.
void check_across_keys(const study::StudyConfig& config, const KeyReport& report);
// The actuator tables' part of it (config_cross_actuator.cpp).
void check_actuators(const study::StudyConfig& config, const KeyReport& report);

// URDF import (issue 14, config_urdf.cpp): when robot.urdf is given, reads the file (a relative path is relative
// to base_dir, the config file's directory) and replaces the links with its leg, or reports why not.
void import_urdf_links(study::StudyConfig& config, const std::filesystem::path& base_dir, const KeyReport& report);

// Rebuilds what is derived from the keys (the chain's coefficients) once they are all set.
void finish(study::StudyConfig& config);

// finish(), then what the layers below check themselves (study::validate_rounds), reported through `error`
// in the config's message form: nothing should remain after the checks above.
void finish_and_validate(study::StudyConfig& config, const std::function<void(const std::string& path,
                         const std::string& what, const std::string& expected)>& error);

// ---- Writing ----

// A value as TOML: numbers in their shortest round-trip form (always with '.' or an exponent), strings quoted
// and escaped, a choice by its name.
std::string toml_value(const ConfigKey& key, const ConfigValue& value);

}  // namespace seareq::io::detail
