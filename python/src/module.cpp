#include "bindings.hpp"

#include "seareq/core/error.hpp"

PYBIND11_MODULE(_seareq, m) {
  m.doc() = "The compiled core of the seareq package (import seareq, not this module).";
  m.attr("__version__") = SEAREQ_VERSION;
  m.attr("git_revision") = SEAREQ_GIT_REVISION;
  seareq::python::bind_errors(m);
  seareq::python::bind_config(m);
  seareq::python::bind_trial(m);
  seareq::python::bind_study(m);
  seareq::python::bind_check(m);
}

namespace seareq::python {

void bind_errors(pybind11::module_& m) {
  // A bad value the user gave (a config key, a trial argument), with the command line's message (without its
  // "seareq: " prefix). A ValueError, so code that catches ValueError catches it too.
  pybind11::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  m.attr("InputError").attr("__doc__") =
      "A value the user gave is not allowed (a config key, a trial argument, a file). str(e) is the message the "
      "command line prints, one line per problem: for a config, 'SOURCE:LINE:COL: key 'a.b': <what is wrong>; "
      "expected <what is allowed>'. Subclass of ValueError.";
}

}  // namespace seareq::python
