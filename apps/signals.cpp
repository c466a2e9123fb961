#include "signals.hpp"

#include <csignal>

#include "seareq/study/pipeline.hpp"
#include "seareq/study/ranks.hpp"

namespace seareq::app {
namespace {

std::atomic<bool> g_cancel{false};
volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_previous_int {}, g_previous_term {};

extern "C" void on_signal(int signal) {
  g_signal = signal;
  g_cancel.store(true);  // lock-free (checked in the constructor): safe in a handler
}

}  // namespace

CancelOnSignal::CancelOnSignal() {
  static_assert(std::atomic<bool>::is_always_lock_free);
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the second signal takes the default action
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

CancelOnSignal::~CancelOnSignal() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

const std::atomic<bool>& cancel_requested() { return g_cancel; }
int received_signal() { return g_signal; }

void share_received_signal() { g_signal = study::ranks::max(static_cast<int>(g_signal)); }

void throw_if_cancelled() {
  if (g_cancel.load()) throw study::Cancelled();
}

}  // namespace seareq::app
