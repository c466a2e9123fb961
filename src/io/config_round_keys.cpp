// Swept keys (issues 14 and 18): the numeric actuator, controller and robot keys a [[rounds]] axis may name
// besides the four SEA parameters (`x = { param = "actuator.knee.peak_torque_nm", … }`). Each entry points
// at a key of the one key table (config_keys*.cpp) for its type, unit, bounds and accessors; this table adds
// only which way the key is harder to build and whether it changes the leg.
#include <limits>
#include <stdexcept>

#include "config_detail.hpp"
#include "config_keys.hpp"
#include "seareq/core/error.hpp"

namespace seareq::io {

using study::Demanding;

std::span<const SweepableKey> sweepable_keys() {
  static const std::array<SweepableKey, 61> keys = [] {
    std::array<SweepableKey, 61> k{};
    std::size_t n = 0;
    // One entry per joint table: the same key of [actuator.all], [actuator.ankle], [actuator.knee], [actuator.hip].
    // The physical model's directions follow its Eq. 10 equivalent (Eqs. 6–9: ωn² = Ks Kp Ka / Jm,
    // ξ = Ks Kd Ka / (2 ωn Jm), Jm = N² Jr), as the SEA parameters' do. Not swept: a parametric table's Eq. 10
    // values (the round's own SEA parameters) and a physical Ks (the SEA parameter Ks is "lower is harder", yet a
    // physical Ks raises ωn and ξ together: no one direction holds for both).
    static constexpr std::array<const char*, 13> leaves{
        "peak_torque_nm", "no_load_speed_rad_s", "max_deflection_rad", "rotor_inertia_kg_m2", "rotor_damping_nms_per_rad",
        "derivative_filter_hz", "gear_ratio", "kp", "kd", "ka", "torque_loop_rate_hz", "deflection_counts_per_rev",
        "torque_noise_nm"};
    static constexpr std::array<SweepableKey, leaves.size()> kind{{
        {"", Demanding::higher, false, true, "a stronger motor (0: no limit, the most capable, so an axis stays above 0)"},
        {"", Demanding::higher, false, true, "a faster motor (0: no limit)"},
        {"", Demanding::higher, false, true, "more spring travel (0: no limit)"},
        {"", Demanding::lower, false, false, "a lighter rotor"},
        {"", Demanding::lower, false, false, "less friction"},
        {"", Demanding::higher, false, false, "a faster torque loop (a wider derivative filter)"},
        {"", Demanding::lower, false, false, "a rotor reflected less (Jm = N² Jr: ωn and ξ fall as 1/N; the limits are joint-side)"},
        {"", Demanding::higher, false, false, "a stiffer torque loop (ωn grows as √Kp, Eq. 6; ξ falls as 1/√Kp)"},
        {"", Demanding::higher, false, false, "more derivative action (ξ grows with Kd, Eq. 8)"},
        {"", Demanding::higher, false, false, "more amplifier gain (ωn and ξ grow as √Ka, Eqs. 6 and 8)"},
        {"", Demanding::higher, false, true, "a faster torque loop (0: continuous, so an axis stays above 0)"},
        {"", Demanding::higher, false, true, "a finer spring-deflection sensor (0: infinite)"},
        {"", Demanding::lower, false, true, "a quieter torque sensor (0: none, so an axis stays above 0)"},
    }};
    static const std::array<std::string, 4 * leaves.size()> paths = [] {
      std::array<std::string, 4 * leaves.size()> out;
      std::size_t m = 0;
      for (const char* table : {"all", "ankle", "knee", "hip"})
        for (const char* leaf : leaves) out[m++] = std::string("actuator.") + table + "." + leaf;
      return out;
    }();
    for (std::size_t j = 0; j < paths.size(); ++j) {
      k[n] = kind[j % leaves.size()];
      k[n++].table_path = paths[j];
    }
    k[n++] = {"controller.rate_hz", Demanding::higher, false, true, "a faster controller (0: continuous, so an axis stays above 0)"};
    k[n++] = {"controller.encoder_counts_per_rev", Demanding::higher, false, true, "a finer encoder (0: infinite)"};
    k[n++] = {"controller.angle_noise_rad", Demanding::lower, false, false, "a quieter angle sensor"};
    // A wider filter lags the measured joint rates less; it also passes more of the encoder's quantisation and
    // the angle noise, so with coarse or noisy sensors a line can fail at its demanding end too (the terminal
    // then says so). 0 is "unfiltered", the widest, as 0 is "no limit" for a limit.
    k[n++] = {"controller.velocity_filter_hz", Demanding::higher, false, true,
              "a wider velocity filter: less lag on the joint rates (0: unfiltered, so an axis stays above 0)"};
    // Leg-design keys: no requirement is derived along them (a design round reports per point), so the
    // direction only orders the report's axes.
    k[n++] = {"robot.body_mass_kg", Demanding::higher, true, false, "leg design: the body the leg carries"};
    k[n++] = {"robot.links[].length_m", Demanding::higher, true, false, "leg design: a segment's length"};
    k[n++] = {"robot.links[].mass_kg", Demanding::higher, true, false, "leg design: a segment's mass"};
    k[n++] = {"robot.min_fold_deg", Demanding::higher, true, false, "leg design: the fold margin of the posture rule"};
    k[n++] = {"robot.ankle_knee_ratio", Demanding::higher, true, false, "leg design: the coupled posture rule's ratio"};
    if (n != k.size()) throw std::logic_error("sweepable_keys: the table's size");
    return k;
  }();
  return keys;
}

const SweepableKey* sweepable_key(std::string_view path) {
  const std::string table = table_path_of(path);
  for (const SweepableKey& k : sweepable_keys())
    if (k.table_path == table) return &k;
  return nullptr;
}

namespace {

// Keys a designer may expect to sweep that are not round axes, and why (also in their doc strings).
std::string why_not_an_axis(std::string_view path) {
  const std::string table = table_path_of(path);
  const auto leaf_is = [&table](std::string_view leaf) {
    return table.starts_with("actuator.") && table.size() > leaf.size() && table.ends_with(leaf) &&
           table[table.size() - leaf.size() - 1] == '.';
  };
  if (leaf_is("ks_nm_per_rad"))
    return "for a parametric table sweep the round's own \"ks\"; for a "
           "physical one, with its gains fixed a stiffer spring raises ωn and ξ (Eqs. 6 and 8) and couples the load "
           "more (Eq. 10), so neither direction is harder to build and no bound \"Ks ≥\" or \"Ks ≤\" would mean "
           "one thing; sweep kp, kd or ka at the spring you have, or \"ks\" with a parametric table";
  static constexpr std::array<std::array<const char*, 2>, 4> kEq10{
      {{"omega_n_hz", "omega_n_hz"}, {"bandwidth_hz", "omega_n_hz"}, {"xi", "xi"}, {"rho_per_s", "rho"}}};
  for (const auto& [leaf, sea] : kEq10) {
    if (!leaf_is(leaf)) continue;
    std::string reason = "a parametric table's Eq. 10 value is the round's own SEA parameter: sweep \"";
    reason += sea;
    reason += "\" and leave the table's value unset";
    return reason;
  }
  if (table == "controller.delay_samples")
    return "a delay is a whole number of samples, and a round refines "
           "its crossings between grid points as continuous values; run a study (or `seareq check`) per delay, or "
           "sweep controller.rate_hz at the delay you have (the delay in seconds is delay_samples / rate_hz)";
  return "";
}

}  // namespace

std::string check_round_param(std::string_view path) {
  if (study::parse_sea_param(path)) return "";
  if (sweepable_key(path) != nullptr) return "";
  if (std::string reason = why_not_an_axis(path); !reason.empty())
    return detail::in_quotes(path) + " is not a round axis: " + reason;
  if (path.find('[') != std::string_view::npos && detail::normalize(path).second < 0)
    return "unknown parameter " + detail::in_quotes(path) + " (a table-array index is a number: robot.links[1].length_m)";
  return "unknown parameter " + detail::in_quotes(path);
}

study::KeyParam key_param_of(std::string_view path, const std::string& where) {
  const SweepableKey* sweep = sweepable_key(path);
  if (sweep == nullptr) throw InputError(where, std::string(path), "a SEA parameter or a sweepable key");
  const ConfigKey* key = find_key(sweep->table_path);
  if (key == nullptr || key->type != KeyType::number)
    throw InputError(where, std::string(path), "a numeric key");
  const int index = detail::normalize(path).second;
  const double none = sweep->zero_is_none ? 0.0 : std::numeric_limits<double>::infinity();
  study::KeyParam p;
  p.path = std::string(path);
  p.unit = std::string(key->unit);
  p.demanding = sweep->demanding;
  p.robot = sweep->robot;
  // A key not written reads as its "none" (0: no limit; ∞: no filter), the value the model then runs with.
  p.get = [key, index, none](const study::StudyConfig& c) {
    const ConfigValue v = key->access.get(c, index);
    if (const auto* d = std::get_if<double>(&v)) return *d;
    if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
    return none;
  };
  if (sweep->robot) {  // the chain's terms follow its links (make_chain, as the loader finishes a config)
    p.set = [key, index](study::StudyConfig& c, double v) {
      key->access.set(c, index, ConfigValue{v});
      detail::finish(c);
    };
  } else {
    p.set = [key, index](study::StudyConfig& c, double v) { key->access.set(c, index, ConfigValue{v}); };
  }
  return p;
}

}  // namespace seareq::io
