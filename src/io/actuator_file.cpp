// The actuator file: its tables are read by the config's key table, as [actuator.*] and [controller] of a study
// config (config_keys_actuator.cpp), so the two share one definition of every key.
#include "seareq/io/actuator_file.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include "config_tables.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/input_file.hpp"

namespace seareq::io {
namespace {

// The [controller] keys an actuator file may give: the sampled controller's, not the study's gains.
constexpr std::array<std::string_view, 5> kControllerKeys{"rate_hz", "delay_samples", "encoder_counts_per_rev",
                                                          "angle_noise_rad", "velocity_filter_hz"};

std::string position(const std::string& source, const toml::source_region& where) {
  const auto line = where.begin.line == 0 ? 1u : where.begin.line;
  const auto column = where.begin.column == 0 ? 1u : where.begin.column;
  return source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

}  // namespace

sim::ActuatorSet load_actuator_text(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw InputError(source + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
                     ": not valid TOML: " + std::string(e.description()));
  }
  // The file's tables moved (with their positions) to where a study config has them.
  std::vector<std::string> errors;
  toml::table wrapped, actuators;
  for (auto&& [key, node] : root) {
    const std::string name(key.str());
    const bool joint = name == "all" || name == "ankle" || name == "knee" || name == "hip";
    if (!joint && name != "controller") {
      errors.push_back(position(source, key.source()) + "key '" + name +
                       "': unknown table; expected [all], or [ankle], [knee] and optionally [hip], and [controller]");
      continue;
    }
    toml::table* t = node.as_table();
    if (t == nullptr) {
      errors.push_back(position(source, node.source()) + "key '" + name + "': not a table; expected a table of " +
                       (joint ? "actuator" : "controller") + " keys");
      continue;
    }
    if (joint) {
      actuators.insert(key, std::move(*t));
      continue;
    }
    std::vector<std::string> refused;
    for (auto&& [leaf, value] : *t) {
      if (std::find(kControllerKeys.begin(), kControllerKeys.end(), leaf.str()) != kControllerKeys.end()) continue;
      std::string list;
      for (std::string_view k : kControllerKeys) list.append(list.empty() ? "" : ", ").append(k);
      errors.push_back(position(source, leaf.source()) + "key 'controller." + std::string(leaf.str()) +
                       "': unknown key in an actuator file; expected one of " + list);
      refused.emplace_back(leaf.str());
    }
    // Reported once, here: the study config's reader would report it again, offering the study's gains.
    for (const std::string& leaf : refused) t->erase(leaf);
    wrapped.insert(key, std::move(*t));
  }
  wrapped.insert("actuator", std::move(actuators));
  std::optional<InputError> tables;
  study::StudyConfig c;
  try {
    c = detail::load_actuator_tables(wrapped, source);
  } catch (const InputError& e) {
    tables = e;
  }
  if (!errors.empty() || tables) {
    std::string message;
    for (const std::string& line : errors) message.append(message.empty() ? "" : "\n").append(line);
    if (tables) message.append(message.empty() ? "" : "\n").append(tables->what());
    throw InputError(message);
  }
  return study::fixed_actuators(c.actuators, c.controller_sampling);
}

sim::ActuatorSet load_actuator_file(const std::filesystem::path& path, const std::string& key) {
  constexpr std::uintmax_t kMaxBytes = 1 << 20;  // as a config: far more than any actuator file needs
  std::string why;
  const std::optional<std::string> text = read_input_file(path, kMaxBytes, why);
  if (!text) throw InputError(key, path.string(), "a readable actuator file (TOML) of at most 1 MiB; " + why);
  return load_actuator_text(*text, path.string());
}

}  // namespace seareq::io
