#pragma once
// The report's figures and tables, each a piece of HTML (an SVG inside a <figure>, or a <table>) built from a
// results directory read by results_dir.hpp. Elements carry stable classes and data attributes so that a
// test can count what was drawn against the result files:
//
//   heatmap_figure       <svg id="heatmap-<round>">: one <rect class="cell" data-round data-x data-y
//                        data-rmse-m> per grid point; <rect class="colorbar-step">; <path class="chosen">
//                        at the chosen corner; <circle class="pareto"> per Pareto corner; a hatched <rect
//                        class="meets" data-round data-x data-y> over each grid point whose pooled RMSE meets the
//                        round's threshold, and <line class="threshold" data-threshold-m> on the colour bar.
//                        The frontier: one <path class="frontier" data-round d="M x,y L x,y …"> through every refined
//                        crossing of round-<name>-frontier.csv; the requirement point <path class="requirement-point"
//                        data-x data-y data-refined> (non-lookup rounds) and <g class="ci95" data-lo data-hi data-along>,
//                        the 95 % bootstrap interval of its crossing.
//   lookup_figure        <svg id="lookup">: one <g class="panel" data-round data-param data-as-function-of> per lookup
//                        round and per refined requirement, with one <circle class="lookup-point" data-at data-bound
//                        data-lo data-hi> per refined crossing of the frontier file's lines along data-param, <circle
//                        class="lookup-edge"> per edge, <polygon class="lookup-band"> (ci95) and <polyline class="lookup">;
//                        per actuator point of data.actuators within the panel's range <circle class="actuator-point"
//                        data-label data-at data-value data-bound data-margin> (its margin to the interpolated bound,
//                        ≥ 1 meets it; NaN where no refined crossing brackets it), stated in the caption too.
//   trajectory_figure    <svg id="trajectories">: per shown sample one panel <g class="panel" data-role
//                        data-t-end-ms> with <polyline class="trajectory ideal"> and <polyline class="trajectory
//                        sea" data-omega-n-hz data-xi> per ωn; its time axis ends at the sample's stance time.
//   tracking_error_figure <svg id="tracking-error">: the same panels with one <polyline class="error sea"
//                        data-omega-n-hz data-xi> per ωn, y_SEA − y_ideal in mm.
//   frequency_figure     <svg id="frequency">: <polyline class="bode" data-omega-n-hz data-xi>, |τs/τd| of Eq. 10 at
//                        the required ωn and ξ of requirements.json; <line class="bandwidth" data-bandwidth-hz> at
//                        its bandwidth_hz_min; four <polyline class="spectrum …" data-joint data-statistic>, the
//                        median and 95th percentile over ok samples of the knee and ankle torques' amplitude spectra
//                        (spectrum.csv, io/spectrum.hpp).
//   coverage_figure      <svg id="coverage">: 6 panels <g class="panel" data-x data-y>, each one <circle
//                        class="sample" data-id data-status> per row of samples.csv.
//   torque_speed_figure  <svg id="torque-speed">: per joint a panel <g class="panel" data-joint> with one
//                        <circle class="point"> per row of joints.csv and <rect class="envelope">.
//
//   studied_table        <table id="studied-table">: one <tr class="studied" data-group data-key> per item of the
//                        run's config (robot, controller, gaits, SEA, criteria).
//
// Every legend entry is a <g class="legend-item">, placed outside the plot frames (<rect class="frame">), so that a
// test can check from the rendered boxes that no entry overlaps another, a frame, or the edge of its figure.
//
// A figure whose data is absent (no rounds, no ok sample) says so in a paragraph instead of plotting.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "seareq/report/results_dir.hpp"

namespace seareq::report {

std::string requirement_tables(const ResultsData& data);
std::string studied_table(const ResultsData& data);  // a note instead when data.config is empty
std::string heatmap_figure(const ResultsData& data, const RoundTable& round, int figure_number);
// A leg-design round (requirements.json "design": true): <svg id="design-<round>">, one <rect class="cell"
// data-round data-x data-y data-reachable-fraction> per leg, labelled with the fraction of gaits reached and
// the repeated round's bound (design.cpp).
std::string design_figure(const RoundTable& round, int figure_number);
std::string lookup_figure(const ResultsData& data, int figure_number);

// The margins lookup_figure draws: per lookup panel and actuator point of data.actuators within its range, the
// actuator's value of the bound's parameter over the bound interpolated at its own value of the other one
// (`bound_word` "ωn_min": value/bound; "…_max": bound/value; ≥ 1 meets it; NaN where no refined crossing
// brackets it, i.e. unless both neighbouring lines crossed). `seareq check --study` states them on check.html.
struct LookupMargin {
  std::string round, param, other, bound_word, label;
  double at, value, bound, margin;
};
std::vector<LookupMargin> lookup_margins(const ResultsData& data);
// One margin as a sentence (HTML-escaped): "knee: ωn 35 against ωn_min 46.29 at its Ks = 100, margin 0.756 …".
std::string lookup_margin_text(const LookupMargin& margin);
std::string lookup_margin_plain_text(const LookupMargin& margin);  // the same, unescaped: for the terminal
// Meets the bound (ωn ≥ ωn_min, Ks ≤ Ks_max: an actuator at 0 under a maximum meets it with an infinite margin);
// false where no refined crossing brackets it.
bool meets_bound(const LookupMargin& margin);
// As check.json's "lookup_margins": per margin its round, param (the bound's), bound_word, other (where it is
// interpolated), label, at, value, bracketed (false: no refined crossing on both sides, no bound), bound (when
// bracketed), margin (when finite) and meets.
nlohmann::json lookup_margins_json(const std::vector<LookupMargin>& margins);
std::string trajectory_figure(const ResultsData& data, int figure_number);
std::string tracking_error_figure(const ResultsData& data, int figure_number);
std::string frequency_figure(const ResultsData& data, int figure_number);
std::string coverage_figure(const ResultsData& data, int figure_number);
std::string torque_speed_figure(const ResultsData& data, int figure_number);

// dir/config.toml loaded (std::nullopt when absent); throws InputError (one line per problem) when malformed.
std::optional<study::StudyConfig> load_studied_config(const std::filesystem::path& dir);

// Display name of a config key with its unit: "ωn [Hz]", "ξ [–]", "Ks [N·m/rad]", "ρ [1/s]".
std::string axis_title(const std::string& key);
// The unit alone: "Hz", "N·m/rad", "1/s", "" for ξ.
std::string unit_text(const std::string& key);
// The bare symbol: "ωn", "ξ", "Ks", "ρ" (the key itself when unknown).
std::string symbol(const std::string& key);

}  // namespace seareq::report
