// seareq: derives the dynamic requirements of the series-elastic actuators of a running leg.
#include <csignal>
#include <filesystem>
#include <iostream>
#include <new>
#include <sstream>
#include <string>

#include "command.hpp"
#include "seareq/core/error.hpp"
#include "seareq/study/pipeline.hpp"
#include "signals.hpp"

namespace {

// One line per line of the message, each with the prefix (a config error lists every problem, one per line).
int report(const std::string& message, int status) {
  std::istringstream lines(message);
  for (std::string line; std::getline(lines, line);) std::cerr << "seareq: " << line << '\n';
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace seareq::app;
  // A file-size limit (RLIMIT_FSIZE) then makes write() fail with EFBIG, reported as any full disk, instead
  // of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    CLI::App root;
    setup_root(root);
    try {
      root.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return root.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return root.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return root.exit(e);
    } catch (const CLI::ParseError& e) {
      return report(e.what(), kExitBadInput);
    }
  } catch (const ExitWith& e) {
    return e.status;
  } catch (const seareq::InputError& e) {
    return report(e.what(), kExitBadInput);
  } catch (const seareq::study::Cancelled&) {
    const int signal = received_signal();
    report(signal == SIGTERM ? "stopped by SIGTERM; the results directory is as it was"
                             : "stopped by SIGINT; the results directory is as it was",
           0);
    return 128 + (signal != 0 ? signal : SIGINT);
  } catch (const seareq::EnvironmentError& e) {
    return report(e.what(), kExitEnvironment);
  } catch (const std::bad_alloc&) {
    return report("out of memory", kExitEnvironment);
  } catch (const std::filesystem::filesystem_error& e) {
    return report(e.what(), kExitEnvironment);
  } catch (const std::ios_base::failure& e) {
    return report(std::string("input/output error: ") + e.what(), kExitEnvironment);
  } catch (const std::exception& e) {
    return report(std::string("internal error (please report): ") + e.what(), kExitInternal);
  } catch (...) {
    return report("internal error (please report): unknown exception", kExitInternal);
  }
  return kExitOk;
}
