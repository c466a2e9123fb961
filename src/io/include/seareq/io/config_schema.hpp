#pragma once
// One declaration per config key (issue 17): the table of every key of the study config, and the few generic
// functions that read it. The loader (config.hpp), the writer (to_toml), docs/config.md (config_markdown),
// the sweep axes (round_axes) and key-path access (get/set, for the Python API) all come from this table and
// nowhere else. The table itself is in src/io/config_keys*.cpp ("Adding a key" at the top of config_keys.cpp).
//
// A key path names one value: "sampling.n", "slip.box.l0_m", "robot.links[0].mass_kg", "rounds[1].x.min".
// In the table an element of a table array is written "[]" ("robot.links[].mass_kg").

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "seareq/study/config.hpp"

namespace seareq::io {

// A key's value, as get() returns it and set() takes it: nothing (an optional key not set), a boolean, an
// integer, a number, a string (also a choice's name or a round name), a [min, max] pair, or a list of strings.
using ConfigValue = std::variant<std::monostate, bool, std::int64_t, double, std::string, std::array<double, 2>,
                                 std::vector<std::string>>;

enum class KeyType {
  number,           // a finite double within `bounds`
  integer,          // an integer within `bounds`
  boolean,          // true or false
  choice,           // one of `choices` (a string)
  string,           // a string, checked by `check_string` when given
  range,            // [min, max], min < max, each within `bounds`
  string_list,      // an array of non-empty strings; `bounds` is the number of entries
  number_or_round,  // a number within the axis' bounds, or the name of an earlier round
  table,            // a sub-table (only listed when it is required or documented on its own)
  table_array,      // [[name]] tables; `bounds` is the number of entries
};

// Allowed numbers: lo and hi with open or closed ends (an infinite end is always open).
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true;
  bool hi_open = true;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
};

// Reads and writes one key of a StudyConfig. `index` is the table-array element ([k]) or −1. A choice is
// passed as its index into `choices` (std::int64_t); get returns std::monostate for an optional key not set.
struct KeyAccess {
  ConfigValue (*get)(const study::StudyConfig& config, int index) = nullptr;
  void (*set)(study::StudyConfig& config, int index, const ConfigValue& value) = nullptr;
};

struct ConfigKey {
  std::string path{};                     // "robot.links[].mass_kg"
  KeyType type{};
  std::string_view unit{};                // "kg", "m/s²", "" for none
  Bounds bounds{};                        // number, integer, range (each end), table_array (entries)
  std::vector<std::string_view> choices{};  // choice: the names, in the order of the enum they stand for
  std::string doc{};                      // one line: what it is, and why its range is what it is
  KeyAccess access{};
  bool required = false;                  // "missing" when its table is given without it
  std::string_view expected = "";         // the "expected …" text when it is not the one made from the bounds
  // A string's own check: what is wrong with `s`, or "" when it is fine.
  std::string (*check_string)(std::string_view s) = nullptr;
  // Bounds that depend on another key of the same table (named by `needs`): nullopt means "not used here".
  std::optional<Bounds> (*bounds_at)(const study::StudyConfig& config, int index) = nullptr;
  std::string_view needs = "";            // a sibling key this one is read after and skipped without
  std::string_view default_doc = "";      // docs' default when it is not one value (e.g. "from mass_model")
  std::optional<study::Demanding> demanding{};  // sweepable keys: which way is harder to build
  std::string_view choice_noun = "value";  // a choice's message: "unknown value \"x\"" (or "parameter")
  // A choice's older names, still read: {old, current}; the writer always writes the current name.
  std::vector<std::pair<std::string_view, std::string_view>> choice_aliases{};
};

// Every key, in file order (the order the loader applies them and the writer writes them).
std::span<const ConfigKey> config_keys();

// The key with this table path ("robot.links[].mass_kg"), or nullptr.
const ConfigKey* find_key(std::string_view table_path);

// The parameters a [[rounds]] grid may sweep, with their units, allowed values and which way each is harder
// to build by default ([requirements] overrides the direction). Today the four SEA parameters of Eq. 10.
struct RoundAxis {
  study::SeaParam param;
  std::string_view key;  // "omega_n_hz"
  std::string_view unit;
  Bounds bounds;
  study::Demanding demanding;
  std::string_view doc;
};
std::span<const RoundAxis> round_axes();
const RoundAxis& round_axis(study::SeaParam param);

// ---- Swept keys (issues 14 and 18, config_round_keys.cpp): the numeric keys a round may sweep besides the
// four SEA parameters, by table path, with the way each is harder to build (the requirement a round derives
// reads "≥" for higher, "≤" for lower). Actuator and controller keys are run at stage 4 like the SEA values;
// robot keys change the leg, so a round sweeping one re-runs stages 2–3 at every point (a leg-design round).
struct SweepableKey {
  std::string_view table_path;  // "actuator.knee.peak_torque_nm", "robot.links[].length_m"
  study::Demanding demanding;
  bool robot;                   // a leg-design key
  bool zero_is_none;            // 0 means "no limit" / "continuous": an axis must stay above 0
  std::string_view why;         // why that way is harder (docs/config.md)
};
std::span<const SweepableKey> sweepable_keys();
// The sweepable key of a concrete path ("actuator.knee.peak_torque_nm", "robot.links[1].length_m"), or nullptr.
const SweepableKey* sweepable_key(std::string_view path);
// The round parameter a key path stands for, resolved once: its table-array index and the key's accessors.
// Throws InputError naming `where` when the path is not a sweepable key.
study::KeyParam key_param_of(std::string_view path, const std::string& where);
// What is wrong with `path` as a round axis ("" when it is a SEA parameter or a sweepable key).
std::string check_round_param(std::string_view path);

// The section headings of docs/config.md: a table path prefix ("robot", "[[rounds]]"), its title and the
// prose that goes before (intro) and after (notes) its table of keys.
struct ConfigSection {
  std::string_view prefix;
  std::string_view title;
  std::string_view intro;
  std::string_view notes;
};
std::span<const ConfigSection> config_sections();

// The "expected …" text of a number with these bounds, as the messages print it ("a finite number > 0").
std::string expected_number(const Bounds& bounds);

// The keys and tables directly below a table path, in table order ("robot" → g_m_s2, …, links; "rounds[]"
// → name, x, …; "" → the top-level tables); a table array by its name without "[]".
const std::vector<std::string>& children_of(std::string_view table_path);

// The table path of a concrete key path: "rounds[1].x.min" → "rounds[].x.min" (as find_key takes it).
std::string table_path_of(std::string_view path);

// What a key path names (the Python API's item access): one key's value, a table of keys ("slip.box",
// "rounds[0]", "" the whole config) or a table array ("robot.links"). Throws InputError with the loader's
// message for a path that names nothing ("key 'sampling.nope': unknown key; expected one of n, seed, …") or
// an element that does not exist.
enum class PathKind { value, table, table_array };
PathKind path_kind(const study::StudyConfig& config, std::string_view path);

// What set() accepts at the key `path` in `config`, as the messages print it after "expected " (e.g. "an
// integer in [1, 100000]"). Throws as path_kind does.
std::string expected_at(const study::StudyConfig& config, std::string_view path);

// Key-path access (the Python API's): the value at `path` ("robot.links[0].mass_kg"). Throws InputError
// for a path that names no key (or an element that does not exist); a table array gives its number of entries.
ConfigValue get(const study::StudyConfig& config, std::string_view path);

// Sets the value at `path` and checks the whole config as the loader does (type, range, the checks across
// keys, then the rounds as the study checks them); on any problem throws InputError with the loader's message ("key 'sampling.n': …; expected …")
// and leaves `config` unchanged. The overload sets several keys at once and checks once (e.g. a round's x.param
// and fixed values together). A number key accepts an integer value.
void set(study::StudyConfig& config, std::string_view path, const ConfigValue& value);
void set(study::StudyConfig& config, std::span<const std::pair<std::string, ConfigValue>> values);

// docs/config.md: every key with its unit, default, allowed values and description (seareq config --markdown).
std::string config_markdown();

}  // namespace seareq::io
