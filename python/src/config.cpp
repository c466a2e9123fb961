// seareq.Config: the study's configuration (study::StudyConfig). Item access goes through the config schema's
// key-path functions (io::path_kind, io::get, io::set), so every value a Python user sets passes the checks of
// the command line's loader and fails with its messages. The Python side (python/seareq/_config.py) adds the
// views of tables and table arrays on top of the primitives bound here.
#include <algorithm>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/config_schema.hpp"
#include "seareq/study/config.hpp"

namespace py = pybind11;

namespace seareq::python {
namespace {

using study::StudyConfig;

// A key path that names nothing: seareq.ConfigKeyError, an InputError that is also a KeyError.
struct KeyPathError : InputError {
  using InputError::InputError;
};

io::PathKind kind_of(const StudyConfig& config, const std::string& path) {
  try {
    return io::path_kind(config, path);
  } catch (const InputError& e) {
    throw KeyPathError(e.what());
  }
}

std::string key_error(const std::string& path, const std::string& what, const std::string& expected) {
  return "key '" + path + "': " + what + "; expected " + expected;
}

// How the messages name a Python value's kind (the loader's names for the TOML kinds).
std::string kind_name(py::handle v) {
  if (py::isinstance<py::bool_>(v)) return "a boolean";
  if (py::isinstance<py::int_>(v)) return "an integer";
  if (py::isinstance<py::float_>(v)) return "a float";
  if (py::isinstance<py::str>(v)) return "a string";
  if (py::isinstance<py::dict>(v)) return "a table";
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) return "an array";
  return "a " + py::str(v.get_type().attr("__name__")).cast<std::string>();
}

py::object python_value(const io::ConfigValue& v) {
  return std::visit(
      [](const auto& x) -> py::object {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>) return py::none();
        else if constexpr (std::is_same_v<T, std::array<double, 2>>) return py::cast(std::vector<double>{x[0], x[1]});
        else return py::cast(x);
      },
      v);
}

// What the loader says a key wants when it is given something else ("a table is not an integer").
std::string wanted(const io::ConfigKey& key) {
  switch (key.type) {
    case io::KeyType::number: return "a number";
    case io::KeyType::integer: return "an integer";
    case io::KeyType::boolean: return "a boolean";
    case io::KeyType::number_or_round: return "a number or a round name";
    case io::KeyType::range: return "an array";
    default: return "a string";
  }
}

// A Python value as the value of the key at `path`: bool, int, float, str (numpy scalars as their Python
// value), and [min, max] for a range. A value of the wrong kind is passed on as a value of a kind the key's own
// check refuses with the loader's message ("a float is not an integer"); what ConfigValue cannot carry (an
// array of three, a table) is refused here in the same form.
io::ConfigValue config_value(const StudyConfig& config, const std::string& path, py::handle given) {
  static const py::object numpy_generic = py::module_::import("numpy").attr("generic");
  py::object v = py::reinterpret_borrow<py::object>(given);
  if (py::isinstance(v, numpy_generic)) v = v.attr("item")();
  if (v.is_none()) return std::monostate{};
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::int_>(v)) {
    try {
      return v.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      throw InputError(key_error(path, py::str(v).cast<std::string>() + " is out of range", io::expected_at(config, path)));
    }
  }
  if (py::isinstance<py::float_>(v)) return v.cast<double>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  const bool sequence = py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v);
  if (!sequence && !py::isinstance<py::dict>(v))
    throw py::type_error("config key '" + path + "': " + kind_name(v) +
                         " is not a config value; expected a bool, int, float, str, or a list or dict of them");
  const io::ConfigKey* key = io::find_key(io::table_path_of(path));
  if (key == nullptr || key->type != io::KeyType::range) {
    if (sequence) return std::array<double, 2>{0.0, 0.0};  // "an array is not …"
    throw InputError(key_error(path, "a table is not " + wanted(*key), io::expected_at(config, path)));
  }
  const std::string expected = io::expected_at(config, path);
  if (!sequence) throw InputError(key_error(path, "a table is not an array", expected));
  const py::sequence ends = v;
  if (ends.size() != 2)
    throw InputError(key_error(path, "an array of " + std::to_string(ends.size()) + " values", expected));
  std::array<double, 2> range{};
  for (std::size_t e = 0; e < 2; ++e) {
    py::object end = ends[e];
    if (py::isinstance(end, numpy_generic)) end = end.attr("item")();
    if (py::isinstance<py::bool_>(end) || !(py::isinstance<py::int_>(end) || py::isinstance<py::float_>(end))) {
      // The loader's message for an end of the range: what each end allows.
      const std::string each = expected.substr(std::min(expected.size(), expected.find("each ") + 5));
      throw InputError(key_error(path + "[" + std::to_string(e) + "]", kind_name(end) + " is not a number", each));
    }
    range[e] = end.cast<double>();
  }
  return range;
}

// The (path, value) pairs that assigning `value` at `path` sets: a value for a key; the keys a dict names for a
// table; for a table array, its new number of entries and then every key its dicts name. `scratch` is the
// config as it would be with the new numbers of entries (so that paths into new entries resolve).
void flatten(StudyConfig& scratch, const std::string& path, py::handle value,
             std::vector<std::pair<std::string, io::ConfigValue>>& out) {
  const auto below = [&](const std::string& name) { return path.empty() ? name : path + "." + name; };
  switch (kind_of(scratch, path)) {
    case io::PathKind::value:
      out.emplace_back(path, config_value(scratch, path, value));
      return;
    case io::PathKind::table: {
      if (!py::isinstance<py::dict>(value))
        throw InputError(key_error(path, kind_name(value) + " is not a table", "a table"));
      for (auto [name, v] : py::reinterpret_borrow<py::dict>(value)) flatten(scratch, below(py::str(name)), v, out);
      return;
    }
    case io::PathKind::table_array: {
      const io::ConfigKey& key = *io::find_key(io::table_path_of(path));
      if (!(py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)))
        throw InputError(key_error(path, kind_name(value) + " is not an array of tables", std::string(key.expected)));
      const py::sequence entries = py::reinterpret_borrow<py::sequence>(value);
      const auto count = static_cast<std::int64_t>(entries.size());
      if (!key.bounds.contains(static_cast<double>(count)))
        throw InputError(key_error(path, std::to_string(count) + " entries (or not all tables)", std::string(key.expected)));
      key.access.set(scratch, -1, count);
      out.emplace_back(path, count);
      for (std::size_t k = 0; k < entries.size(); ++k)
        flatten(scratch, path + "[" + std::to_string(k) + "]", entries[k], out);
      return;
    }
  }
}

// Sets `value` at `path` (a key, a table or a table array), checking the whole config once, as io::set does.
void assign(StudyConfig& config, const std::string& path, const py::object& value) {
  StudyConfig scratch = config;
  std::vector<std::pair<std::string, io::ConfigValue>> values;
  flatten(scratch, path, value, values);
  // In the key table's order, as the loader applies a file (a round's x.param before its x.min); the numbers of
  // entries come before the entries' keys.
  const auto order = [](const std::string& p) { return io::find_key(io::table_path_of(p)) - io::config_keys().data(); };
  std::stable_sort(values.begin(), values.end(),
                   [&](const auto& a, const auto& b) { return order(a.first) < order(b.first); });
  io::set(config, values);
}

}  // namespace

void bind_config(py::module_& m) {
  py::class_<StudyConfig> c(m, "Config", R"(The study's configuration: every parameter of the method, in the units its key names.

Keys and their units, defaults and allowed ranges are those of the TOML config file (docs/config.md), reached by
key path:

    config["sampling.n"] = 500
    config["robot.links"][0]["mass_kg"] = 2.0        # the same as config["robot.links[0].mass_kg"] = 2.0
    config["slip.box"]["u_m_s"] = (1.0, 2.0)         # a range: (min, max)

A key gives its value (bool, int, float, str, or a (min, max) tuple for a range; None for an optional key not
set). A table ("slip.box", "rounds[0]") gives a ConfigTable and a table array ("robot.links", "rounds") a
ConfigArray: live views, so assigning through them changes this config. Assigning a dict to a table sets the
keys it names; assigning a list of dicts to a table array sets its number of entries, then the keys each dict
names (a new [[rounds]] entry starts empty, as in a file).

Every assignment is checked as the command line checks a config file, the whole config at once: a value that
is not allowed raises seareq.InputError (a ValueError) with the loader's message without the file position
("key 'sampling.n': 0 is out of range; expected an integer in [1, 100000]"), and leaves the config unchanged;
a key path that names nothing raises seareq.ConfigKeyError (an InputError and a KeyError).)");
  c.def(py::init([] { return study::paper_study(); }), "The paper's study (the same as Config.default()).");
  c.def_static("default", &study::paper_study,
               "The paper's study, as `seareq run` runs it without a config file (docs/config.md gives every "
               "default): N = 300 IHS samples of the Table 1 box, then its rounds.");
  c.def_static("load", [](const std::filesystem::path& path) { return io::load_config_file(path); }, py::arg("path"),
               "Reads a TOML config file (docs/config.md); absent keys take the paper study's values. Raises "
               "seareq.InputError listing every problem, one per line, as `seareq config FILE` prints them.");
  // A lambda: load_config_text's third parameter (the base directory of a relative [robot] urdf) stays the
  // working directory here.
  c.def_static("from_toml", [](std::string_view text, const std::string& source) { return io::load_config_text(text, source); },
               py::arg("text"), py::arg("source") = "<string>",
               "Parses TOML text as Config.load parses a file; `source` is the name the messages start with.");
  c.def("to_toml", &io::to_toml,
        "The complete config as TOML, every key spelled out (what `seareq config` prints and a run writes to "
        "config.toml); Config.from_toml(c.to_toml()) == c.");
  // The primitives of item access (python/seareq/_config.py builds __getitem__, __setitem__ and the views).
  c.def("_kind", [](const StudyConfig& config, const std::string& path) {
    switch (kind_of(config, path)) {
      case io::PathKind::value: return "value";
      case io::PathKind::table: return "table";
      case io::PathKind::table_array: return "table_array";
    }
    return "";
  });
  c.def("_get", [](const StudyConfig& config, const std::string& path) {
    kind_of(config, path);  // a path that names nothing: ConfigKeyError
    return python_value(io::get(config, path));
  });
  c.def("_children", [](const StudyConfig& config, const std::string& path) {
    kind_of(config, path);
    return io::children_of(io::table_path_of(path));
  });
  c.def("_assign", &assign);
  c.def("__eq__", [](const StudyConfig& a, const StudyConfig& b) { return io::to_toml(a) == io::to_toml(b); });
  c.def("copy", [](const StudyConfig& config) { return config; }, "An independent copy.");
  c.def("__copy__", [](const StudyConfig& config) { return config; });
  c.def("__deepcopy__", [](const StudyConfig& config, py::dict) { return config; }, py::arg("memo"));
  c.def("__repr__", [](const StudyConfig& config) {
    return "<seareq.Config: " + std::to_string(config.sampling.n) + " samples, " + std::to_string(config.rounds.size()) +
           " rounds, output " + config.output_dir + ">";
  });
  c.def(py::pickle([](const StudyConfig& config) { return io::to_toml(config); },
                   [](const std::string& text) { return io::load_config_text(text, "<pickle>"); }));

  // seareq.ConfigKeyError: both an InputError (the loader's message) and a KeyError (what a mapping raises).
  const py::object builtins = py::module_::import("builtins");
  const py::object key_error_type = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "seareq.ConfigKeyError",
      "A key path that names no key of the config, or an element that does not exist. str(e) is the loader's "
      "message: \"key 'sampling.nope': unknown key; expected one of n, seed, method, ...\". Subclass of "
      "seareq.InputError and KeyError.",
      py::make_tuple(m.attr("InputError"), builtins.attr("KeyError")).ptr(), nullptr));
  key_error_type.attr("__str__") = builtins.attr("BaseException").attr("__str__");  // not KeyError's repr
  key_error_type.attr("__module__") = "seareq";
  m.attr("ConfigKeyError") = key_error_type;
  static PyObject* key_error_class = key_error_type.ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const KeyPathError& e) {
      PyErr_SetString(key_error_class, e.what());
    }
  });
}

}  // namespace seareq::python
