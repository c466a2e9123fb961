// Which launcher's count decides whether a process that MPI did not join is one of several (study/ranks.hpp
// launch_count): the largest count of the launchers present, the innermost on a tie, with that launcher's rank.
// The environment is a table here; tests/apps/launcher_cli_test.cpp runs the binary under the variables.
#include "seareq/study/ranks.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace seareq::study::ranks {
namespace {

LaunchCount count_of(const std::map<std::string, std::string>& environment) {
  return launch_count([&](const char* name) -> const char* {
    const auto it = environment.find(name);
    return it == environment.end() ? nullptr : it->second.c_str();
  });
}

TEST(Launcher, NoLauncherVariableIsOneProcess) {
  const LaunchCount none = count_of({{"SLURM_NTASKS", "4"}, {"SLURM_JOB_ID", "7"}});
  EXPECT_EQ(none.count, 1);
  EXPECT_EQ(none.rank, 0);
  EXPECT_EQ(none.count_variable, "");
}

TEST(Launcher, OneLauncherGivesItsCountAndRank) {
  const LaunchCount srun = count_of({{"SLURM_STEP_NUM_TASKS", "3"}, {"SLURM_PROCID", "2"}});
  EXPECT_EQ(srun.count, 3);
  EXPECT_EQ(srun.rank, 2);
  EXPECT_EQ(srun.count_variable, "SLURM_STEP_NUM_TASKS");
  EXPECT_EQ(srun.rank_variable, "SLURM_PROCID");
  const LaunchCount pmi = count_of({{"PMI_SIZE", "2"}});  // no rank variable: the first
  EXPECT_EQ(pmi.count, 2);
  EXPECT_EQ(pmi.rank, 0);
}

// `srun -n 4 mpirun -n 1 seareq`: each of the four mpiruns starts one process, which mpirun calls one of one.
TEST(Launcher, ALargerSlurmStepOutcountsMpirunsOne) {
  const LaunchCount nested = count_of({{"OMPI_COMM_WORLD_SIZE", "1"},
                                       {"OMPI_COMM_WORLD_RANK", "0"},
                                       {"SLURM_STEP_NUM_TASKS", "4"},
                                       {"SLURM_PROCID", "3"}});
  EXPECT_EQ(nested.count, 4);
  EXPECT_EQ(nested.count_variable, "SLURM_STEP_NUM_TASKS");
  EXPECT_EQ(nested.rank, 3) << "the rank is the deciding launcher's: one process of the four prints";
}

TEST(Launcher, ALargerMpirunOutcountsItsSlurmStep) {
  const LaunchCount inside = count_of({{"OMPI_COMM_WORLD_SIZE", "4"},
                                       {"OMPI_COMM_WORLD_RANK", "1"},
                                       {"SLURM_STEP_NUM_TASKS", "1"},
                                       {"SLURM_PROCID", "0"}});
  EXPECT_EQ(inside.count, 4);
  EXPECT_EQ(inside.count_variable, "OMPI_COMM_WORLD_SIZE");
  EXPECT_EQ(inside.rank, 1);
}

// srun --mpi=pmi2 sets PMI_SIZE and its step's count alike: the innermost, PMI, names the cause.
TEST(Launcher, ATieKeepsTheInnermostLauncher) {
  const LaunchCount tie = count_of(
      {{"PMI_SIZE", "4"}, {"PMI_RANK", "2"}, {"SLURM_STEP_NUM_TASKS", "4"}, {"SLURM_PROCID", "2"}});
  EXPECT_EQ(tie.count_variable, "PMI_SIZE");
  EXPECT_EQ(tie.rank_variable, "PMI_RANK");
  EXPECT_EQ(tie.rank, 2);
}

TEST(Launcher, AValueThatIsNotAWholeNumberIsIgnored) {
  const LaunchCount odd = count_of({{"OMPI_COMM_WORLD_SIZE", "4x"}, {"SLURM_STEP_NUM_TASKS", "2"}});
  EXPECT_EQ(odd.count, 2);
  EXPECT_EQ(odd.count_variable, "SLURM_STEP_NUM_TASKS");
  EXPECT_EQ(count_of({{"PMI_SIZE", ""}}).count, 1);
}

}  // namespace
}  // namespace seareq::study::ranks
