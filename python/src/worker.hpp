#pragma once
// Long C++ work (a study, a check) on a worker thread while the calling thread, with the GIL released between
// checks, delivers progress to Python and watches for Ctrl-C. Whatever way the caller leaves (a KeyboardInterrupt,
// an exception from the progress callable), the work is asked to stop through its cancel flag and joined, so no
// thread outlives the call.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include <pybind11/pybind11.h>

namespace seareq::python {

// How often the calling thread checks for signals: well under the second Ctrl-C may take.
inline constexpr std::chrono::milliseconds kPollInterval{50};

struct ProgressEvent {
  std::string stage;
  long done, total;
};

// What the worker thread hands to the calling thread.
struct Channel {
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<ProgressEvent> events;
  bool finished = false;
  std::exception_ptr error;

  // A progress function for study::RunOptions: queues the event for the calling thread.
  void post(const std::string& stage, long done, long total) {
    std::lock_guard lock(mutex);
    events.push_back({stage, done, total});
    changed.notify_all();
  }
};

// Runs `work(stop)` on a worker thread and waits for it on the calling thread (which holds the GIL), handing
// queued progress events to `progress` (None: dropped) and raising KeyboardInterrupt on Ctrl-C. `work` must
// poll `stop` (e.g. as RunOptions::cancel) and may post progress to `channel`. Rethrows what `work` threw.
inline void run_watched(const std::function<void(const std::atomic<bool>& stop)>& work, Channel& channel,
                        const pybind11::object& progress) {
  std::atomic<bool> stop{false};
  std::thread worker([&] {
    try {
      work(stop);
    } catch (...) {
      std::lock_guard lock(channel.mutex);
      channel.error = std::current_exception();
    }
    std::lock_guard lock(channel.mutex);
    channel.finished = true;
    channel.changed.notify_all();
  });
  struct StopAndJoin {  // however this function is left: ask the work to stop, then join without the GIL
    std::atomic<bool>& stop;
    std::thread& worker;
    ~StopAndJoin() {
      stop.store(true);
      pybind11::gil_scoped_release release;
      worker.join();
    }
  } stop_and_join{stop, worker};
  for (bool finished = false; !finished;) {
    std::deque<ProgressEvent> events;
    {
      pybind11::gil_scoped_release release;
      std::unique_lock lock(channel.mutex);
      channel.changed.wait_for(lock, kPollInterval, [&] { return channel.finished || !channel.events.empty(); });
      events.swap(channel.events);
      finished = channel.finished;
    }
    if (!progress.is_none())
      for (const ProgressEvent& e : events) progress(e.stage, e.done, e.total);
    if (PyErr_CheckSignals() != 0) throw pybind11::error_already_set();  // KeyboardInterrupt from Ctrl-C
  }
  std::lock_guard lock(channel.mutex);
  if (channel.error) std::rethrow_exception(channel.error);
}

}  // namespace seareq::python
