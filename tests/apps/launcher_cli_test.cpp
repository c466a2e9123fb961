// Several processes that a launcher started together but MPI did not join (study/ranks.hpp launch_refusal): a
// build without MPI under mpirun or srun, or srun without a PMI plugin. Each would run the whole study and fight
// the others for the results directory, so each exits 2 at once, the first one saying why in one line. A batch
// script's own shell, which Slurm gives the allocation's task count (SLURM_NTASKS), is one process and runs.
// The launchers are stood in for by their environment variables; the real mpirun is tests/apps/ranks_test.sh's.
#include <stdlib.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "apps/run_binary.hpp"

namespace {

namespace fs = std::filesystem;
using seareq::test::lines_of;
using seareq::test::run_seareq;

// Sets launcher variables for one scope (the binary run by run_seareq inherits them).
class LauncherEnvironment {
 public:
  explicit LauncherEnvironment(std::map<std::string, std::string> vars) : vars_(std::move(vars)) {
    for (const auto& [name, value] : vars_) setenv(name.c_str(), value.c_str(), 1);
  }
  ~LauncherEnvironment() {
    for (const auto& [name, value] : vars_) unsetenv(name.c_str());
  }

 private:
  std::map<std::string, std::string> vars_;
};

// Twelve samples and one 2 × 2 round: a refusal that broke runs this in a fraction of a second and fails the
// test on its exit status and its results directory, instead of running the paper study.
constexpr const char* kTinyStudy =
    "[sampling]\nn = 12\nseed = 3\n[sea]\nrmse_points = 20\n"
    "[[rounds]]\nname = \"I\"\nx = { param = \"omega_n_hz\", min = 10.0, max = 60.0, points = 2 }\n"
    "y = { param = \"xi\", min = 0.3, max = 1.0, points = 2 }\nfixed = { ks = 100.0, rho = 5.0 }\n";

class Launcher : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() / ("seareq_launcher_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    config_ = out_.string() + ".toml";
    fs::remove_all(out_);
    std::ofstream(config_) << kTinyStudy;
  }
  void TearDown() override {
    fs::remove_all(out_);
    fs::remove(config_);
  }

  // `seareq run` of the small study under the launcher variables `vars`.
  seareq::test::RunResult run_under(const std::map<std::string, std::string>& vars) {
    const LauncherEnvironment env(vars);
    return run_seareq("run '" + config_.string() + "' --quiet --threads 1 -o '" + out_.string() + "'");
  }

  // `seareq run` as task `rank` of `tasks`, its count in `count_variable` and its rank in `rank_variable`.
  seareq::test::RunResult run_as(const std::string& count_variable, const std::string& rank_variable, int tasks,
                                 int rank) {
    return run_under({{count_variable, std::to_string(tasks)}, {rank_variable, std::to_string(rank)}});
  }

  // Every task exits 2 and writes nothing; the first prints one line naming the variable, the others nothing.
  void expect_refused(const std::string& count_variable, const std::string& rank_variable, const std::string& why) {
    const auto first = run_as(count_variable, rank_variable, 2, 0);
    EXPECT_EQ(first.status, 2) << first.err;
    ASSERT_EQ(lines_of(first.err).size(), 1u) << first.err;
    EXPECT_NE(first.err.find("seareq: started as one of 2 processes (" + count_variable + "=2)"), std::string::npos)
        << first.err;
    EXPECT_NE(first.err.find(why), std::string::npos) << first.err;
    EXPECT_NE(first.err.find("each would run the whole study"), std::string::npos) << first.err;
    EXPECT_TRUE(first.out.empty()) << first.out;
    const auto second = run_as(count_variable, rank_variable, 2, 1);
    EXPECT_EQ(second.status, 2) << second.err;
    EXPECT_TRUE(second.err.empty()) << "the message is printed once: " << second.err;
    EXPECT_FALSE(fs::exists(out_)) << "a refused run wrote its results directory";
  }

  fs::path out_;
  fs::path config_;
};

#ifdef SEAREQ_TEST_MPI
constexpr const char* kWhy = "MPI did not join them";
#else
constexpr const char* kWhy = "built without MPI (SEAREQ_MPI=OFF)";
#endif

// srun's tasks: with MPI, no PMI variable means srun ran without a PMI plugin (MPI is never initialised).
TEST_F(Launcher, AnSrunStepOfSeveralTasksThatMpiDidNotJoinIsRefused) {
  expect_refused("SLURM_STEP_NUM_TASKS", "SLURM_PROCID", kWhy);
}

#ifndef SEAREQ_TEST_MPI
// Without MPI the launchers' own variables say so too (with MPI they start MPI: ranks_test.sh).
TEST_F(Launcher, MpirunOrAPmiLauncherWithoutMpiIsRefused) {
  expect_refused("OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK", kWhy);
  expect_refused("PMI_SIZE", "PMI_RANK", kWhy);
}

// `srun -n 2 mpirun -n 1 seareq`: mpirun says one process, the Slurm step two; the larger count decides, and
// the step's rank says which process prints.
TEST_F(Launcher, AnMpirunOfOneInsideAStepOfTwoIsRefused) {
  const std::map<std::string, std::string> mpirun_of_one{{"OMPI_COMM_WORLD_SIZE", "1"}, {"OMPI_COMM_WORLD_RANK", "0"}};
  auto first_vars = mpirun_of_one, second_vars = mpirun_of_one;
  first_vars.insert({{"SLURM_STEP_NUM_TASKS", "2"}, {"SLURM_PROCID", "0"}});
  second_vars.insert({{"SLURM_STEP_NUM_TASKS", "2"}, {"SLURM_PROCID", "1"}});
  const auto first = run_under(first_vars);
  EXPECT_EQ(first.status, 2) << first.err;
  EXPECT_NE(first.err.find("started as one of 2 processes (SLURM_STEP_NUM_TASKS=2)"), std::string::npos) << first.err;
  const auto second = run_under(second_vars);
  EXPECT_EQ(second.status, 2) << second.err;
  EXPECT_TRUE(second.err.empty()) << second.err;
  EXPECT_FALSE(fs::exists(out_));
}
#endif

TEST_F(Launcher, ABatchScriptsShellAndAOneTaskStepRunAsOneProcess) {
  {
    const LauncherEnvironment env({{"SLURM_NTASKS", "4"}, {"SLURM_JOB_ID", "7"}});
    const auto r = run_seareq("--version");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
  }
  {
    const LauncherEnvironment env({{"SLURM_STEP_NUM_TASKS", "1"}, {"SLURM_PROCID", "0"}, {"SLURM_NTASKS", "4"}});
    const auto r = run_seareq("--version");
    EXPECT_EQ(r.status, 0) << r.err;
  }
}

}  // namespace
