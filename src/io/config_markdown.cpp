// docs/config.md from the key table: one table of keys per section, with the prose of config_sections.cpp.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "config_detail.hpp"
#include "seareq/core/error.hpp"

namespace seareq::io {
namespace {

std::string interval(const Bounds& b) {
  const bool has_lo = std::isfinite(b.lo), has_hi = std::isfinite(b.hi);
  if (!has_lo && !has_hi) return "any finite number";
  if (!has_hi) return (b.lo_open ? "> " : "≥ ") + format_number(b.lo) + (b.hi_open ? "" : ", or `inf`");
  if (!has_lo) return (b.hi_open ? "< " : "≤ ") + format_number(b.hi);
  return std::string(b.lo_open ? "(" : "[").append(format_number(b.lo)).append(", ").append(format_number(b.hi)).append(b.hi_open ? ")" : "]");
}

std::string allowed(const ConfigKey& key) {
  switch (key.type) {
    case KeyType::number:
      // Bounds that depend on another key and are not given here are described below the table.
      return key.bounds_at != nullptr && !std::isfinite(key.bounds.lo) && !std::isfinite(key.bounds.hi)
                 ? "see below" : interval(key.bounds);
    case KeyType::integer:
      return "integer in [" + std::to_string(static_cast<long long>(key.bounds.lo)) + ", " +
             std::to_string(static_cast<long long>(key.bounds.hi)) + "]";
    case KeyType::boolean: return "`true`, `false`";
    case KeyType::choice: {
      std::string s;
      for (std::string_view c : key.choices) s.append(s.empty() ? "" : ", ").append("`\"").append(c).append("\"`");
      for (const auto& [alias, current] : key.choice_aliases)
        s.append(" (`\"").append(alias).append("\"`, the old name of `\"").append(current).append("\"`, is still read)");
      return s;
    }
    case KeyType::range: return "`[min, max]`, min < max, each in " + interval(key.bounds);
    case KeyType::number_or_round:
      return (key.bounds_at != nullptr ? std::string("the parameter's range") : interval(key.bounds)) +
             ", or an earlier round's name";
    case KeyType::string:
    case KeyType::string_list:
    case KeyType::table: return std::string(key.expected.empty() ? "a table" : key.expected);
    case KeyType::table_array:
      return key.bounds.lo == key.bounds.hi ? "exactly " + format_number(key.bounds.lo) + " tables"
                                            : interval(key.bounds) + " tables";
  }
  return "";
}

// The default as the file would spell it: from the paper study (an element's from its first entry, or from a
// fresh round), unless the table says otherwise.
std::string default_of(const ConfigKey& key) {
  if (!key.default_doc.empty()) return std::string(key.default_doc);
  if (key.required) return "required";
  if (key.type == KeyType::table) return "–";
  study::StudyConfig c = study::paper_study();
  if (detail::array_of(key.path) == "rounds") c.rounds.assign(1, {});
  const ConfigValue v = key.access.get(c, detail::array_of(key.path).empty() ? -1 : 0);
  if (std::holds_alternative<std::monostate>(v)) return "–";
  return std::string("`").append(detail::toml_value(key, v)).append("`");
}

std::string escape_cell(std::string s) {
  for (std::size_t at = s.find('|'); at != std::string::npos; at = s.find('|', at + 2)) s.replace(at, 1, "\\|");
  return s;
}

// The section a key belongs to: the longest prefix it starts with (or equals, for a table array's own key).
const ConfigSection* section_of(const ConfigKey& key) {
  const ConfigSection* best = nullptr;
  for (const ConfigSection& s : config_sections()) {
    if (s.prefix.empty()) continue;
    std::string bare(s.prefix);
    if (bare.ends_with("[]")) bare.resize(bare.size() - 2);
    const bool in = key.path.starts_with(std::string(s.prefix) + ".") || key.path == bare;
    if (in && (best == nullptr || s.prefix.size() > best->prefix.size())) best = &s;
  }
  return best;
}

std::string axes_table() {
  std::ostringstream out;
  out << "| parameter | unit | allowed | harder to build | description |\n|---|---|---|---|---|\n";
  for (const RoundAxis& a : round_axes()) {
    out << "| `" << a.key << "` | " << (a.unit.empty() ? "–" : a.unit) << " | " << interval(a.bounds) << " | "
        << study::to_string(a.demanding) << " | " << a.doc << " |\n";
  }
  // The swept keys (issues 14 and 18): any of these paths is a round axis too.
  for (const SweepableKey& k : sweepable_keys()) {
    const ConfigKey* key = find_key(k.table_path);
    if (key == nullptr) throw std::logic_error("swept key " + std::string(k.table_path) + " is not in the key table");
    Bounds b = key->bounds;
    if (k.zero_is_none && b.lo <= 0.0) b = {0.0, b.hi, true, b.hi_open};
    out << "| `" << k.table_path << "` | " << (key->unit.empty() ? "–" : key->unit) << " | " << interval(b) << " | "
        << (k.robot ? "– (leg design)" : study::to_string(k.demanding)) << " | " << k.why << " |\n";
  }
  std::string s = out.str();
  s.pop_back();
  return s;
}

}  // namespace

std::string config_markdown() {
  std::ostringstream out;
  for (const ConfigSection& section : config_sections()) {
    out << (section.prefix.empty() ? "# " : "\n## ") << section.title << "\n";
    if (!section.intro.empty()) out << '\n' << section.intro << '\n';
    std::string rows;
    for (const ConfigKey& key : config_keys()) {
      if (section.prefix.empty() || section_of(key) != &section) continue;
      std::string name = key.path.size() > section.prefix.size() ? key.path.substr(section.prefix.size() + 1)
                                                                  : "[[" + key.path + "]]";
      if (key.type == KeyType::table_array) name = "[[" + key.path + "]]";
      rows += "| `" + name + "` | " + (key.unit.empty() ? "–" : std::string(key.unit)) + " | " +
              escape_cell(default_of(key)) + " | " + escape_cell(allowed(key)) + " | " + escape_cell(key.doc) +
              " |\n";
    }
    if (!rows.empty()) out << "\n| key | unit | default | allowed | description |\n|---|---|---|---|---|\n" << rows;
    if (!section.notes.empty()) {
      std::string notes(section.notes);
      if (const auto at = notes.find("@AXES@"); at != std::string::npos) notes.replace(at, 6, axes_table());
      out << '\n' << notes << '\n';
    }
  }
  return out.str();
}

}  // namespace seareq::io
