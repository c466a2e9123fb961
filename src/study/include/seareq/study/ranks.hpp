#pragma once
// The processes of one run (MPI ranks) and the few collectives the study needs. Built with SEAREQ_MPI and
// started by mpirun (or srun), a process is one of size() ranks; otherwise, and when the binary is started
// directly, it is rank 0 of 1 and every collective is the identity, so the study runs exactly as without MPI.
// MPI is initialised only when a launcher's environment says the process is one of several, so a plain run
// never touches MPI (OpenMPI's singleton start refuses root, spawns helpers and costs a fraction of a second).

#include <functional>
#include <string>
#include <vector>

namespace seareq::study::ranks {

// Initialises MPI when launched by mpirun/srun (MPI_THREAD_FUNNELED: collectives come from the calling thread
// only; oneTBB's workers never call MPI). Ends MPI on destruction. One per process, in main.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

// What the launchers' environment says about this process: how many processes the deciding launcher started and
// which of them this one is (count 1, rank 0 and empty names when no launcher variable is present). The
// launchers, innermost first: OpenMPI's mpirun (OMPI_COMM_WORLD_SIZE, OMPI_COMM_WORLD_RANK), MPICH's launchers
// and srun --mpi=pmi2 (PMI_SIZE, PMI_RANK), srun's job step (SLURM_STEP_NUM_TASKS, SLURM_PROCID; never
// SLURM_NTASKS, which a batch script's own shell has for the whole allocation while it is one process).
// When several are present, the largest count decides (on a tie the innermost): launchers nest, and each level
// multiplies the processes, so `srun -n 4 mpirun -n 1 seareq` is four processes although mpirun says 1, and a
// variable that one layer left behind cannot hide the processes another started. A value that is not a whole
// number is ignored. `value_of` reads a variable (std::getenv in the program; a table in the tests).
struct LaunchCount {
  long count = 1;
  long rank = 0;
  std::string count_variable;
  std::string rank_variable;
};
LaunchCount launch_count(const std::function<const char*(const char*)>& value_of);

// When a launcher started this process as one of several (launch_count) but MPI did not make it one of several
// ranks (a build without MPI, or srun without a PMI plugin), the one-line reason to refuse to run: each process
// would run the whole study and fight the others for the results directory; "" otherwise (also whenever MPI
// joined this process with others: then MPI's ranks are the run's).
std::string launch_refusal();

// Whether this process is the first the deciding launcher started (its rank variable is 0 or absent): the one of
// several unjoined processes that prints launch_refusal().
bool first_launched();

int rank();  // 0 … size() − 1
int size();  // 1 without MPI
inline bool distributed() { return size() > 1; }
inline bool is_root() { return rank() == 0; }

// True on every rank when flag is true on any rank (a cancel seen by one rank stops them all at the same chunk).
bool any(bool flag);

// The largest of every rank's value, on every rank.
int max(int value);

// Every rank's doubles, concatenated in rank order, on every rank; counts[r] is rank r's share.
std::vector<double> allgather(const std::vector<double>& mine, std::vector<int>& counts);

// Rank 0's doubles on every rank (data is resized on the others).
void broadcast(std::vector<double>& data);

// Ends every rank of the run with this status (a rank that cannot go on while the others wait in a collective).
[[noreturn]] void abort_all(int status);

}  // namespace seareq::study::ranks
