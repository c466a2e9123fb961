// The generic functions over the key table: paths, checking one value, TOML values, key-path get/set.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "config_detail.hpp"
#include "config_keys.hpp"
#include "seareq/core/error.hpp"

namespace seareq::io {

std::span<const ConfigKey> config_keys() {
  static const std::vector<ConfigKey> keys = [] {
    std::vector<ConfigKey> k;
    detail::add_robot_keys(k);
    detail::add_control_keys(k);
    detail::add_shooting_keys(k);
    detail::add_sea_keys(k);
    detail::add_actuator_keys(k);
    detail::add_round_keys(k);
    return k;
  }();
  return keys;
}

const ConfigKey* find_key(std::string_view table_path) {
  static const std::map<std::string, const ConfigKey*, std::less<>> by_path = [] {
    std::map<std::string, const ConfigKey*, std::less<>> m;
    for (const ConfigKey& key : config_keys()) m[key.path] = &key;
    return m;
  }();
  const auto it = by_path.find(table_path);
  return it == by_path.end() ? nullptr : it->second;
}

const std::vector<std::string>& children_of(std::string_view table_path) {
  // Built once from the static key table: path resolution asks this for every segment of every path, and a
  // scan of the table per call made each set() (which re-checks every key) cost ~1.5 ms, five times today's.
  static const std::map<std::string, std::vector<std::string>, std::less<>> children = [] {
    std::map<std::string, std::vector<std::string>, std::less<>> out;
    for (const ConfigKey& key : config_keys()) {
      for (std::size_t start = 0;;) {  // every table on the key's path, the top level ("") first
        const std::size_t dot = key.path.find('.', start);
        std::string next = key.path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        if (next.ends_with("[]")) next.resize(next.size() - 2);
        std::vector<std::string>& list = out[start == 0 ? "" : key.path.substr(0, start - 1)];
        if (std::find(list.begin(), list.end(), next) == list.end()) list.push_back(next);
        if (dot == std::string::npos) break;
        start = dot + 1;
      }
    }
    return out;
  }();
  static const std::vector<std::string> none;
  const auto it = children.find(table_path);
  return it == children.end() ? none : it->second;
}

namespace {

// A number as messages print it, and integers without a fraction.
std::string bound_text(double v) { return format_number(v); }

}  // namespace

std::string expected_number(const Bounds& b) {
  const bool has_lo = std::isfinite(b.lo), has_hi = std::isfinite(b.hi);
  // A positive floor (a tolerance, a step) is there to bound the work: say "> 0" first, then the interval.
  if (has_lo && has_hi && b.lo > 0.0) {
    return std::string("a finite number > 0 and in ")
        .append(b.lo_open ? "(" : "[").append(bound_text(b.lo)).append(", ").append(bound_text(b.hi))
        .append(b.hi_open ? ")" : "]");
  }
  if (std::isinf(b.hi) && !b.hi_open) {  // a closed infinite end: inf is a value (e.g. "no filter")
    return std::string("a number").append(has_lo ? (b.lo_open ? " > " : " >= ") + bound_text(b.lo) : "").append(", or inf");
  }
  std::string s = "a finite number";
  if (has_lo) s += (b.lo_open ? " > " : " >= ") + bound_text(b.lo);
  if (has_lo && has_hi) s += " and";
  if (has_hi) s += (b.hi_open ? " < " : " <= ") + bound_text(b.hi);
  return s;
}

namespace detail {

std::string concrete(std::string_view table_path, int index) {
  std::string s(table_path);
  if (const auto at = s.find("[]"); at != std::string::npos) s.replace(at, 2, std::string("[").append(std::to_string(index)).append("]"));
  return s;
}

std::pair<std::string, int> normalize(std::string_view path) {
  const auto open = path.find('[');
  if (open == std::string_view::npos) return {std::string(path), -1};
  const auto close = path.find(']', open);
  if (close == std::string_view::npos || close == open + 1) return {std::string(path), -1};
  int index = 0;
  for (std::size_t i = open + 1; i < close; ++i) {
    const char ch = path[i];
    if (ch < '0' || ch > '9' || index > 100000000) return {std::string(path), -1};
    index = index * 10 + (ch - '0');
  }
  return {std::string(path.substr(0, open + 1)).append(path.substr(close)), index};
}

std::string_view parent_of(std::string_view path) {
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : path.substr(0, dot);
}

std::string_view leaf_of(std::string_view path) {
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? path : path.substr(dot + 1);
}

std::string_view array_of(std::string_view table_path) {
  const auto at = table_path.find("[]");
  return at == std::string_view::npos ? std::string_view{} : table_path.substr(0, at);
}

std::string type_name(const ConfigValue& v) {
  switch (v.index()) {
    case 0: return "nothing";
    case 1: return "a boolean";
    case 2: return "an integer";
    case 3: return "a float";
    case 4: return "a string";
    default: return "an array";
  }
}

std::string in_quotes(std::string_view s) { return std::string("\"").append(s).append("\""); }

namespace {

std::string join_choices(const ConfigKey& key) {
  std::string out;
  for (std::size_t k = 0; k < key.choices.size(); ++k) {
    if (k > 0) out += (k + 1 == key.choices.size()) ? " or " : ", ";
    out += in_quotes(key.choices[k]);
  }
  return out;
}

std::string integer_text(const Bounds& b) {
  return "an integer in [" + std::to_string(static_cast<long long>(b.lo)) + ", " +
         std::to_string(static_cast<long long>(b.hi)) + "]";
}

// A number within bounds, or what is wrong with it.
std::optional<Problem> check_number(const Bounds& b, double v, const std::string& expected) {
  // An infinite value only where the bounds include that end (e.g. a filter's "inf: none").
  const bool infinite_end = (v == b.hi && !b.hi_open) || (v == b.lo && !b.lo_open);
  if (!b.contains(v) || (!std::isfinite(v) && !infinite_end))
    return Problem{format_number(v) + " is out of range", expected, ""};
  return std::nullopt;
}

}  // namespace

std::string expected_text(const ConfigKey& key, const std::optional<Bounds>& bounds) {
  const Bounds b = bounds.value_or(key.bounds);
  switch (key.type) {
    case KeyType::number: return expected_number(b);
    case KeyType::integer: return integer_text(b);
    case KeyType::boolean: return "true or false";
    case KeyType::choice: return join_choices(key);
    case KeyType::range: return "[min, max] with min < max, each " + expected_number(b);
    case KeyType::number_or_round: return expected_number(b) + " or the name of an earlier round";
    case KeyType::table: return key.expected.empty() ? "a table" : std::string(key.expected);
    case KeyType::string:
    case KeyType::string_list:
    case KeyType::table_array: return std::string(key.expected);
  }
  return "";
}

std::optional<Bounds> bounds_for(const ConfigKey& key, const study::StudyConfig& config, int index) {
  return key.bounds_at != nullptr ? key.bounds_at(config, index) : std::optional<Bounds>{key.bounds};
}

std::optional<Problem> accept(const ConfigKey& key, const std::optional<Bounds>& bounds, const ConfigValue& given,
                              const std::string& given_type, ConfigValue& out) {
  const Bounds b = bounds.value_or(key.bounds);
  const std::string expected = expected_text(key, bounds);
  const auto wrong_type = [&](const std::string& wanted) {
    return Problem{given_type + " is not " + wanted, expected, ""};
  };
  switch (key.type) {
    case KeyType::number: {
      double v;
      if (const auto* d = std::get_if<double>(&given)) v = *d;
      else if (const auto* i = std::get_if<std::int64_t>(&given)) v = static_cast<double>(*i);
      else return wrong_type("a number");
      if (auto p = check_number(b, v, expected)) return p;
      out = v;
      return std::nullopt;
    }
    case KeyType::integer: {
      const auto* i = std::get_if<std::int64_t>(&given);
      if (i == nullptr) return wrong_type("an integer");
      if (static_cast<double>(*i) < b.lo || static_cast<double>(*i) > b.hi)
        return Problem{std::to_string(*i) + " is out of range", expected, ""};
      out = *i;
      return std::nullopt;
    }
    case KeyType::boolean:
      if (!std::holds_alternative<bool>(given)) return wrong_type("a boolean");
      out = given;
      return std::nullopt;
    case KeyType::choice: {
      const auto* s = std::get_if<std::string>(&given);
      if (s == nullptr) return wrong_type("a string");
      std::string_view name = *s;
      for (const auto& [alias, current] : key.choice_aliases)
        if (name == alias) name = current;
      for (std::size_t k = 0; k < key.choices.size(); ++k) {
        if (name == key.choices[k]) {
          out = static_cast<std::int64_t>(k);
          return std::nullopt;
        }
      }
      return Problem{"unknown " + std::string(key.choice_noun) + " " + in_quotes(*s), expected, ""};
    }
    case KeyType::string: {
      const auto* s = std::get_if<std::string>(&given);
      if (s == nullptr) return wrong_type("a string");
      if (key.check_string != nullptr) {
        if (std::string what = key.check_string(*s); !what.empty()) return Problem{what, expected, ""};
      }
      out = *s;
      return std::nullopt;
    }
    case KeyType::range: {
      const auto* r = std::get_if<std::array<double, 2>>(&given);
      if (r == nullptr) return wrong_type("an array");
      for (int end = 0; end < 2; ++end) {
        if (auto p = check_number(b, (*r)[end], expected_number(b))) {
          p->suffix = std::string("[").append(std::to_string(end)).append("]");
          return p;
        }
      }
      if (!((*r)[0] < (*r)[1]))
        return Problem{"min " + format_number((*r)[0]) + " is not below max " + format_number((*r)[1]), expected, ""};
      out = *r;
      return std::nullopt;
    }
    case KeyType::string_list: {
      const auto* list = std::get_if<std::vector<std::string>>(&given);
      if (list == nullptr) return wrong_type("an array of strings");
      if (!b.contains(static_cast<double>(list->size())))
        return Problem{std::to_string(list->size()) + " names", expected, ""};
      for (std::size_t k = 0; k < list->size(); ++k)
        if ((*list)[k].empty()) return Problem{"an empty string", expected, "[" + std::to_string(k) + "]"};
      out = *list;
      return std::nullopt;
    }
    case KeyType::number_or_round: {
      if (const auto* s = std::get_if<std::string>(&given)) {
        out = *s;
        return std::nullopt;
      }
      double v;
      if (const auto* d = std::get_if<double>(&given)) v = *d;
      else if (const auto* i = std::get_if<std::int64_t>(&given)) v = static_cast<double>(*i);
      else return Problem{given_type + " is not a number or a round name", expected, ""};
      if (auto p = check_number(b, v, expected_number(b))) return p;
      out = v;
      return std::nullopt;
    }
    case KeyType::table:
    case KeyType::table_array: return wrong_type("a table");
  }
  return std::nullopt;
}

void finish(study::StudyConfig& config) {
  config.leg.chain = leg::rebuilt(config.leg.chain);
}

void finish_and_validate(study::StudyConfig& config, const std::function<void(const std::string& path,
                         const std::string& what, const std::string& expected)>& error) {
  try {
    finish(config);
    study::validate_rounds(config);
  } catch (const InputError& e) {
    // "<key>: <value> is not allowed; expected <allowed>" → the config's message form.
    std::string what = e.what(), expected = "a config the study accepts";
    if (what.starts_with(e.key() + ": ")) what.erase(0, e.key().size() + 2);
    if (const auto at = what.find("; expected "); at != std::string::npos) {
      expected = what.substr(at + 11);
      what.resize(at);
    }
    error(e.key().empty() ? "rounds" : e.key(), what, expected);
  }
}

namespace {

// Shortest round-trip form, always with a '.' or exponent so TOML reads it back as a float.
std::string toml_number(double v) {
  std::string s = format_number(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// A TOML basic string; every control character (U+0000–U+001F and U+007F, which TOML forbids raw) escaped.
std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (u < 0x20 || u == 0x7f) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(u));
      out += buffer;
    } else {
      out += ch;
    }
  }
  out += '"';
  return out;
}

}  // namespace

std::string toml_value(const ConfigKey& key, const ConfigValue& value) {
  if (key.type == KeyType::choice) return toml_string(key.choices[static_cast<std::size_t>(std::get<std::int64_t>(value))]);
  switch (value.index()) {
    case 1: return std::get<bool>(value) ? "true" : "false";
    case 2: return std::to_string(std::get<std::int64_t>(value));
    case 3: return toml_number(std::get<double>(value));
    case 4: return toml_string(std::get<std::string>(value));
    case 5: {
      const auto& r = std::get<std::array<double, 2>>(value);
      return std::string("[").append(toml_number(r[0])).append(", ").append(toml_number(r[1])).append("]");
    }
    case 6: {
      std::string out = "[";
      for (const std::string& s : std::get<std::vector<std::string>>(value))
        out.append(out.size() > 1 ? ", " : "").append(toml_string(s));
      return out + "]";
    }
    default: return "";
  }
}

}  // namespace detail

namespace {

std::string one_of(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list.append(list.empty() ? "" : ", ").append(n);
  return "one of " + list;
}

bool is_table_array(const std::string& table_path) {
  if (const ConfigKey* key = find_key(table_path)) return key->type == KeyType::table_array;
  return !children_of(table_path + "[]").empty();
}

std::string key_error(std::string_view path, const std::string& what, const std::string& expected) {
  return "key '" + std::string(path) + "': " + what + "; expected " + expected;
}

// What `path` names, walked segment by segment from the top so that the first segment that names nothing is
// the one reported (as the loader reports the first unknown key of a file); also its table path and index.
struct Resolved {
  PathKind kind = PathKind::table;
  std::string table_path;  // "robot.links[].mass_kg"
  int index = -1;
};

Resolved resolve_path(const study::StudyConfig& config, std::string_view path) {
  Resolved r;
  std::string concrete;  // the path walked so far, as the user wrote it
  std::size_t at = 0;
  while (!path.empty() && at <= path.size()) {
    const std::size_t dot = std::min(path.find('.', at), path.size());
    const std::string_view segment = path.substr(at, dot - at);
    const std::size_t open = segment.find('[');
    const std::string name(segment.substr(0, open));
    const std::string parent = r.table_path;
    concrete += (concrete.empty() ? "" : ".") + name;
    if (r.kind == PathKind::value)
      throw InputError(key_error(path, concrete.substr(0, concrete.rfind('.')) + " is a value, not a table",
                                 "a key path that ends there"));
    const std::vector<std::string> allowed = children_of(parent);
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      throw InputError(key_error(concrete, "unknown key", one_of(allowed)));
    r.table_path += (r.table_path.empty() ? "" : ".") + name;
    if (is_table_array(r.table_path)) {
      if (open == std::string_view::npos) {
        r.kind = PathKind::table_array;
        if (dot < path.size())
          throw InputError(key_error(path, concrete + " is a table array", concrete + "[INDEX]." +
                                     std::string(path.substr(dot + 1)) + ", INDEX from 0"));
      } else {
        const std::string_view digits = segment.substr(open + 1, segment.size() - open - 2);
        int index = 0;
        bool ok = segment.back() == ']' && !digits.empty() && digits.size() <= 8;
        for (char ch : digits) {
          ok = ok && ch >= '0' && ch <= '9';
          index = ok ? index * 10 + (ch - '0') : 0;
        }
        if (!ok) throw InputError(key_error(std::string(concrete).append(segment.substr(open)), "not an index",
                                            concrete + "[INDEX], INDEX an integer from 0"));
        const ConfigKey* array = find_key(r.table_path);
        const auto count = array ? std::get<std::int64_t>(array->access.get(config, -1)) : 0;
        concrete.append("[").append(std::to_string(index)).append("]");
        if (index >= count)
          throw InputError(key_error(concrete, "no such element", "an index below " + std::to_string(count) +
                                     ", the number of [[" + r.table_path + "]] tables"));
        r.table_path += "[]";
        r.index = index;
        r.kind = PathKind::table;
      }
    } else {
      if (open != std::string_view::npos)
        throw InputError(key_error(std::string(concrete).append(segment.substr(open)),
                                   concrete + " is not a table array", concrete + " without an index"));
      const ConfigKey* key = find_key(r.table_path);
      r.kind = key != nullptr && key->type != KeyType::table ? PathKind::value : PathKind::table;
    }
    at = dot + 1;
  }
  return r;
}

// The key a concrete path names, with its element index; throws for a path that names no key or element.
std::pair<const ConfigKey*, int> resolve(const study::StudyConfig& config, std::string_view path) {
  const Resolved r = resolve_path(config, path);
  const ConfigKey* key = find_key(r.table_path);
  if (key == nullptr)  // a table the key table does not list on its own ("slip", "rounds[0]")
    throw InputError(key_error(path, "a table", "a key inside it, " + one_of(children_of(r.table_path))));
  return {key, r.index};
}

}  // namespace

std::string table_path_of(std::string_view path) { return detail::normalize(path).first; }

PathKind path_kind(const study::StudyConfig& config, std::string_view path) {
  return resolve_path(config, path).kind;
}

std::string expected_at(const study::StudyConfig& config, std::string_view path) {
  const auto [key, index] = resolve(config, path);
  return detail::expected_text(*key, detail::bounds_for(*key, config, index));
}

ConfigValue get(const study::StudyConfig& config, std::string_view path) {
  const auto [key, index] = resolve(config, path);
  if (key->type == KeyType::table)
    throw InputError(key_error(path, "a table", "a key inside it, " + one_of(children_of(key->path))));
  ConfigValue v = key->access.get(config, index);
  if (key->type == KeyType::choice && std::holds_alternative<std::int64_t>(v))
    return std::string(key->choices[static_cast<std::size_t>(std::get<std::int64_t>(v))]);
  return v;
}

void set(study::StudyConfig& config, std::string_view path, const ConfigValue& value) {
  const std::pair<std::string, ConfigValue> one{std::string(path), value};
  set(config, std::span(&one, 1));
}

void set(study::StudyConfig& config, std::span<const std::pair<std::string, ConfigValue>> values) {
  study::StudyConfig c = config;
  std::vector<std::string> lines;
  std::set<std::string> given;
  const auto error = [&](const std::string& path, const std::string& what, const std::string& expected) {
    lines.push_back("key '" + path + "': " + what + "; expected " + expected);
  };
  for (const auto& [path, value] : values) {
    const auto [key, index] = resolve(c, path);
    ConfigValue accepted;
    if (key->path.starts_with("robot.urdf")) {  // URDF import (issue 14) reads files: the loader's alone
      error(path, "cannot be set by key path", "a config file's [robot] urdf (the loader imports it into [[robot.links]])");
      continue;
    }
    if (key->type == KeyType::table || key->type == KeyType::table_array) {
      if (key->type == KeyType::table_array && std::holds_alternative<std::int64_t>(value) &&
          key->bounds.contains(static_cast<double>(std::get<std::int64_t>(value)))) {
        key->access.set(c, index, value);  // a new count: fresh entries
        continue;
      }
      error(path, detail::type_name(value) + " cannot be set here", "a key inside it, or a number of entries " +
            detail::expected_text(*key, std::nullopt));
      continue;
    }
    const auto bounds = detail::bounds_for(*key, c, index);
    if (!bounds) {
      given.insert(path);  // not used with the other keys' values: the checks across keys say why
      continue;
    }
    if (auto p = detail::accept(*key, bounds, value, detail::type_name(value), accepted)) {
      error(path + p->suffix, p->what, p->expected);
      continue;
    }
    key->access.set(c, index, accepted);
    given.insert(path);
  }
  // Every key that has a value now counts as given and is checked again, as a loaded file's would be: a value
  // set here may change what another key allows (a round's x.param the range of its x.min).
  if (lines.empty()) {
    for (const ConfigKey& key : config_keys()) {
      if (key.type == KeyType::table || key.type == KeyType::table_array) continue;
      const std::string_view array = detail::array_of(key.path);
      const std::int64_t count = array.empty() ? 1 : std::get<std::int64_t>(find_key(array)->access.get(c, -1));
      for (int k = 0; k < count; ++k) {
        const int index = array.empty() ? -1 : k;
        const std::string path = detail::concrete(key.path, index);
        const ConfigValue v = get(c, path);
        if (std::holds_alternative<std::monostate>(v)) continue;
        given.insert(path);
        const auto bounds = detail::bounds_for(key, c, index);
        ConfigValue unused;
        if (!bounds) continue;
        if (auto p = detail::accept(key, bounds, v, detail::type_name(v), unused))
          error(path + p->suffix, p->what, p->expected);
      }
    }
  }
  if (lines.empty()) {
    // A table counts as given: set() sees the resolved config, where every table is there.
    const auto is_given = [&](const std::string& p) {
      if (given.contains(p)) return true;
      const ConfigKey* k = find_key(detail::normalize(p).first);
      return k != nullptr && (k->type == KeyType::table || k->type == KeyType::table_array);
    };
    detail::check_across_keys(c, {is_given, [](const std::string&) { return false; }, error});
  }
  if (lines.empty()) detail::finish_and_validate(c, error);
  if (!lines.empty()) {
    std::string message;
    for (const std::string& line : lines) message.append(message.empty() ? "" : "\n").append(line);
    throw InputError(message);
  }
  config = std::move(c);
}

}  // namespace seareq::io
