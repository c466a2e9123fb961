#pragma once
// The report's figures and tables, each a piece of HTML (an SVG inside a <figure>, or a <table>) built from a
// results directory read by results_dir.hpp. Elements carry stable classes and data attributes so that a
// test can count what was drawn against the result files:
//
//   heatmap_figure       <svg id="heatmap-<round>">: one <rect class="cell" data-round data-x data-y
//                        data-rmse-m> per grid point; <rect class="colorbar-step">; <path class="chosen">
//                        at the chosen corner; <circle class="pareto"> per Pareto corner.
//   trajectory_figure    <svg id="trajectories">: per shown sample one panel <g class="panel" data-role>
//                        with <polyline class="trajectory ideal"> and <polyline class="trajectory sea"
//                        data-omega-n-hz data-xi> per ωn.
//   coverage_figure      <svg id="coverage">: 6 panels <g class="panel" data-x data-y>, each one <circle
//                        class="sample" data-id data-status> per row of samples.csv.
//   torque_speed_figure  <svg id="torque-speed">: per joint a panel <g class="panel" data-joint> with one
//                        <circle class="point"> per row of joints.csv and <rect class="envelope">.
//
// A figure whose data is absent (no rounds, no ok sample) says so in a paragraph instead of plotting.

#include <string>

#include "seareq/report/results_dir.hpp"

namespace seareq::report {

std::string requirement_tables(const ResultsData& data);
std::string heatmap_figure(const ResultsData& data, const RoundTable& round, int figure_number);
std::string trajectory_figure(const ResultsData& data, int figure_number);
std::string coverage_figure(const ResultsData& data, int figure_number);
std::string torque_speed_figure(const ResultsData& data, int figure_number);

// Display name of a config key with its unit: "ωn [Hz]", "ξ [–]", "Ks [N·m/rad]", "ρ [1/s]".
std::string axis_title(const std::string& key);
// The bare symbol: "ωn", "ξ", "Ks", "ρ" (the key itself when unknown).
std::string symbol(const std::string& key);

}  // namespace seareq::report
