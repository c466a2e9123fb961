#pragma once
// The HTML report of a results directory (issue 6, item 4): one self-contained file (inline CSS and SVG, no
// scripts, no fonts or anything else fetched), with the requirement tables and the paper's Figs. 5–8 plus the
// sampling coverage and the joints' torque–speed envelopes.

#include <filesystem>
#include <string>

#include "seareq/report/results_dir.hpp"

namespace seareq::report {

// The whole page for data already read.
std::string report_html(const ResultsData& data);

// Reads dir, writes dir/report.html atomically and returns its path. Throws InputError (one line) when a
// file of dir is missing or malformed, EnvironmentError when report.html cannot be written. The page names
// the directory as `shown_as` when given (a run writes its report in a staging directory, io/transaction.hpp).
std::filesystem::path write_report(const std::filesystem::path& dir, const std::filesystem::path& shown_as = {});

}  // namespace seareq::report
