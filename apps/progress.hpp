#pragma once
// Progress of the study's long stages on stderr (issue 6 item 5): on a terminal one line that updates in
// place ("slip+ideal_leg  120/300  41.5/s  ETA 4s"); otherwise plain lines at most every few seconds and at
// the end of each stage, so a log file stays short.

#include <chrono>
#include <ostream>
#include <string>

namespace seareq::app {

class ProgressLine {
 public:
  ProgressLine(std::ostream& out, bool terminal, double min_interval_s = 2.0)
      : out_(out), terminal_(terminal), min_interval_s_(terminal ? 0.1 : min_interval_s), last_event_(Clock::now()) {}

  // The RunOptions::progress callback: `done` of `total` trials of `stage` have finished.
  void update(const std::string& stage, long done, long total);

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  bool terminal_;
  double min_interval_s_;
  std::string stage_;
  Clock::time_point stage_start_{}, last_print_{};
  Clock::time_point last_event_;  // the previous call: a new stage started then
};

}  // namespace seareq::app
