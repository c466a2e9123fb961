// Loading a config: every key of the TOML file is matched against the key table (config_keys*.cpp), checked
// and set in table order; then the checks across keys (config_cross.cpp). Every problem is collected with its
// FILE:LINE:COL.
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#define TOML_EXCEPTIONS 1
#include <toml++/toml.h>

#include "config_detail.hpp"
#include "config_tables.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"

namespace seareq::io {
namespace {

using detail::concrete;
using detail::Problem;

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date/time";
  }
}

// A scalar node as a value (a table, an array or a date/time as nothing: the key's check names its type).
ConfigValue value_of(const toml::node& node) {
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* i = node.as_integer()) return std::int64_t{i->get()};
  if (const auto* d = node.as_floating_point()) return d->get();
  if (const auto* b = node.as_boolean()) return b->get();
  if (const auto* a = node.as_array(); a != nullptr && a->is_homogeneous(toml::node_type::string)) {
    std::vector<std::string> list;
    for (const toml::node& e : *a) list.push_back(e.as_string()->get());
    return list;
  }
  return std::monostate{};
}

std::string dotted(std::string_view prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : std::string(prefix).append(".").append(key);
}

bool has_children(const std::string& table_path) {
  for (const ConfigKey& key : config_keys())
    if (key.path.starts_with(table_path + ".")) return true;
  return false;
}

class Loader {
 public:
  // `hidden_prefix` is left out of the key names the messages print (an actuator file's "actuator.").
  Loader(std::string source, const toml::table& root, std::string hidden_prefix = "")
      : source_(std::move(source)), root_(root), hidden_prefix_(std::move(hidden_prefix)) {
    locations_[""] = root.source();
  }

  void error_at(const toml::source_region& where, const std::string& key, const std::string& what,
                const std::string& expected) {
    const auto line = where.begin.line == 0 ? 1u : where.begin.line;
    const auto column = where.begin.column == 0 ? 1u : where.begin.column;
    const std::string shown = !hidden_prefix_.empty() && key.starts_with(hidden_prefix_) ? key.substr(hidden_prefix_.size()) : key;
    errors_.push_back(source_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": key '" + shown +
                      "': " + what + "; expected " + expected);
    failed_.insert(key);
  }
  // At the key's own position, or its nearest enclosing table's.
  void error(const std::string& key, const std::string& what, const std::string& expected) {
    std::string p = key;
    while (!p.empty() && !locations_.contains(p)) {
      const auto cut = p.back() == ']' ? p.rfind('[') : p.rfind('.');
      p.resize(cut == std::string::npos ? 0 : cut);
    }
    error_at(locations_.at(p), key, what, expected);
  }
  const std::vector<std::string>& errors() const { return errors_; }

  // Unknown keys, anywhere in the file.
  void check_unknown(const toml::table& table, const std::string& table_path, const std::string& path) {
    const std::vector<std::string> allowed = children_of(table_path);
    for (auto&& [key, node] : table) {
      const std::string name(key.str());
      const std::string child = dotted(table_path, name);
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string list;
        for (const std::string& a : allowed) list.append(list.empty() ? "" : ", ").append(a);
        error_at(key.source(), dotted(path, name), "unknown key", "one of " + list);
      } else if (const toml::table* t = node.as_table(); t != nullptr && has_children(child)) {
        check_unknown(*t, child, dotted(path, name));
      } else if (const toml::array* a = node.as_array(); a != nullptr && has_children(child + "[]")) {
        for (std::size_t k = 0; k < a->size(); ++k)
          if (const toml::table* e = a->get(k)->as_table())
            check_unknown(*e, child + "[]", dotted(path, name) + "[" + std::to_string(k) + "]");
      }
    }
  }

  // Every key of the table, in table order.
  void apply(study::StudyConfig& c) {
    for (const ConfigKey& key : config_keys()) {
      const std::string_view array = detail::array_of(key.path);
      const int count = array.empty() ? 1 : counts_[std::string(array)];
      for (int k = 0; k < count; ++k) apply_one(key, array.empty() ? -1 : k, c);
    }
  }

  detail::KeyReport report(bool actuator_file = false) {
    return {[this](const std::string& p) { return given_.contains(p); },
            [this](const std::string& p) { return failed_.contains(p); },
            [this](const std::string& p, const std::string& what, const std::string& expected) {
              error(p, what, expected);
            },
            actuator_file};
  }

 private:
  // The table at a concrete path ("rounds[1].x"), or nullptr when absent or (reported once) not a table.
  const toml::table* table_at(const std::string& path) {
    if (path.empty()) return &root_;
    const toml::table* parent = table_at(std::string(detail::parent_of(path)));
    if (parent == nullptr) return nullptr;
    std::string leaf(detail::leaf_of(path));
    const toml::node* node = nullptr;
    if (leaf.back() == ']') {
      const auto open = leaf.find('[');
      const toml::node* array = parent->get(leaf.substr(0, open));
      const auto index = std::stoul(leaf.substr(open + 1));
      node = array != nullptr && array->is_array() ? array->as_array()->get(index) : nullptr;
    } else {
      node = parent->get(leaf);
    }
    if (node == nullptr) return nullptr;
    if (!node->is_table()) {
      if (reported_.insert(path).second) error_at(node->source(), path, type_name(*node) + " is not a table", "a table");
      return nullptr;
    }
    locations_.emplace(path, node->source());
    return node->as_table();
  }

  void apply_one(const ConfigKey& key, int index, study::StudyConfig& c) {
    const std::string path = concrete(key.path, index);
    const std::string parent(detail::parent_of(path));
    const toml::table* table = table_at(parent);
    if (table == nullptr) return;
    const toml::node* node = table->get(detail::leaf_of(path));
    if (node == nullptr) {
      if (key.required)
        error_at(table->source(), path, "missing",
                 key.expected.empty() ? detail::expected_text(key, std::nullopt) : std::string(key.expected));
      return;
    }
    given_.insert(path);
    locations_.emplace(path, node->source());
    if (!key.needs.empty()) {
      const std::string needed = parent + "." + std::string(key.needs);
      if (!given_.contains(needed) || failed_.contains(needed)) return;  // reported there
    }
    const std::optional<Bounds> bounds = detail::bounds_for(key, c, index);
    if (!bounds) return;  // not used with the other keys' values: the checks across keys say so
    switch (key.type) {
      case KeyType::table:
        table_at(path);  // reports a value that is not a table
        return;
      case KeyType::table_array: {
        const toml::array* a = node->as_array();
        if (a == nullptr || !a->is_array_of_tables() || !bounds->contains(static_cast<double>(a->size()))) {
          error_at(node->source(), path,
                   a == nullptr ? type_name(*node) + " is not an array of tables"
                                : std::to_string(a->size()) + " entries (or not all tables)",
                   std::string(key.expected));
          return;
        }
        counts_[path] = static_cast<int>(a->size());
        key.access.set(c, index, static_cast<std::int64_t>(a->size()));
        return;
      }
      case KeyType::range: {
        const toml::array* a = node->as_array();
        const std::string expected = detail::expected_text(key, bounds);
        if (a == nullptr || a->size() != 2) {
          error_at(node->source(), path,
                   a == nullptr ? type_name(*node) + " is not an array"
                                : "an array of " + std::to_string(a->size()) + " values",
                   expected);
          return;
        }
        std::array<double, 2> ends{};
        bool numbers = true;
        for (std::size_t e = 0; e < 2; ++e) {
          const toml::node& end = *a->get(e);
          if (!end.is_number()) {
            error_at(end.source(), path + "[" + std::to_string(e) + "]", type_name(end) + " is not a number",
                     expected_number(*bounds));
            numbers = false;
          } else {
            ends[e] = end.value<double>().value_or(0.0);
          }
        }
        if (numbers) set_checked(key, index, *bounds, ends, "an array", *node, c);
        return;
      }
      default: set_checked(key, index, *bounds, value_of(*node), type_name(*node), *node, c);
    }
  }

  void set_checked(const ConfigKey& key, int index, const Bounds& bounds, const ConfigValue& given,
                   const std::string& given_type, const toml::node& node, study::StudyConfig& c) {
    ConfigValue accepted;
    const std::string path = concrete(key.path, index);
    if (const std::optional<Problem> p = detail::accept(key, bounds, given, given_type, accepted)) {
      const toml::node* at = &node;
      if (!p->suffix.empty()) at = node.as_array()->get(p->suffix == "[0]" ? 0 : 1);
      error_at(at->source(), path + p->suffix, p->what, p->expected);
      failed_.insert(path);
      return;
    }
    key.access.set(c, index, accepted);
  }

  std::string source_;
  const toml::table& root_;
  std::string hidden_prefix_;
  std::vector<std::string> errors_;
  std::map<std::string, toml::source_region> locations_;  // concrete path → where it is in the file
  std::set<std::string> given_, failed_, reported_;
  std::map<std::string, int> counts_;                      // table array → its entries in the file
};

// Every problem, one per line, as one InputError.
[[noreturn]] void throw_errors(const std::vector<std::string>& errors) {
  std::string message;
  for (const std::string& line : errors) message.append(message.empty() ? "" : "\n").append(line);
  throw InputError(message);
}

}  // namespace

study::StudyConfig detail::load_actuator_tables(const toml::table& root, const std::string& source) {
  Loader loader(source, root, "actuator.");
  study::StudyConfig c = study::paper_study();
  loader.check_unknown(root, "", "");
  loader.apply(c);
  detail::check_actuators(c, loader.report(true));
  if (!loader.errors().empty()) throw_errors(loader.errors());
  return c;
}

study::StudyConfig load_config_text(std::string_view text, const std::string& source,
                                    const std::filesystem::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                     ": invalid TOML: " + std::string(e.description()));
  }
  Loader loader(source, root);
  study::StudyConfig c = study::paper_study();
  loader.check_unknown(root, "", "");
  loader.apply(c);
  detail::import_urdf_links(c, base_dir, loader.report());
  detail::check_across_keys(c, loader.report());  // skips what a key's own check refused
  if (loader.errors().empty()) detail::finish_and_validate(c, loader.report().error);
  if (!loader.errors().empty()) throw_errors(loader.errors());
  return c;
}

study::StudyConfig load_config_file(const std::filesystem::path& path) {
  // A directory, a device or a pipe is not a config; nor is a file far larger than any config could be.
  constexpr std::uintmax_t kMaxBytes = 1 << 20;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  const std::string where = path.string() + ":1:1: ";
  if (ec || !std::filesystem::exists(status))
    throw InputError(where + "cannot read the config file; expected a readable TOML file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(where + "not a regular file; expected a readable TOML file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxBytes)
    throw InputError(where + "the file has " + std::to_string(size) + " bytes; expected a TOML file of at most 1 MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where + "cannot read the config file; expected a readable TOML file");
  std::ostringstream text;
  text << in.rdbuf();
  return load_config_text(text.str(), path.string(), path.parent_path());
}

std::string fnv1a64_hex(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

}  // namespace seareq::io
