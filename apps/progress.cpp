#include "progress.hpp"

#include <cmath>
#include <cstdio>

namespace seareq::app {

void ProgressLine::update(const std::string& stage, long done, long total) {
  const Clock::time_point now = Clock::now();
  if (stage != stage_) {
    stage_ = stage;
    stage_start_ = last_event_;
    last_print_ = Clock::time_point{};
  }
  last_event_ = now;
  const bool finished = done >= total;
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  if (!finished && since_print < min_interval_s_) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - stage_start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
  char buffer[160];
  if (finished) {
    std::snprintf(buffer, sizeof buffer, "%s  %ld/%ld  %.1f/s  done in %.1fs", stage.c_str(), done, total, rate,
                  elapsed);
  } else {
    const double eta = rate > 0.0 ? static_cast<double>(total - done) / rate : NAN;
    std::snprintf(buffer, sizeof buffer, std::isfinite(eta) ? "%s  %ld/%ld  %.1f/s  ETA %.0fs" : "%s  %ld/%ld",
                  stage.c_str(), done, total, rate, eta);
  }
  if (terminal_) {
    out_ << "\r\033[K" << buffer << (finished ? "\n" : "") << std::flush;
  } else {
    out_ << buffer << '\n' << std::flush;
  }
}

}  // namespace seareq::app
