#include "seareq/study/ranks.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <utility>

#ifdef SEAREQ_HAVE_MPI
#include <mpi.h>
#endif

namespace seareq::study::ranks {
namespace {

int g_rank = 0;
int g_size = 1;

#ifdef SEAREQ_HAVE_MPI
bool g_mpi = false;  // MPI_Init_thread was called by this process

// Launchers that start several processes: OpenMPI's mpirun, PMIx (OpenMPI 4+, Slurm), PMI-1/2 (MPICH, srun).
bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

void check(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  // A collective that fails means a rank is gone: nothing sensible can be written by this one.
  throw std::runtime_error(std::string("MPI ") + what + " failed (another rank of the run died?): " +
                           std::string(text, static_cast<std::size_t>(length)));
}
#endif

// A launcher variable's whole-number value (-1 when absent or not a number).
long launcher_value(const std::function<const char*(const char*)>& value_of, const char* name) {
  const char* text = value_of(name);
  if (text == nullptr) return -1;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return end != text && *end == '\0' ? value : -1;
}

const char* environment_value(const char* name) { return std::getenv(name); }

}  // namespace

LaunchCount launch_count(const std::function<const char*(const char*)>& value_of) {
  struct Launcher {
    const char* count;
    const char* rank;
  };
  // Innermost first, so that a tie keeps the launcher nearest the process.
  constexpr std::array<Launcher, 3> kLaunchers{{{"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK"},
                                                {"PMI_SIZE", "PMI_RANK"},
                                                {"SLURM_STEP_NUM_TASKS", "SLURM_PROCID"}}};
  LaunchCount found;
  bool any = false;
  for (const Launcher& launcher : kLaunchers) {
    const long count = launcher_value(value_of, launcher.count);
    if (count < 0 || (any && count <= found.count)) continue;
    any = true;
    found.count = count;
    found.rank = std::max(launcher_value(value_of, launcher.rank), 0L);
    found.count_variable = launcher.count;
    found.rank_variable = launcher.rank;
  }
  return found;
}

std::string launch_refusal() {
  const LaunchCount launch = launch_count(environment_value);
  if (launch.count <= 1 || g_size > 1) return "";
  const std::string count = std::to_string(launch.count);
  const std::string started =
      "started as one of " + count + " processes (" + launch.count_variable + "=" + count + "), but ";
#ifdef SEAREQ_HAVE_MPI
  // PMI_SIZE comes from a process manager this MPI did not use; the other two mean no PMI reached it.
  const std::string why = launch.count_variable == "PMI_SIZE"
                              ? "this MPI could not use the launcher's process manager (an MPI built without "
                                "PMI-2/PMIx, or not the launcher's own MPI)"
                              : "MPI did not join them (with srun, pass PMI: --mpi=pmix or --mpi=pmi2)";
  return started + why + ", so each would run the whole study; start them with MPI, or start one process";
#else
  return started + "this seareq was built without MPI (SEAREQ_MPI=OFF), so each would run the whole study; start "
                   "one process, or build with -DSEAREQ_MPI=ON";
#endif
}

bool first_launched() { return launch_count(environment_value).rank == 0; }

Session::Session([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef SEAREQ_HAVE_MPI
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  g_mpi = true;
  // Errors come back as codes (turned into exceptions above) instead of aborting without a word.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
#endif
}

Session::~Session() {
#ifdef SEAREQ_HAVE_MPI
  if (g_mpi) MPI_Finalize();
#endif
}

int rank() { return g_rank; }
int size() { return g_size; }

bool any(bool flag) {
#ifdef SEAREQ_HAVE_MPI
  if (g_size > 1) {
    int mine = flag ? 1 : 0, all = 0;
    check(MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD), "Allreduce");
    return all != 0;
  }
#endif
  return flag;
}

int max(int value) {
#ifdef SEAREQ_HAVE_MPI
  if (g_size > 1) {
    int all = 0;
    check(MPI_Allreduce(&value, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD), "Allreduce");
    return all;
  }
#endif
  return value;
}

std::vector<double> allgather(const std::vector<double>& mine, std::vector<int>& counts) {
  counts.assign(static_cast<std::size_t>(g_size), static_cast<int>(mine.size()));
#ifdef SEAREQ_HAVE_MPI
  if (g_size > 1) {
    const int count = static_cast<int>(mine.size());
    check(MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD), "Allgather");
    std::vector<int> offsets(counts.size(), 0);
    std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), 0);
    std::vector<double> all(static_cast<std::size_t>(offsets.back() + counts.back()));
    check(MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                         MPI_COMM_WORLD),
          "Allgatherv");
    return all;
  }
#endif
  return mine;
}

void broadcast([[maybe_unused]] std::vector<double>& data) {
#ifdef SEAREQ_HAVE_MPI
  if (g_size > 1) {
    long count = static_cast<long>(data.size());
    check(MPI_Bcast(&count, 1, MPI_LONG, 0, MPI_COMM_WORLD), "Bcast");
    data.resize(static_cast<std::size_t>(count));
    check(MPI_Bcast(data.data(), static_cast<int>(count), MPI_DOUBLE, 0, MPI_COMM_WORLD), "Bcast");
  }
#endif
}

void abort_all(int status) {
#ifdef SEAREQ_HAVE_MPI
  if (g_size > 1) MPI_Abort(MPI_COMM_WORLD, status);
#endif
  std::exit(status);
}

}  // namespace seareq::study::ranks
