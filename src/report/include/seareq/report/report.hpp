#pragma once
// The HTML report of a results directory (issue 6, item 4): one self-contained file (inline CSS and SVG, no
// scripts, no fonts or anything else fetched), with the requirement tables and the paper's Figs. 5–8 plus the
// sampling coverage and the joints' torque–speed envelopes.

#include <filesystem>
#include <string>
#include <string_view>
#include <optional>
#include <vector>

#include "seareq/sim/actuated_trial.hpp"

#include "seareq/report/results_dir.hpp"

namespace seareq::report {

// The pages' shared style sheet (report.html and check.html).
std::string_view page_css();

// The whole page for data already read.
std::string report_html(const ResultsData& data);

// The SEA joints' Eq. 10 points of an actuator set (a physical SEA's Eq. 6–9 equivalent), one per distinct
// point, labelled with its joints and `source`; an ideal joint has none, nor a joint a leg of `links` links lacks
// (a two-link leg's ankle).
std::vector<ActuatorPoint> actuator_points(const sim::ActuatorSet& actuators, const std::string& source, int links);

// Reads dir, writes dir/report.html atomically and returns its path. Throws InputError (one line) when a
// file of dir is missing or malformed, EnvironmentError when report.html cannot be written. The page names
// the directory as `shown_as` when given (a run writes its report in a staging directory, io/transaction.hpp).
// The lookup figure marks an actuator's point: `actuator` when given (`seareq report --actuator FILE`), else the
// study config's [actuator.*] tables when they set every value of their model (study::fixed_actuators).
std::filesystem::path write_report(const std::filesystem::path& dir, const std::filesystem::path& shown_as = {},
                                   const std::optional<sim::ActuatorSet>& actuator = std::nullopt,
                                   const std::string& actuator_source = "");

}  // namespace seareq::report
