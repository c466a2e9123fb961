#pragma once
// The page of `seareq check` (docs/check.md): check.html, one self-contained file (inline CSS and SVG, no
// scripts, nothing fetched) in the style of report.html, built from the check's result in memory:
//
//   <p id="verdict" class="verdict pass|fail">   the one-line verdict (study::check_verdict) and the threshold
// Only the joints the leg has (CheckResult::links: a two-link leg has no ankle row or column).
//   <table id="actuator-table">   one <tr class="actuator" data-joint data-model> per joint: parameters, a
//                                  physical SEA's Eq. 6–9 equivalent and warnings, limits; then
//                                  <p id="controller">: the impedance controller's sampling and sensors
//   <table id="reason-table">     one <tr class="reason" data-reason data-count> per failing reason
//   <table id="limit-table">      per SEA joint and quantity one <tr class="limit" data-joint data-quantity
//                                  data-peak data-limit>: peak motor torque, peak motor speed, peak deflection
//                                  against the actuator's limits, and the time at each torque bound
//   <table id="margin-table">     with a study (--study): one <tr class="margin" data-joint data-param data-margin>
//                                  per requirement (io::check_margins); a paragraph saying how to get it otherwise
//   <svg id="check-operating">    per SEA joint one <circle class="operating" data-joint data-id data-speed-rad-s
//                                  data-torque-nm> per gait (its peak motor speed and torque) and, with a torque
//                                  limit, <polyline class="torque-speed-line given" data-joint>: what the limits allow
//   <svg id="check-rmse">         one <circle class="gait" data-id data-rmse-m data-pass> per gait, its RMSE
//                                  against the threshold <line class="threshold" data-threshold-m>
//   <table id="gait-table">       one <tr class="gait" data-id data-pass> per gait: status, RMSE, pass, reason and
//                                  each SEA joint's peaks
//
// Everything a user supplied (file names, the threshold's source, warnings, reasons) is HTML-escaped.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "seareq/io/check_results.hpp"
#include "seareq/report/figures.hpp"
#include "seareq/sim/actuated_trial.hpp"
#include "seareq/study/check.hpp"

namespace seareq::report {

// What the page names as its inputs.
struct CheckSources {
  std::string actuator_file;  // as given on the command line
  std::string config_file;    // empty: the paper's study
  // With --study: the actuator's margins on the study's lookup panels (figures.hpp lookup_margins, e.g. its ωn
  // against ωn_min at its own Ks), each an <li class="lookup-margin" data-round data-param data-margin>.
  std::vector<LookupMargin> lookup_margins;
};

// The lookup margins of `actuators` on a finished study's results (DIR of `seareq check --study DIR`); empty
// when DIR lacks the round files the lookup needs or they do not read (requirements.json alone gives the
// threshold only), and then *why_none, when given, says why in one line. links: the leg's (a two-link leg's
// ankle is no actuator point).
std::vector<LookupMargin> study_lookup_margins(const std::filesystem::path& study_dir, const sim::ActuatorSet& actuators,
                                               int links, std::string* why_none = nullptr);

// The page's operating-point figure (check_operating.cpp); "" when no joint is a SEA.
std::string check_operating_figure(const study::CheckResult& result, const sim::ActuatorSet& actuators);

std::string check_html(const study::CheckResult& result, const sim::ActuatorSet& actuators,
                       const std::optional<io::StudyRequirements>& study, const CheckSources& sources);

// Writes dir/check.html atomically (dir must exist) and returns its path; EnvironmentError when it cannot.
std::filesystem::path write_check_page(const study::CheckResult& result, const sim::ActuatorSet& actuators,
                                       const std::optional<io::StudyRequirements>& study, const CheckSources& sources,
                                       const std::filesystem::path& dir);

}  // namespace seareq::report
