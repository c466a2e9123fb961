#pragma once
// The private extension module seareq._seareq (python/seareq/ is the package users import). One bind_* per
// C++ area, in module.cpp's order; each only converts and forwards: the logic stays in the C++ layers.

#include <pybind11/pybind11.h>

namespace seareq::python {

void bind_errors(pybind11::module_& m);  // seareq::InputError → seareq.InputError (a ValueError)
void bind_config(pybind11::module_& m);  // study::StudyConfig → seareq.Config
void bind_trial(pybind11::module_& m);   // io::run_trial → seareq.trial, seareq.Trial
void bind_study(pybind11::module_& m);   // study::run_study → seareq._seareq.run, StudyResult
void bind_check(pybind11::module_& m);   // study::run_check → seareq._seareq.check, CheckResult

}  // namespace seareq::python
