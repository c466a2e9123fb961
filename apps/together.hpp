#pragma once
// What a command does when it runs as one of several MPI ranks (study/ranks.hpp): every rank reads and checks
// the same input, and only rank 0 prints and writes.

#include <functional>
#include <iosfwd>

namespace seareq::app {

// Runs a command's set-up (reading and validating its input, claiming its output) on every rank and makes the
// ranks agree before any work: when it throws on some rank, every rank ends with the worst exit status and the
// message is printed once, by the lowest rank that failed. Alone (no mpirun) it just runs set_up.
void set_up_together(const std::function<void()>& set_up);

// Whether this process prints errors: rank 0, or the rank set_up_together chose.
bool reports_errors();

// The exit status main gives the exception being handled (inside a catch block), printing its message when
// print is true and this process reports errors.
int exit_status_of_current_exception(bool print);

// Whether the exception being handled (inside a catch block) ends every rank at the same point: a command-line
// error (every rank parses the same argv), what set_up_together agreed, a stop (agreed at a chunk's end). Anything
// else was thrown on this rank alone, after set-up, while the others may wait in a collective.
bool every_rank_agrees_on_current_exception();

// For an exception thrown on this rank alone: prints its message from this rank (named, when there are several)
// and ends every rank with its exit status, instead of leaving the others blocked in a collective.
[[noreturn]] void end_every_rank_for_current_exception();

// std::cout on rank 0; a stream that drops everything on the others.
std::ostream& out();

}  // namespace seareq::app
