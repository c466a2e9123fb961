#pragma once
// Reading a results directory written by `seareq run` (io/results.hpp, io/figure_data.hpp) back into
// tables for the report. Every problem — a missing file, a JSON syntax error, a missing column, a row with
// the wrong number of fields, a field that must be a number and is not — throws seareq::InputError with one
// line naming the file (and line) and what was expected.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "seareq/study/config.hpp"

namespace seareq::report {

// A CSV file with a header row; fields are not quoted (the result files never need quoting).
struct CsvTable {
  std::string file;  // for messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  // Index of a column; throws InputError when absent.
  std::size_t column(std::string_view name) const;
  // The field as a number; throws InputError naming file, line and column when it is not one.
  double number(std::size_t row, std::size_t column) const;
  const std::string& field(std::size_t row, std::size_t column) const { return rows[row][column]; }
};

// Parses CSV text; `file` names it in messages. Checks every row has as many fields as the header and that
// each of `required` is a column.
CsvTable parse_csv(const std::string& text, const std::string& file, const std::vector<std::string>& required);

struct RoundTable {
  std::string name;
  std::string x_key, y_key;   // the swept pair (config keys: omega_n_hz, xi, ks, rho)
  nlohmann::json info;        // the round's entry of requirements.json
  CsvTable grid;              // round-<name>.csv
  // round-<name>-frontier.csv (io/results.hpp: one row per grid line, with the refined crossing and its ci95);
  // absent when requirements.json names no "frontier_file" (results written before frontiers were refined).
  std::optional<CsvTable> frontier;
};

// An actuator's Eq. 10 point (a physical SEA's Eq. 6–9 equivalent), drawn on the lookup figure so that the
// designer sees its margin to the bound (figures.hpp, lookup_figure).
struct ActuatorPoint {
  std::string label;            // the joints it stands for ("ankle and knee") and where it came from
  std::array<double, 4> values;  // ωn [Hz], ξ, Ks [N·m/rad], ρ [1/s] (the config keys' units)
};

// A given actuator's limits at one joint (`seareq report DIR --actuator FILE`), drawn on the torque–speed figure as
// the torque it can give at each speed (limits.hpp), beside the study's own SEA envelope.
struct ActuatorLine {
  std::string joint;              // "ankle", "knee" or "hip"
  double peak_torque_nm = 0.0;    // τp > 0 (a joint without a peak torque has no line)
  double no_load_speed_rad_s = 0.0;  // ω0; 0: no torque–speed line, the peak at every speed
  std::string source;             // the file, as given on the command line
};

struct ResultsData {
  std::filesystem::path dir;
  nlohmann::json requirements;        // requirements.json
  CsvTable samples;                   // samples.csv
  std::vector<RoundTable> rounds;     // the rounds that ran, in study order
  CsvTable trajectories;              // trajectories.csv
  CsvTable joints;                    // joints.csv
  std::optional<CsvTable> spectrum;   // spectrum.csv (io/spectrum.hpp) when present
  std::optional<study::StudyConfig> config;  // config.toml when present (filled by write_report, figures.hpp)
  std::vector<ActuatorPoint> actuators;      // filled by write_report (report.hpp): the config's or a given one
  std::vector<ActuatorLine> actuator_lines;  // filled by write_report from a given actuator file (--actuator)
};

ResultsData read_results_dir(const std::filesystem::path& dir);

}  // namespace seareq::report
