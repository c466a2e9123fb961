// seareq: derives the dynamic requirements of the series-elastic actuators of a running leg.
#include <csignal>
#include <iostream>

#include "command.hpp"
#include "seareq/study/ranks.hpp"
#include "together.hpp"

int main(int argc, char** argv) {
  using namespace seareq::app;
  // A file-size limit (RLIMIT_FSIZE) then makes write() fail with EFBIG, reported as any full disk, instead
  // of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  const seareq::study::ranks::Session mpi(argc, argv);  // MPI only when started by mpirun or srun
  namespace ranks = seareq::study::ranks;
  // Several processes that MPI did not join would each run the whole study: refused before anything runs.
  if (const std::string refusal = ranks::launch_refusal(); !refusal.empty()) {
    if (ranks::first_launched()) std::cerr << "seareq: " << refusal << '\n';
    return kExitBadInput;
  }
  try {
    CLI::App root;
    setup_root(root);
    // --help and --version print once, on rank 0; every rank ends with the same status.
    const auto exit_after = [&root](const CLI::Error& e) { return ranks::is_root() ? root.exit(e) : e.get_exit_code(); };
    try {
      root.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return exit_after(e);
    } catch (const CLI::CallForAllHelp& e) {
      return exit_after(e);
    } catch (const CLI::CallForVersion& e) {
      return exit_after(e);
    } catch (const CLI::ParseError&) {
      return exit_status_of_current_exception(true);
    }
  } catch (...) {
    // An error every rank reached together ends each with the same status, rank 0 alone printing (together.hpp);
    // one thrown on a single rank after set-up (a journal write, out of memory) would leave the others waiting
    // in a collective, so it ends them all.
    if (ranks::distributed() && !every_rank_agrees_on_current_exception())
      end_every_rank_for_current_exception();
    return exit_status_of_current_exception(true);
  }
  return kExitOk;
}
