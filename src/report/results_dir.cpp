#include "seareq/report/results_dir.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "seareq/core/error.hpp"
#include "seareq/io/input_file.hpp"

namespace seareq::report {
namespace {

std::string message(const std::string& file, const std::string& what) {
  std::string s = file;
  s.append(": ").append(what);
  return s;
}

std::string read_text(const std::filesystem::path& path) {
  // A result file of the largest study allowed is well below 1 GiB; a device or a FIFO in DIR would never end.
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t{1} << 30;
  std::string why;
  std::optional<std::string> text = io::read_input_file(path, kMaxBytes, why);
  if (!text) throw InputError(message(path.string(), "cannot read (" + why + "); expected a file written by `seareq run`"));
  return std::move(*text);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& file) {
  if (!j.is_object() || !j.contains(key)) {
    std::string what = "missing key '";
    what.append(key).append("'; expected requirements.json as written by `seareq run`");
    throw InputError(message(file, what));
  }
  return j.at(key);
}

// A plain file name inside the directory: no separator, no '..', not hidden, a .csv.
bool confined_name(const std::string& name) {
  if (name.empty() || name.size() > 255 || name[0] == '.' || !name.ends_with(".csv")) return false;
  for (char c : name)
    if (c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20) return false;
  return true;
}

}  // namespace

std::size_t CsvTable::column(std::string_view name) const {
  for (std::size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return k;
  std::string what = "no column '";
  what.append(name).append("' in the header");
  throw InputError(message(file, what));
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& s = rows[row][col];
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) {
    std::string what = "line ";
    what.append(std::to_string(row + 2)).append(", column '").append(header[col]).append("': '").append(s);
    what.append("' is not a finite number");
    throw InputError(message(file, what));
  }
  return v;
}

CsvTable parse_csv(const std::string& text, const std::string& file, const std::vector<std::string>& required) {
  CsvTable table;
  table.file = file;
  // Every file seareq writes ends with a newline: one that does not was cut short.
  if (!text.empty() && text.back() != '\n') throw InputError(message(file, "truncated (the last line has no end)"));
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1) {
      table.header = split(line);
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string> fields = split(line);
    if (fields.size() != table.header.size()) {
      std::string what = "line ";
      what.append(std::to_string(number)).append(" has ").append(std::to_string(fields.size()));
      what.append(" fields; expected ").append(std::to_string(table.header.size())).append(" as in the header");
      throw InputError(message(file, what));
    }
    table.rows.push_back(std::move(fields));
  }
  if (number == 0) throw InputError(message(file, "empty; expected a header line"));
  for (const std::string& name : required) table.column(name);
  return table;
}

ResultsData read_results_dir(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir))
    throw InputError(message(dir.string(), "not a directory; expected a results directory written by `seareq run`"));
  ResultsData data;
  data.dir = dir;
  const std::string req_file = (dir / "requirements.json").string();
  try {
    data.requirements = nlohmann::json::parse(read_text(dir / "requirements.json"));
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = "not valid JSON (";
    what.append(e.what()).append(")");
    throw InputError(message(req_file, what));
  }
  for (const char* key : {"requirements", "rounds", "joint_envelopes", "counts"}) member(data.requirements, key, req_file);
  const auto csv = [&dir](const std::string& name, const std::vector<std::string>& required) {
    return parse_csv(read_text(dir / name), (dir / name).string(), required);
  };
  data.samples = csv("samples.csv", {"id", "l0_m", "u_m_s", "v_m_s", "theta0_deg", "slip_status", "leg_status"});
  const nlohmann::json& counts = member(data.requirements, "counts", req_file);
  if (data.samples.rows.size() != member(counts, "samples", req_file).get<std::size_t>()) {
    std::string what = "has ";
    what.append(std::to_string(data.samples.rows.size())).append(" samples; requirements.json counts ");
    what.append(std::to_string(counts.at("samples").get<std::size_t>()));
    throw InputError(message(data.samples.file, what));
  }
  for (std::size_t row = 0; row < data.samples.rows.size(); ++row)
    for (const char* c : {"l0_m", "u_m_s", "v_m_s", "theta0_deg"}) data.samples.number(row, data.samples.column(c));
  const std::vector<std::string> grid_columns{"omega_n_hz", "xi", "ks", "rho", "rmse_m"};
  for (const nlohmann::json& r : data.requirements.at("rounds")) {
    if (!member(r, "ran", req_file).get<bool>()) continue;
    RoundTable round;
    round.name = member(r, "name", req_file).get<std::string>();
    const nlohmann::json& swept = member(r, "swept", req_file);
    if (!swept.is_array() || swept.size() != 2) throw InputError(message(req_file, "a round's 'swept' must list two keys"));
    round.x_key = swept[0].get<std::string>();
    round.y_key = swept[1].get<std::string>();
    round.info = r;
    const std::string file = member(r, "file", req_file).get<std::string>();
    if (!confined_name(file)) {
      std::string what = "a round's 'file' is '";
      what.append(file).append("'; expected the name of a CSV file in the directory (no path)");
      throw InputError(message(req_file, what));
    }
    const bool design = r.value("design", false);  // a leg-design round: legs, not SEA points
    const std::vector<std::string> columns = design ? std::vector<std::string>{"reachable_fraction"} : grid_columns;
    round.grid = csv(file, columns);
    round.grid.column(round.x_key);
    round.grid.column(round.y_key);
    // A complete grid: as many rows as the product of the axes' point counts.
    std::size_t points = 1;
    for (const auto& [key, range] : member(r, "ranges", req_file).items()) points *= range.at(2).get<std::size_t>();
    if (round.grid.rows.size() != points) {
      std::string what = "has ";
      what.append(std::to_string(round.grid.rows.size())).append(" grid points; requirements.json's ranges give ");
      what.append(std::to_string(points));
      throw InputError(message(round.grid.file, what));
    }
    for (std::size_t row = 0; row < round.grid.rows.size(); ++row)
      for (const std::string& c : columns) round.grid.number(row, round.grid.column(c));
    if (r.contains("frontier_file")) {
      const std::string frontier = r.at("frontier_file").get<std::string>();
      if (!confined_name(frontier)) {
        std::string what = "a round's 'frontier_file' is '";
        what.append(frontier).append("'; expected the name of a CSV file in the directory (no path)");
        throw InputError(message(req_file, what));
      }
      round.frontier = csv(frontier, {"fixed_param", "fixed_value", "param", "crossing", "ci95_lo", "ci95_hi", "status"});
      for (std::size_t row = 0; row < round.frontier->rows.size(); ++row) {
        const std::string& param = round.frontier->field(row, round.frontier->column("param"));
        const std::string& fixed = round.frontier->field(row, round.frontier->column("fixed_param"));
        if (!((param == round.x_key && fixed == round.y_key) || (param == round.y_key && fixed == round.x_key))) {
          std::string what = "line ";
          what.append(std::to_string(row + 2)).append(": a line along '").append(param).append("' at '").append(fixed);
          what.append("'; expected the round's swept pair ").append(round.x_key).append(", ").append(round.y_key);
          throw InputError(message(round.frontier->file, what));
        }
        round.frontier->number(row, round.frontier->column("fixed_value"));
        for (const char* c : {"crossing", "ci95_lo", "ci95_hi"})
          if (!round.frontier->field(row, round.frontier->column(c)).empty()) round.frontier->number(row, round.frontier->column(c));
      }
    }
    data.rounds.push_back(std::move(round));
  }
  data.trajectories = csv("trajectories.csv", {"sample_id", "role", "omega_n_hz", "xi", "t_s", "y_ideal_m", "y_sea_m"});
  std::vector<std::string> joint_columns{"sample_id", "t_s"};
  for (const char* j : {"ankle", "knee", "hip"}) {
    joint_columns.push_back(std::string("speed_").append(j).append("_rad_s"));
    joint_columns.push_back(std::string("torque_").append(j).append("_nm"));
  }
  data.joints = csv("joints.csv", joint_columns);
  if (std::filesystem::exists(dir / "spectrum.csv")) {
    data.spectrum = csv("spectrum.csv", {"frequency_hz", "knee_median_nm", "knee_p95_nm", "ankle_median_nm", "ankle_p95_nm"});
    // Every cell a number, but a two-link leg's ankle cells, which are empty (io/spectrum.hpp).
    for (std::size_t row = 0; row < data.spectrum->rows.size(); ++row)
      for (std::size_t c = 0; c < data.spectrum->header.size(); ++c)
        if (!(data.spectrum->header[c].starts_with("ankle_") && data.spectrum->field(row, c).empty()))
          data.spectrum->number(row, c);
  }
  return data;
}

}  // namespace seareq::report
