// seareq.Config: the study's configuration (study::StudyConfig), read and written through the io layer's TOML
// loader and writer, so that every value a Python user sets passes the checks and messages of the command line.
#include <sstream>

#define TOML_EXCEPTIONS 1
#include <toml++/toml.h>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"
#include "seareq/study/config.hpp"

namespace py = pybind11;

namespace seareq::python {
namespace {

using study::StudyConfig;

// Key-path access ("sampling.n", "robot.links[0].mass_kg") over the TOML tree that io::to_toml writes: a value
// is read from that tree and a new value is set in it and the whole tree loaded again, so that the loader's
// checks apply. (When the config schema offers key-path access, these go.)
struct PathStep {
  std::string key;
  std::optional<std::size_t> index;  // "links[0]"
};

std::vector<PathStep> parse_path(const std::string& path) {
  std::vector<PathStep> steps;
  std::stringstream parts(path);
  for (std::string part; std::getline(parts, part, '.');) {
    PathStep step;
    const auto bracket = part.find('[');
    step.key = part.substr(0, bracket);
    if (bracket != std::string::npos) {
      const auto close = part.find(']', bracket);
      if (close != part.size() - 1 || close == bracket + 1)
        throw py::key_error("config key '" + path + "': expected KEY or KEY[INDEX] between the dots");
      step.index = std::stoul(part.substr(bracket + 1, close - bracket - 1));
    }
    if (step.key.empty()) throw py::key_error("config key '" + path + "': an empty key between the dots");
    steps.push_back(step);
  }
  if (steps.empty()) throw py::key_error("config key '': expected a key path such as 'sampling.n'");
  return steps;
}

py::object to_python(const toml::node& node) {
  if (const auto* t = node.as_table()) {
    py::dict d;
    for (auto&& [key, value] : *t) d[py::str(std::string(key.str()))] = to_python(value);
    return d;
  }
  if (const auto* a = node.as_array()) {
    py::list l;
    for (const toml::node& value : *a) l.append(to_python(value));
    return l;
  }
  if (const auto* v = node.as_boolean()) return py::bool_(v->get());
  if (const auto* v = node.as_integer()) return py::int_(v->get());
  if (const auto* v = node.as_floating_point()) return py::float_(v->get());
  if (const auto* v = node.as_string()) return py::str(v->get());
  throw py::type_error("config value of a type seareq does not use");
}

// A Python value as a TOML node: bool, int, float, str, and lists and dicts of them.
std::unique_ptr<toml::node> to_toml_node(const py::handle& value, const std::string& path) {
  if (py::isinstance<py::bool_>(value)) return std::make_unique<toml::value<bool>>(value.cast<bool>());
  if (py::isinstance<py::int_>(value)) return std::make_unique<toml::value<int64_t>>(value.cast<int64_t>());
  if (py::isinstance<py::float_>(value)) return std::make_unique<toml::value<double>>(value.cast<double>());
  if (py::isinstance<py::str>(value)) return std::make_unique<toml::value<std::string>>(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    auto table = std::make_unique<toml::table>();
    for (auto [k, v] : value.cast<py::dict>()) table->insert_or_assign(k.cast<std::string>(), std::move(*to_toml_node(v, path)));
    return table;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    auto array = std::make_unique<toml::array>();
    for (py::handle v : value) array->push_back(std::move(*to_toml_node(v, path)));
    return array;
  }
  // Other numbers (numpy's integer and float scalars).
  if (py::hasattr(value, "__index__")) return std::make_unique<toml::value<int64_t>>(value.cast<int64_t>());
  if (py::hasattr(value, "__float__")) return std::make_unique<toml::value<double>>(value.cast<double>());
  throw py::type_error("config key '" + path + "': a " + std::string(py::str(value.get_type().attr("__name__"))) +
                       " is not a config value; expected a bool, int, float, str, or a list or dict of them");
}

toml::table config_tree(const StudyConfig& config) { return toml::parse(io::to_toml(config)); }

// The node at `steps` in `root`; nullptr when absent.
toml::node* find(toml::table& root, const std::vector<PathStep>& steps, std::size_t count) {
  toml::node* node = &root;
  for (std::size_t k = 0; k < count && node != nullptr; ++k) {
    toml::table* table = node->as_table();
    node = table ? table->get(steps[k].key) : nullptr;
    if (node != nullptr && steps[k].index) {
      toml::array* array = node->as_array();
      node = array && *steps[k].index < array->size() ? array->get(*steps[k].index) : nullptr;
    }
  }
  return node;
}

py::object get_item(const StudyConfig& config, const std::string& path) {
  const auto steps = parse_path(path);
  toml::table root = config_tree(config);
  const toml::node* node = find(root, steps, steps.size());
  if (node == nullptr) throw py::key_error("config key '" + path + "' is not in the config (see docs/config.md)");
  return to_python(*node);
}

// Loading the edited tree reports positions in a text the user never saw: each message keeps "key '…': …".
std::string without_positions(const std::string& message) {
  std::istringstream lines(message);
  std::string out;
  for (std::string line; std::getline(lines, line);) {
    const auto key = line.find("key '");
    out += (out.empty() ? "" : "\n") + (key == std::string::npos ? line : line.substr(key));
  }
  return out;
}

void set_item(StudyConfig& config, const std::string& path, const py::object& value) {
  const auto steps = parse_path(path);
  toml::table root = config_tree(config);
  toml::node* parent = find(root, steps, steps.size() - 1);
  const PathStep& last = steps.back();
  toml::table* table = parent ? parent->as_table() : nullptr;
  if (table == nullptr) throw py::key_error("config key '" + path + "': its parent is not a table of the config");
  std::unique_ptr<toml::node> node = to_toml_node(value, path);
  if (last.index) {
    toml::array* array = table->get(last.key) ? table->get(last.key)->as_array() : nullptr;
    if (array == nullptr || *last.index >= array->size())
      throw py::key_error("config key '" + path + "': no such element");
    array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(*last.index), std::move(*node));
  } else {
    table->insert_or_assign(last.key, std::move(*node));
  }
  std::ostringstream text;
  text << root;
  try {
    config = io::load_config_text(text.str(), "config");
  } catch (const InputError& e) {
    throw InputError(without_positions(e.what()));
  }
}

}  // namespace

void bind_config(py::module_& m) {
  py::class_<StudyConfig> c(m, "Config", R"(The study's configuration: every parameter of the method, in the units its key names.

Keys and their units, defaults and allowed ranges are those of the TOML config file (docs/config.md), reached by
key path: config["sampling.n"] = 500, config["robot.links"][0]["mass_kg"], config["robot.links[0].mass_kg"] = 0.2.
Every assignment is checked as the command line checks a config file; a value that is not allowed raises
seareq.InputError (a ValueError) with the same message, and leaves the config unchanged.)");
  c.def(py::init([] { return study::paper_study(); }), "The paper's study (the same as Config.default()).");
  c.def_static("default", &study::paper_study,
               "The paper's study, as `seareq run` runs it without a config file: N = 300 IHS samples of the Table 1 "
               "box, rounds I-III.");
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
  c.def("__getitem__", &get_item, py::arg("key"),
        "The value at a key path ('sampling.n', 'robot.links', 'rounds[0].x'), as a Python bool, int, float, str, "
        "list or dict (a copy: assign through the config to change it). KeyError when absent.");
  c.def("__setitem__", &set_item, py::arg("key"), py::arg("value"),
        "Sets the value at a key path and checks the whole config as a config file is checked.");
  c.def("__contains__", [](const StudyConfig& config, const std::string& path) {
    try {
      get_item(config, path);
      return true;
    } catch (const py::key_error&) {
      return false;
    }
  });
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
}

}  // namespace seareq::python
