// Writing a config: every key of the table, in table order, so that loading the text gives the same config
// (numbers in their shortest round-trip form). Keys below an element of a table array ("rounds[].x.min") are
// written as inline tables ("x = { param = …, min = … }").
#include <sstream>

#include "config_detail.hpp"
#include "seareq/io/config.hpp"

namespace seareq::io {

std::string to_toml(const study::StudyConfig& c) {
  std::ostringstream out;
  out << "# seareq study config: every key (docs/config.md). Units are in the key names.\n";
  const auto keys = config_keys();
  std::string table = "\x01";  // the table whose header was written last (none yet)
  for (std::size_t i = 0; i < keys.size();) {
    const std::string_view array = detail::array_of(keys[i].path);
    if (array.empty()) {
      const ConfigKey& key = keys[i++];
      if (key.type == KeyType::table || key.type == KeyType::table_array) continue;
      const ConfigValue value = key.access.get(c, -1);
      if (std::holds_alternative<std::monostate>(value)) continue;
      const std::string_view parent = detail::parent_of(key.path);
      if (parent != table) {
        table = parent;
        out << "\n[" << table << "]\n";
      }
      out << detail::leaf_of(key.path) << " = " << detail::toml_value(key, value) << '\n';
      continue;
    }
    // The run of keys of one table array, written element by element.
    std::size_t end = i;
    while (end < keys.size() && detail::array_of(keys[end].path) == array) ++end;
    const std::string prefix = std::string(array) + "[].";
    const auto count = std::get<std::int64_t>(find_key(array)->access.get(c, -1));
    if (array == "robot.links" && !c.urdf.path.empty()) {  // URDF import (issue 14): where the links came from
      out << "\n# Imported from the URDF \"" << c.urdf.resolved_path << "\" (FNV-1a " << c.urdf.fnv1a64
          << "; urdf = \"" << c.urdf.path << "\"), joints";
      for (const std::string& joint : c.urdf.joints) out << " '" << joint << "'";
      out << " from the body down, tip '" << c.urdf.tip << "'.\n";
    }
    for (int k = 0; k < count; ++k) {
      out << "\n[[" << array << "]]\n";
      std::string inline_table;  // the sub-table being written inline, "" when none
      const auto close = [&] {
        if (!inline_table.empty()) out << " }\n";
        inline_table.clear();
      };
      bool first_in_inline = true;
      for (std::size_t j = i; j < end; ++j) {
        const ConfigKey& key = keys[j];
        if (key.type == KeyType::table) continue;
        const ConfigValue value = key.access.get(c, k);
        if (std::holds_alternative<std::monostate>(value)) continue;
        const std::string rest = key.path.substr(prefix.size());
        const auto dot = rest.find('.');
        const std::string sub = dot == std::string::npos ? "" : rest.substr(0, dot);
        if (sub != inline_table) {
          close();
          inline_table = sub;
          if (!sub.empty()) out << sub << " = {";
          first_in_inline = true;
        }
        if (sub.empty()) {
          out << rest << " = " << detail::toml_value(key, value) << '\n';
        } else {
          out << (first_in_inline ? " " : ", ") << rest.substr(dot + 1) << " = " << detail::toml_value(key, value);
          first_in_inline = false;
        }
      }
      close();
    }
    table = std::string(array) + "[]";
    i = end;
  }
  return out.str();
}

}  // namespace seareq::io
