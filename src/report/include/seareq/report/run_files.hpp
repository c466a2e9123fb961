#pragma once
// Everything a run writes into its results directory after the study has run, in one place, so that
// `seareq run` and the Python Study.write write the same files.

#include <filesystem>

#include "seareq/io/manifest.hpp"
#include "seareq/study/pipeline.hpp"

namespace seareq::report {

// Writes the result files (io::write_results), the figure data (io::write_figure_data) and report.html, each
// timed as a stage appended to result.timings, then sets info.end_utc and writes the run record last
// (config.toml, manifest.json): a directory with a manifest is a finished run.
void write_run_files(study::StudyResult& result, io::RunInfo& info, const std::filesystem::path& dir);

}  // namespace seareq::report
