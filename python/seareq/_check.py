"""seareq.check and seareq.Check: does this actuator do the study's task (`seareq check`, docs/check.md)."""

import json
import os
from collections.abc import Mapping

from . import _seareq
from ._tables import table


def _toml_value(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)  # the shortest round-trip form; inf, -inf and nan are TOML's spellings too
    if isinstance(value, str):
        return json.dumps(value)  # a JSON string is a TOML basic string
    raise TypeError(f"actuator value {value!r}: expected a bool, int, float or str")


def _actuator_toml(tables):
    """The actuator file's TOML for {table: {key: value}} ({"all": {"model": "parametric", ...}})."""
    lines = []
    for name, keys in tables.items():
        if not isinstance(keys, Mapping):
            raise TypeError(f"actuator table {name!r}: expected a dict of its keys, not {type(keys).__name__}")
        lines.append(f"[{name}]")
        lines += [f"{key} = {_toml_value(value)}" for key, value in keys.items()]
        lines.append("")
    return "\n".join(lines)


class Check:
    """The result of seareq.check: check.json and check.csv as `seareq check` writes them, and what they say.

    passed            True when the actuator does the task: the criterion's statistic (the pooled RMSE, Eq. 11,
                      by default) meets the threshold and no gait failed its run or exceeded its spring's travel (`seareq check` exit 0)
    verdict           the one line `seareq check` prints
    threshold_m       the RMSE threshold [m]; threshold_source says where it came from
    pooled_rmse_m     the pooled RMSE over the checked gaits [m] (Eq. 11)
    gaits             one row per checked gait (check.csv): id, status, rmse_m [m], pass, reason, stance_time_s
                      [s], and per joint (ankle, knee, hip) peak_motor_torque_nm [N·m], peak_motor_speed_rad_s
                      [rad/s], peak_deflection_rad [rad], peak_spring_torque_nm and rms_spring_torque_nm [N·m],
                      peak_torque_limited_s and torque_speed_limited_s [s] (time at the limits)
    json              the dict of check.json: the actuators (a physical SEA's Eq. 6-9 equivalent and its
                      warnings), counts per reason, per gait results, the envelope, and with study= the margins
    A table is a pandas DataFrame when pandas is importable, else a dict {column: numpy array}.
    """

    def __init__(self, result):
        self._result = result
        self._json = json.loads(result.json_text)
        self._gaits = None

    @property
    def passed(self):
        """True when the actuator does the study's task (its criterion's statistic, no failed run, travel kept)."""
        return bool(self._json["pass"])

    @property
    def verdict(self):
        """The one-line verdict `seareq check` prints."""
        return self._json["verdict"]

    @property
    def threshold_m(self):
        """The RMSE threshold each gait and the pooled RMSE are judged against [m]."""
        return self._json["threshold_m"]

    @property
    def threshold_source(self):
        """Where the threshold came from (the study's first round, or the results given as study=)."""
        return self._json["threshold_source"]

    @property
    def pooled_rmse_m(self):
        """The pooled RMSE (Eq. 11) over the checked gaits [m]."""
        return self._json["pooled_rmse_m"]

    @property
    def gaits(self):
        """One row per checked gait, as check.csv (see the class docstring for the columns and units)."""
        if self._gaits is None:
            self._gaits = table(self._result.csv_text)
        return self._gaits

    @property
    def json(self):
        """The dict of check.json (a fresh copy on every access)."""
        return json.loads(self._result.json_text)

    def write(self, dir):
        """Writes check.json, check.csv and check.html into `dir` (created if needed), the bytes
        `seareq check -o dir` writes (check.html names the actuator as it was given here), as one transaction,
        as the command line does: dir ends with these three files and seareq's .seareq-results marker, or, when
        the write fails, as it was. A dir that is a file, holds other programs' files or another command's
        results (a run's) raises seareq.InputError before anything is written; one another seareq command is
        writing, or a write that fails (a full disk), raises RuntimeError. Returns dir."""
        self._result.write(os.fspath(dir))
        return dir

    def __repr__(self):
        return f"<seareq.Check: {self.verdict}>"


def check(actuator, config=None, study=None, threads=None, cache=True):
    """Checks an actuator against the study's task, as `seareq check ACTUATOR [CONFIG] [--study DIR]` does:
    every gait that is ok at stage 3 of the study is run with the actuators and judged against the study's
    criterion (docs/check.md). Returns a Check.

    actuator: the path of an actuator file (TOML, docs/check.md; examples/actuators/), or its tables as a dict,
              e.g. {"all": {"model": "parametric", "omega_n_hz": 35.0, "xi": 0.65, "ks_nm_per_rad": 100.0,
              "rho_per_s": 5.0}} (units in the key names: Hz, N·m/rad, 1/s, N·m, rad/s, rad).
    config:   the study (a seareq.Config); None for the paper's.
    study:    None, or the results directory of a finished study (`seareq run -o DIR` or Study.write(DIR)):
              its last round's threshold [m], and the margins of the actuator to its requirements in .json.
    threads:  worker threads, None for all cores (the results do not depend on it).
    cache:    take stages 1-3 and the threshold from `seareq check`'s stage cache when this study was checked
              before by this build (SEAREQ_CACHE_DIR, else $XDG_CACHE_HOME/seareq or ~/.cache/seareq; docs/check.md),
              and keep them there otherwise; False computes everything. The results are the same either way.
    Raises seareq.InputError with the command line's message for an actuator, study or value not allowed.
    The simulation runs with the GIL released; Ctrl-C stops it within a second and raises KeyboardInterrupt.
    """
    if isinstance(actuator, Mapping):
        text, is_text = _actuator_toml(actuator), True
    else:
        text, is_text = os.fspath(actuator), False
    return Check(_seareq.check(text, is_text, config, None if study is None else os.fspath(study), threads,
                               bool(cache)))
