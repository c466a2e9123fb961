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

// std::cout on rank 0; a stream that drops everything on the others.
std::ostream& out();

}  // namespace seareq::app
