// seareq trial: one gait sample through the pipeline's stages, as one JSON object on stdout.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "seareq/core/error.hpp"
#include "seareq/core/units.hpp"
#include "seareq/io/config.hpp"
#include "seareq/io/trial.hpp"
#include "seareq/sim/leg_trial.hpp"
#include "seareq/slip/shooting.hpp"

namespace seareq::app {
namespace {

struct TrialArgs {
  std::string config_file;
  double l0_m = 0.0, u_m_s = 0.0, v_m_s = 0.0, theta0_deg = 0.0;
  double mass_kg = 3.0, gravity_m_s2 = kStandardGravity;
  double min_fold_deg = 10.0;
  std::string posture = "pantograph";
  std::string knee = "forward";
  std::string trajectory_path;
  std::string sea_spec;
  std::string sea_initial = "steady";
};

void require(bool ok, const char* key, double value, const char* allowed) {
  if (!ok) throw InputError(key, format_number(value), allowed);
}

void validate(const TrialArgs& a) {
  io::validate_touchdown(a.l0_m, a.u_m_s, a.v_m_s, a.theta0_deg, {"--l0", "--u", "--v", "--theta0-deg"});
  require(std::isfinite(a.mass_kg) && a.mass_kg > 0.0, "--mass", a.mass_kg, "a body mass > 0 kg");
  require(std::isfinite(a.gravity_m_s2) && a.gravity_m_s2 > 0.0, "--g", a.gravity_m_s2, "gravity > 0 m/s^2");
  require(std::isfinite(a.min_fold_deg) && a.min_fold_deg > 0.0 && a.min_fold_deg < 180.0, "--min-fold-deg",
          a.min_fold_deg, "an interior joint angle in (0, 180) deg");
  if (a.posture != "pantograph") throw InputError("--posture", a.posture, "pantograph");
  if (a.knee != "forward" && a.knee != "backward") throw InputError("--knee", a.knee, "forward or backward");
  if (a.sea_initial != "steady" && a.sea_initial != "unloaded")
    throw InputError("--sea-initial", a.sea_initial, "steady or unloaded");
}

// The leg of the config (robot, controller, integration), or the paper's; explicit flags override it.
sim::LegSetup leg_setup(const TrialArgs& a, const study::StudyConfig& config, const CLI::App& cmd) {
  const bool given = [&] {
    for (const char* flag : {"--mass", "--g", "--min-fold-deg", "--knee"})
      if (cmd.count(flag) > 0) return true;
    return false;
  }();
  if (!a.config_file.empty() && !given) return config.leg;
  sim::LegSetup setup = config.leg;
  if (!a.config_file.empty()) {
    // A config's robot with some flags changed: its links and controller, the flags' mass, gravity, posture.
    const leg::LegChain& c = config.leg.chain;  // two or three links
    const double mass = cmd.count("--mass") > 0 ? a.mass_kg : c.body_mass_kg;
    const double g = cmd.count("--g") > 0 ? a.gravity_m_s2 : c.gravity_m_s2;
    setup.chain = leg::make_leg_chain(c.links, mass, g);
    std::visit(
        [&](auto& rule) {  // the config's posture rule, with the flags' knee branch and fold margin
          if (cmd.count("--knee") > 0)
            rule.knee = a.knee == "forward" ? leg::KneeBranch::forward : leg::KneeBranch::backward;
          if (cmd.count("--min-fold-deg") > 0) rule.min_fold_rad = deg_to_rad(a.min_fold_deg);
        },
        setup.posture);
    return setup;
  }
  // The paper leg (Table 2) carrying the trial's body mass.
  const leg::ChainModel<3> paper = leg::paper_leg(leg::MassModel::distal_point, a.gravity_m_s2);
  setup.chain = leg::make_chain<3>(paper.links, a.mass_kg, a.gravity_m_s2);
  setup.posture = leg::make_pantograph(a.knee == "forward" ? leg::KneeBranch::forward : leg::KneeBranch::backward,
                                       deg_to_rad(a.min_fold_deg));
  return setup;
}

void setup_trial(CLI::App& root) {
  auto args = std::make_shared<TrialArgs>();
  CLI::App* cmd = root.add_subcommand(
      "trial",
      "Run one gait sample through the stages: Shooting K (slip), the ideal leg (leg) and, with --sea, the SEA "
      "leg (sea); prints one JSON object");
  cmd->add_option("config", args->config_file,
                  "study config (TOML, docs/config.md) for the robot, controller, integration and SEA settings; "
                  "default: the paper study's");
  cmd->add_option("--l0", args->l0_m, "SLIP rest leg length [m]")->required();
  cmd->add_option("--u", args->u_m_s, "horizontal touchdown velocity, forward positive [m/s]")->required();
  cmd->add_option("--v", args->v_m_s, "vertical touchdown velocity, up positive [m/s]")->required();
  cmd->add_option("--theta0-deg", args->theta0_deg, "leg angle from the vertical at touchdown [deg]")->required();
  cmd->add_option("--mass", args->mass_kg, "body mass carried by the leg [kg]")->capture_default_str();
  cmd->add_option("--g", args->gravity_m_s2, "gravitational acceleration [m/s^2]")->capture_default_str();
  cmd->add_option("--min-fold-deg", args->min_fold_deg, "smallest interior angle at ankle and knee [deg]")
      ->capture_default_str();
  cmd->add_option("--posture", args->posture, "posture rule of the redundant leg: pantograph")->capture_default_str();
  cmd->add_option("--knee", args->knee, "knee branch: forward (cat-like) or backward")->capture_default_str();
  cmd->add_option("--trajectory", args->trajectory_path, "write the time histories to this CSV file");
  CLI::Option* sea_option = cmd->add_option(
      "--sea", args->sea_spec, "SEA of knee and ankle (Eq. 10): omega_n_hz=W,xi=X,ks=K,rho=R [Hz, -, N*m/rad, 1/s] (wn_hz also accepted)");
  cmd->add_option("--sea-initial", args->sea_initial, "SEA initial state: steady or unloaded")->capture_default_str();
  cmd->callback([args, sea_option, cmd] {
    validate(*args);
    const study::StudyConfig study_config =
        args->config_file.empty() ? study::paper_study() : io::load_config_file(args->config_file);
    const sim::LegSetup setup = leg_setup(*args, study_config, *cmd);
    const slip::SlipParams params{args->l0_m, args->u_m_s, args->v_m_s, deg_to_rad(args->theta0_deg),
                                  setup.chain.body_mass_kg, setup.chain.gravity_m_s2};
    const std::optional<actuator::SeaParams> sea =
        sea_option->count() == 0 ? std::nullopt : std::optional(io::parse_sea_spec(args->sea_spec));
    std::optional<sim::SeaConfig> sea_config;
    if (sea) {
      const actuator::SeaInitial initial = cmd->count("--sea-initial") == 0 ? study_config.sea_initial
                                           : args->sea_initial == "steady"  ? actuator::SeaInitial::steady
                                                                            : actuator::SeaInitial::unloaded;
      sea_config = sim::SeaConfig{*sea, *sea, initial, false};
    }
    const io::TrialRun run = io::run_trial(setup, study_config.shooting, params, sea_config);
    const nlohmann::json out = io::trial_json(run);
    if (!args->trajectory_path.empty()) {
      std::ofstream file(args->trajectory_path);
      if (!file) throw InputError("--trajectory", args->trajectory_path, "a writable file path");
      io::write_trajectory_csv(file, run);
      file.close();  // a full disk shows only now (e.g. /dev/full)
      if (!file) throw EnvironmentError("--trajectory " + args->trajectory_path + ": cannot write (" + std::strerror(errno) + ")");
    }
    std::cout << out.dump(2) << '\n';
  });
}

}  // namespace

SEAREQ_COMMAND(20, setup_trial);

}  // namespace seareq::app
