#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/io/config.hpp"

namespace seareq::io {
namespace {

// Shortest round-trip form, always with a '.' or exponent so TOML reads it back as a float.
std::string num(double v) {
  std::string s = format_number(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// Degrees from radians: the shortest decimal whose conversion back gives the same radians.
std::string deg(double rad) {
  for (int digits = 15; digits <= 17; ++digits) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, rad_to_deg(rad));
    if (deg_to_rad(std::strtod(buffer, nullptr)) == rad) return num(std::strtod(buffer, nullptr));
  }
  return num(rad_to_deg(rad));
}

std::string str(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(ch));
      out += buffer;
    } else {
      out += ch;
    }
  }
  out += '"';
  return out;
}

std::string value(const study::ValueSource& v) { return v.from_round.empty() ? num(v.value) : str(v.from_round); }

std::string range(const sampling::ParameterRange& r) {
  std::string s = "[";
  return s.append(num(r.lo)).append(", ").append(num(r.hi)).append("]");
}

void tolerances(std::ostream& out, const ode::Tolerances& t) {
  out << "abs_tol = " << num(t.abs) << "\nrel_tol = " << num(t.rel) << "\ninitial_step_s = " << num(t.initial_step_s)
      << "\nmax_step_s = " << num(t.max_step_s) << '\n';
}

std::string axis(const study::Axis& a) {
  std::string s = "{ param = ";
  s.append(str(study::key_of(a.param))).append(", min = ").append(value(a.min)).append(", max = ");
  return s.append(value(a.max)).append(", points = ").append(std::to_string(a.points)).append(" }");
}

}  // namespace

std::string to_toml(const study::StudyConfig& c) {
  std::ostringstream out;
  const auto& chain = c.leg.chain;
  const auto& posture = std::get<leg::Pantograph>(c.leg.posture);
  out << "# seareq study config: every key (docs/config.md). Units are in the key names.\n\n";
  out << "[robot]\ng_m_s2 = " << num(chain.gravity_m_s2) << "\nbody_mass_kg = " << num(chain.body_mass_kg)
      << "\nmass_model = " << str(c.mass_model == leg::MassModel::distal_point ? "distal_point" : "uniform_rod")
      << "\nposture = \"pantograph\"\nknee = " << str(posture.knee == leg::KneeBranch::forward ? "forward" : "backward")
      << "\nmin_fold_deg = " << deg(posture.min_fold_rad) << '\n';
  for (const leg::Link& link : chain.links) {
    out << "\n[[robot.links]]\nlength_m = " << num(link.length_m) << "\nmass_kg = " << num(link.mass_kg)
        << "\ncom_offset_m = " << num(link.com_offset_m) << "\ninertia_kg_m2 = " << num(link.inertia_com_kg_m2) << '\n';
  }
  out << "\n[controller]\nkp_per_s2 = " << num(c.leg.gains.kp_per_s2) << "\nkd_per_s = " << num(c.leg.gains.kd_per_s)
      << '\n';
  const auto& r = c.box.ranges;
  out << "\n[slip.box]\nl0_m = " << range(r[0]) << "\nu_m_s = " << range(r[1]) << "\nv_m_s = " << range(r[2])
      << "\ntheta0_deg = " << range(r[3]) << '\n';
  out << "\n[sampling]\nmethod = " << str(sampling::to_string(c.sampling.method)) << "\nn = " << c.sampling.n
      << "\nseed = " << c.sampling.seed << "\nduplication = " << c.sampling.duplication
      << "\njitter = " << (c.sampling.jitter ? "true" : "false") << '\n';
  const auto& s = c.shooting;
  out << "\n[shooting]\nk_dimless_min = " << num(s.k_dimless_min) << "\nk_dimless_max = " << num(s.k_dimless_max)
      << "\nscan_points = " << s.scan_points << "\nk_rel_tol = " << num(s.k_rel_tol)
      << "\nsymmetry_tol = " << num(s.symmetry_tol) << "\nt_max_s = " << num(s.stance.t_max_s)
      << "\ncollapse_fraction = " << num(s.stance.collapse_fraction) << "\n\n[shooting.integration]\n";
  tolerances(out, s.stance.tolerances);
  out << "\n[integration]\n";
  tolerances(out, c.leg.tolerances);
  out << "t_max_s = " << num(c.leg.t_max_s) << '\n';
  out << "\n[sea]\ninitial = " << str(c.sea_initial == actuator::SeaInitial::steady ? "steady" : "unloaded")
      << "\nrmse_points = " << c.leg.rmse_points
      << "\nideal_actuators = " << (c.ideal_actuators_in_rounds ? "true" : "false") << "\n\n[sea.integration]\n";
  tolerances(out, c.leg.sea_tolerances);
  for (const study::RoundSpec& round : c.rounds) {
    out << "\n[[rounds]]\nname = " << str(round.name) << "\nx = " << axis(round.x) << "\ny = " << axis(round.y)
        << "\nfixed = { " << study::key_of(round.fixed[0].param) << " = " << value(round.fixed[0].value) << ", "
        << study::key_of(round.fixed[1].param) << " = " << value(round.fixed[1].value) << " }\ncriterion = { kind = "
        << str(study::to_string(round.criterion.kind));
    if (round.criterion.kind != study::Criterion::Kind::rmse_of_round) out << ", value = " << num(round.criterion.value);
    if (!round.criterion.round.empty()) out << ", round = " << str(round.criterion.round);
    out << " }\n";
  }
  out << "\n[requirements]\n";
  for (study::SeaParam p : study::kSeaParams)
    out << study::key_of(p) << " = " << str(study::to_string(c.demanding[static_cast<int>(p)])) << '\n';
  out << "\n[output]\ndir = " << str(c.output_dir) << '\n';
  return out.str();
}

}  // namespace seareq::io
