// seareq.check: does this actuator do the study's task (study::run_check, what `seareq check` runs). A thin
// layer over the actuator layer's public functions, exactly as apps/cmd_check.cpp calls them; the result
// files are io::write_check's and report::write_check_page's own bytes (written into a private temporary directory and read back), so what
// Python holds and writes is what the command line writes, whatever that writer grows to contain.
#include <dlfcn.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "worker.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/actuator_file.hpp"
#include "seareq/io/check_results.hpp"
#include "seareq/io/results.hpp"
#include "seareq/io/stage_cache.hpp"
#include "seareq/io/transaction.hpp"
#include "seareq/report/check_page.hpp"
#include "seareq/study/check.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace seareq::python {
namespace {

struct CheckRun {
  std::string json_text;  // check.json, byte for byte
  std::string csv_text;   // check.csv, byte for byte
  std::string html_text;  // check.html, byte for byte
};

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw EnvironmentError("cannot read back " + path.string());
  return text.str();
}

// A fresh private directory, removed with everything in it when this goes out of scope.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string pattern = (fs::temp_directory_path() / "seareq-check-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw EnvironmentError("cannot create a temporary directory in " +
                                                                   fs::temp_directory_path().string());
    path_ = pattern;
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  ~TemporaryDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The extension module's own file: the build the stage cache is keyed by (the interpreter is not it).
fs::path this_module() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&this_module), &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  const fs::path path = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path{} : path;
}

// `actuator`: the actuator file's path, or (from Python's dict form) its TOML text when `is_text`.
std::unique_ptr<CheckRun> run_check(const std::string& actuator, bool is_text, const std::optional<study::StudyConfig>& config,
                              const std::optional<fs::path>& study_dir, std::optional<int> threads, bool cache) {
  if (threads && *threads < 1)
    throw InputError("threads", std::to_string(*threads), "None (all cores) or a number of threads >= 1");
  // Everything is read and validated before anything runs, as `seareq check` does.
  const sim::ActuatorSet actuators =
      is_text ? io::load_actuator_text(actuator, "actuator") : io::load_actuator_file(actuator);
  actuators.validate();
  std::optional<io::StudyRequirements> requirements;
  study::CheckOptions options;
  options.threads = threads.value_or(0);
  if (study_dir) {
    try {
      requirements = io::read_study_requirements(*study_dir);
    } catch (const InputError& e) {  // the message names the flag; Python's argument is `study`
      const std::string what = e.what();
      throw InputError(what.starts_with("--study") ? what.substr(2) : what);
    }
    options.threshold_m = requirements->threshold_m;
    options.threshold_source = requirements->threshold_source;
    options.statistic = requirements->statistic;
  }
  // The stage cache of `seareq check` (io/stage_cache.hpp), the same directory, keyed by this module's build.
  const study::StudyConfig& study_config = config ? *config : study::paper_study();
  std::optional<io::StageCache> stages;
  const fs::path cache_dir = cache ? io::StageCache::default_dir() : fs::path{};
  const std::string key =
      cache_dir.empty() ? "" : io::stage_cache_key(study_config, SEAREQ_VERSION, SEAREQ_GIT_REVISION, this_module());
  if (!key.empty()) {
    stages.emplace(cache_dir, key);
    if (stages->usable()) options.store = &*stages;
  }
  auto out = std::make_unique<CheckRun>();
  Channel channel;
  run_watched(
      [&](const std::atomic<bool>& stop) {
        study::CheckOptions watched = options;
        watched.cancel = &stop;
        const study::CheckResult result = study::run_check(study_config, actuators, watched);
        const TemporaryDirectory dir;
        report::CheckSources sources{is_text ? "(text)" : actuator, "", {}};
        if (study_dir) sources.lookup_margins = report::study_lookup_margins(*study_dir, actuators, result.links);
        // check.json as `seareq check` writes it: with a study, its lookup margins too.
        io::write_check(result, actuators, requirements, dir.path(),
                        study_dir ? report::lookup_margins_json(sources.lookup_margins) : nlohmann::json(nullptr));
        report::write_check_page(result, actuators, requirements, sources, dir.path());
        out->json_text = read_all(dir.path() / "check.json");
        out->csv_text = read_all(dir.path() / "check.csv");
        out->html_text = read_all(dir.path() / "check.html");
      },
      channel, py::none());
  return out;
}

// Check.write(dir): the three files into dir as `seareq check -o dir` writes them, as its transaction
// (io/transaction.hpp): dir is checked and locked before anything is written, the files go into a staging
// directory beside it, and one rename makes them dir's; a failure or an interrupt leaves dir as it was.
void write_check_files(const CheckRun& run, const fs::path& dir) {
  io::ResultsTransaction transaction(dir, "dir", {"check.json", "check.csv", "check.html"});
  io::write_file_atomically(transaction.staging() / "check.json", run.json_text);
  io::write_file_atomically(transaction.staging() / "check.csv", run.csv_text);
  io::write_file_atomically(transaction.staging() / "check.html", run.html_text);
  transaction.commit();
}

}  // namespace

void bind_check(py::module_& m) {
  py::class_<CheckRun> c(m, "CheckResult", "The C++ result of a check; seareq.Check is the interface to use.");
  c.def_readonly("json_text", &CheckRun::json_text, "check.json as `seareq check` writes it.");
  c.def_readonly("csv_text", &CheckRun::csv_text, "check.csv as `seareq check` writes it.");
  c.def_readonly("html_text", &CheckRun::html_text, "check.html as `seareq check` writes it.");
  c.def("write", &write_check_files, py::arg("dir"),
        "Writes the three files into dir as one transaction, as `seareq check -o dir` does.");
  m.def("check", &run_check, py::arg("actuator"), py::arg("is_text"), py::arg("config"), py::arg("study"),
        py::arg("threads"), py::arg("cache"));
}

}  // namespace seareq::python
