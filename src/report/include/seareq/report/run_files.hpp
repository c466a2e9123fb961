#pragma once
// Everything a run writes into its results directory after the study has run, in one place, so that
// `seareq run` and the Python Study.write write the same files.

#include <filesystem>
#include <functional>

#include "seareq/io/manifest.hpp"
#include "seareq/study/pipeline.hpp"

namespace seareq::report {

// Writes the result files (io::write_results), the figure data (io::write_figure_data) and report.html, each
// timed as a stage appended to result.timings, then sets info.end_utc and writes the run record last
// (config.toml, manifest.json): a directory with a manifest is a finished run. `dir` is where the files go (a
// transaction's staging directory, io/transaction.hpp); `shown_as` the directory the report names (empty: dir).
// `between_stages`, when set, is called before each stage and after the last (e.g. to throw on a signal).
void write_run_files(study::StudyResult& result, io::RunInfo& info, const std::filesystem::path& dir,
                     const std::filesystem::path& shown_as = {}, const std::function<void()>& between_stages = {});

}  // namespace seareq::report
