// seareq.run: the whole study (study::run_study) on a worker thread while the calling thread, with the GIL
// released between checks, delivers progress and watches for Ctrl-C (worker.hpp); its result files come from the io writers
// the command line uses, so the Python package parses the very text `seareq run` writes.
#include <atomic>
#include <sstream>

#include <tbb/info.h>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "worker.hpp"
#include "seareq/core/error.hpp"
#include "seareq/io/manifest.hpp"
#include "seareq/io/results.hpp"
#include "seareq/io/transaction.hpp"
#include "seareq/report/run_files.hpp"
#include "seareq/study/pipeline.hpp"

namespace py = pybind11;

namespace seareq::python {
namespace {

struct StudyRun {
  study::StudyResult result;
  io::RunInfo info;  // version, revision, start and end of the study, threads (end_utc set again by write)
};

std::unique_ptr<StudyRun> run_study_py(const study::StudyConfig& config, std::optional<int> threads, py::object progress) {
  if (threads && *threads < 1)
    throw InputError("threads", std::to_string(*threads), "None (all cores) or a number of threads >= 1");
  auto run = std::make_unique<StudyRun>();
  run->info = {SEAREQ_VERSION, SEAREQ_GIT_REVISION, io::utc_now_iso8601(), "",
               threads ? *threads : tbb::info::default_concurrency()};
  Channel channel;
  study::RunOptions options;
  options.threads = threads.value_or(0);
  if (!progress.is_none())
    options.progress = [&channel](const std::string& stage, long done, long total) { channel.post(stage, done, total); };
  run_watched(
      [&](const std::atomic<bool>& stop) {
        study::RunOptions watched = options;
        watched.cancel = &stop;
        run->result = study::run_study(config, watched);
      },
      channel, progress);
  run->info.end_utc = io::utc_now_iso8601();
  return run;
}

template <class Write>
std::string text_of(Write&& write) {
  std::ostringstream out;
  write(out);
  return out.str();
}

const study::RoundResult& round_named(const StudyRun& s, const std::string& name) {
  for (const study::RoundResult& r : s.result.rounds)
    if (r.ran && r.spec.name == name) return r;
  throw py::key_error("no round named '" + name + "' ran");
}

}  // namespace

void bind_study(py::module_& m) {
  py::class_<StudyRun> s(m, "StudyResult", "The C++ result of a study; seareq.Study is the interface to use.");
  s.def_property_readonly("config", [](const StudyRun& x) { return x.result.config; });
  s.def("samples_csv", [](const StudyRun& x) { return text_of([&](std::ostream& o) { io::write_samples_csv(o, x.result); }); });
  s.def("round_names", [](const StudyRun& x) {
    std::vector<std::string> names;
    for (const study::RoundResult& r : x.result.rounds)
      if (r.ran) names.push_back(r.spec.name);
    return names;
  });
  s.def("round_csv", [](const StudyRun& x, const std::string& name) {
    return text_of([&](std::ostream& o) { io::write_round_csv(o, round_named(x, name), x.result.config); });
  });
  s.def("requirements_json", [](const StudyRun& x) { return io::requirements_json(x.result).dump(2) + "\n"; });
  s.def("statement", [](const StudyRun& x) { return io::requirement_statement(x.result); });
  s.def("timings", [](const StudyRun& x) {
    py::list out;
    for (const study::StageTiming& t : x.result.timings) {
      py::dict d;
      d["stage"] = t.stage;
      d["wall_s"] = t.wall_s;
      d["cpu_s"] = t.cpu_s;
      d["trials"] = t.trials;
      out.append(d);
    }
    return out;
  });
  s.def("write", [](StudyRun& x, const std::filesystem::path& dir) {
    // As `seareq run -o dir`: the recorded config names dir as its output, and the manifest times this write.
    struct Restore {  // the result as it was, however the write ends
      StudyRun& x;
      std::string output_dir;
      std::vector<study::StageTiming> timings;
      ~Restore() {
        x.result.config.output_dir = std::move(output_dir);
        x.result.timings = std::move(timings);
      }
    } restore{x, x.result.config.output_dir, x.result.timings};
    x.result.config.output_dir = dir.string();
    io::RunInfo info = x.info;
    io::ResultsTransaction transaction(dir, "dir");  // as `seareq run`: DIR replaced whole, or left as it was
    report::write_run_files(x.result, info, transaction.staging(), dir);
    transaction.commit();
  }, py::arg("dir"));
  m.def("run", &run_study_py, py::arg("config"), py::arg("threads") = py::none(), py::arg("progress") = py::none());
}

}  // namespace seareq::python
