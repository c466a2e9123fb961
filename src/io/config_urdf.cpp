// URDF import in the config loader (issue 14): [robot] urdf, urdf_joints and urdf_tip name a leg in a URDF file;
// after every key has been set, the file is read (relative to the config file) and its segments replace the
// config's [[robot.links]]. The imported values must pass the [[robot.links]] keys' own checks, so that the
// written config, which spells them out, loads back to the same chain.
#include <fstream>
#include <sstream>

#include "config_detail.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/urdf.hpp"

namespace seareq::io::detail {
namespace {

constexpr std::uintmax_t kMaxUrdfBytes = 16u << 20;  // a whole robot's description is well under a megabyte

// "<where>: <what>; expected <allowed>" (an importer message) → its what and allowed parts.
std::pair<std::string, std::string> split_message(const std::string& message) {
  const auto at = message.find("; expected ");
  if (at == std::string::npos) return {message, "a URDF leg the importer accepts"};
  return {message.substr(0, at), message.substr(at + 11)};
}

bool read_text(const std::filesystem::path& file, std::string& text) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec) || std::filesystem::file_size(file, ec) > kMaxUrdfBytes || ec)
    return false;
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::ostringstream out;
  out << in.rdbuf();
  text = out.str();
  return true;
}

// Every field of every imported segment against its [[robot.links]] key; false (reported) when one is refused.
bool links_accepted(const UrdfLeg& leg, const KeyReport& r) {
  static constexpr const char* kFields[] = {"length_m", "mass_kg", "com_offset_m", "com_lateral_m", "inertia_kg_m2"};
  bool ok = true;
  for (std::size_t k = 0; k < leg.links.size(); ++k) {
    const leg::Link& link = leg.links[k];
    const double values[] = {link.length_m, link.mass_kg, link.com_offset_m, link.com_lateral_m,
                             link.inertia_com_kg_m2};
    for (std::size_t f = 0; f < std::size(kFields); ++f) {
      const ConfigKey& key = *find_key(std::string("robot.links[].") + kFields[f]);
      ConfigValue unused;
      if (auto p = accept(key, key.bounds, values[f], "a float", unused)) {
        r.error("robot.urdf", "segment " + std::to_string(k + 1) + " (joint '" + leg.segments[k].joint + "') has " +
                                  kFields[f] + " " + p->what,
                p->expected);
        ok = false;
      }
    }
  }
  return ok;
}

}  // namespace

void import_urdf_links(study::StudyConfig& c, const std::filesystem::path& base_dir, const KeyReport& r) {
  const char* const kNeeded[] = {"robot.urdf_joints", "robot.urdf_tip"};
  if (!r.given("robot.urdf")) {
    for (const char* key : kNeeded)
      if (r.given(key)) r.error(key, "given without robot.urdf", "robot.urdf = \"<file>\" as well, or neither");
    return;
  }
  if (r.failed("robot.urdf")) return;
  bool ok = true;
  for (const char* key : kNeeded) {
    if (!r.given(key)) {
      r.error(key, "missing (robot.urdf is given)", std::string(find_key(key)->expected));
      ok = false;
    } else if (r.failed(key)) {
      ok = false;
    }
  }
  for (const char* key : {"robot.links", "robot.mass_model"}) {
    if (r.given(key)) {
      r.error(key, "given with robot.urdf", "either robot.urdf or [[robot.links]] and mass_model (the URDF gives "
                                            "every link's mass, COM and inertia)");
      ok = false;
    }
  }
  if (!ok) return;

  std::filesystem::path file = c.urdf.path;
  if (file.is_relative()) file = base_dir / file;
  file = file.lexically_normal();
  std::string text;
  if (!read_text(file, text)) {
    r.error("robot.urdf", "cannot read \"" + file.string() + "\"",
            "a readable URDF file of at most 16 MiB, its path relative to the config file");
    return;
  }
  UrdfLeg leg;
  try {
    leg = import_urdf_leg_text(text, file.string(), c.urdf.joints, c.urdf.tip);
  } catch (const InputError& e) {
    const auto [what, expected] = split_message(e.what());
    r.error("robot.urdf", what, expected);
    return;
  }
  if (!links_accepted(leg, r)) return;
  c.leg.chain.links = leg.links;  // two or three segments, as urdf_joints names (its bounds)
  c.urdf.resolved_path = std::filesystem::absolute(file).lexically_normal().string();
  c.urdf.fnv1a64 = fnv1a64_hex(text);
}

}  // namespace seareq::io::detail
