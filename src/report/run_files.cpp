#include "seareq/report/run_files.hpp"

#include "seareq/io/figure_data.hpp"
#include "seareq/io/results.hpp"
#include "seareq/report/report.hpp"

namespace seareq::report {

void write_run_files(study::StudyResult& result, io::RunInfo& info, const std::filesystem::path& dir,
                     const std::filesystem::path& shown_as, const std::function<void()>& between_stages) {
  auto timed = [&](const std::string& stage, auto&& write) {
    if (between_stages) between_stages();
    const study::StageClock clock(stage);
    write();
    result.timings.push_back(clock.stop(0));
  };
  timed("write results", [&] { io::write_results(result, dir); });
  timed("figure data", [&] { io::write_figure_data(result, dir); });
  timed("report", [&] { write_report(dir, shown_as); });
  info.end_utc = io::utc_now_iso8601();
  io::write_run_record(result, info, dir);
  if (between_stages) between_stages();
}

}  // namespace seareq::report
