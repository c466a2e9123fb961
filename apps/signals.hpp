#pragma once
// SIGINT and SIGTERM during a long command (issue 12): the handler only raises a flag; the study checks it
// between trials (study::RunOptions::cancel) and the command between its writes, then unwinds with
// study::Cancelled, so the results directory stays as it was (io/transaction.hpp). main exits 128 + signal
// (130 for SIGINT, 143 for SIGTERM). A second signal of either kind ends the process at once (default action).

#include <atomic>

namespace seareq::app {

// Installs the handlers for the object's lifetime (the previous dispositions come back afterwards).
class CancelOnSignal {
 public:
  CancelOnSignal();
  ~CancelOnSignal();
  CancelOnSignal(const CancelOnSignal&) = delete;
  CancelOnSignal& operator=(const CancelOnSignal&) = delete;
};

// Raised by the handler; never lowered.
const std::atomic<bool>& cancel_requested();
// The signal that raised it (0 when none).
int received_signal();
// After every rank stopped at the same chunk (study::Cancelled from the executor), makes each report the same
// signal: the largest any rank received (a SIGTERM sent to rank 0 alone stops the others, which received none,
// and all exit 143). Call it on every rank.
void share_received_signal();
// Throws study::Cancelled when a signal arrived.
void throw_if_cancelled();

}  // namespace seareq::app
