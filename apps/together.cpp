#include "together.hpp"

#include <csignal>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <sstream>
#include <string>

#include "command.hpp"
#include "seareq/core/error.hpp"
#include "seareq/study/pipeline.hpp"
#include "seareq/study/ranks.hpp"
#include "signals.hpp"

namespace seareq::app {
namespace {

int g_reporting_rank = 0;

// One line per line of the message, each with the prefix (a config error lists every problem, one per line).
int report(bool print, const std::string& message, int status) {
  if (!print || !reports_errors()) return status;
  std::istringstream lines(message);
  for (std::string line; std::getline(lines, line);) std::cerr << "seareq: " << line << '\n';
  return status;
}

}  // namespace

bool reports_errors() { return study::ranks::rank() == g_reporting_rank; }

int exit_status_of_current_exception(bool print) {
  try {
    throw;
  } catch (const ExitWith& e) {
    return e.status;
  } catch (const CLI::ParseError& e) {
    return report(print, e.what(), kExitBadInput);
  } catch (const InputError& e) {
    return report(print, e.what(), kExitBadInput);
  } catch (const study::Cancelled&) {
    const int signal = received_signal();
    report(print,
           signal == SIGTERM ? "stopped by SIGTERM; the results directory is as it was"
                             : "stopped by SIGINT; the results directory is as it was",
           0);
    return 128 + (signal != 0 ? signal : SIGINT);
  } catch (const EnvironmentError& e) {
    return report(print, e.what(), kExitEnvironment);
  } catch (const std::bad_alloc&) {
    return report(print, "out of memory", kExitEnvironment);
  } catch (const std::filesystem::filesystem_error& e) {
    return report(print, e.what(), kExitEnvironment);
  } catch (const std::ios_base::failure& e) {
    return report(print, std::string("input/output error: ") + e.what(), kExitEnvironment);
  } catch (const std::exception& e) {
    return report(print, std::string("internal error (please report): ") + e.what(), kExitInternal);
  } catch (...) {
    return report(print, "internal error (please report): unknown exception", kExitInternal);
  }
}

void set_up_together(const std::function<void()>& set_up) {
  namespace ranks = study::ranks;
  if (!ranks::distributed()) return set_up();
  std::exception_ptr error;
  int status = 0;
  try {
    set_up();
  } catch (...) {
    error = std::current_exception();
    status = exit_status_of_current_exception(false);
    if (status == 0) status = kExitInternal;
  }
  const int worst = ranks::max(status);
  if (worst == 0) return;
  // The lowest failing rank prints (rank 0 whenever it failed): size − rank is largest there.
  g_reporting_rank = ranks::size() - ranks::max(error ? ranks::size() - ranks::rank() : 0);
  if (error && reports_errors()) {  // printed here, then ended as an error every rank agreed on (main)
    try {
      std::rethrow_exception(error);
    } catch (...) {
      exit_status_of_current_exception(true);
    }
  }
  throw ExitWith{error ? status : worst};
}

bool every_rank_agrees_on_current_exception() {
  try {
    throw;
  } catch (const ExitWith&) {
    return true;
  } catch (const CLI::Error&) {
    return true;
  } catch (const study::Cancelled&) {
    return true;
  } catch (...) {
    return false;
  }
}

void end_every_rank_for_current_exception() {
  namespace ranks = study::ranks;
  g_reporting_rank = ranks::rank();  // this rank alone knows the message
  std::ostringstream named;
  const int status = [&] {
    if (!ranks::distributed()) return exit_status_of_current_exception(true);
    const int s = exit_status_of_current_exception(false);
    try {
      throw;
    } catch (const std::exception& e) {
      named << "rank " << ranks::rank() << " of " << ranks::size() << ": " << e.what();
    } catch (...) {
      named << "rank " << ranks::rank() << " of " << ranks::size() << ": unknown exception";
    }
    return s;
  }();
  if (!named.str().empty()) report(true, named.str() + " (every rank stopped; nothing was written)", status);
  std::cerr.flush();
  ranks::abort_all(status);
}

std::ostream& out() {
  static std::ostream discard(nullptr);  // no buffer: every write fails silently
  return study::ranks::is_root() ? std::cout : discard;
}

}  // namespace seareq::app
