"""seareq.run and seareq.Study: the whole study from Python."""

import json
import os

from . import _seareq
from ._tables import table


class Study:
    """The result of seareq.run: the same tables and files as `seareq run` writes.

    samples       one row per gait sample (samples.csv): id, touchdown l0 [m], u and v [m/s], theta0_deg [deg],
                  slip_status, k_opt [N/m], stance_time [s], r_min [m], vaulting, leg_status,
                  peak_torque_{ankle,knee,hip}_nm [N·m]; empty cells (a stage that did not run) are NaN.
    rounds        {round name: table} for every round that ran (round-<name>.csv): omega_n_hz [Hz], xi [-],
                  ks [N·m/rad], rho [1/s], rmse_m, rmse_max_m, rmse_p95_m [m] (Eq. 11), n_ok, n_failed,
                  worst_ids (space-separated sample ids, worst first).
    requirements  the dict of requirements.json: per SEA parameter its bound, direction and round, each round's
                  criterion, threshold, Pareto corners and chosen corner, joint envelopes, counts per status.
    statement     the requirement as one line ("ωn ≥ 35 Hz (bandwidth ≥ 69.5 Hz), ξ ≥ 0.65, ...").
    timings       the stages' wall and CPU times [s] and trial counts, as in manifest.json.
    config        the Config that ran (a copy).

    Tables are pandas DataFrames when pandas is importable, else dicts {column: numpy array}.
    """

    def __init__(self, result):
        self._result = result
        self._samples = None
        self._rounds = None
        self._requirements = None

    @property
    def samples(self):
        """One row per gait sample, as samples.csv (see the class docstring for the columns and units)."""
        if self._samples is None:
            self._samples = table(self._result.samples_csv())
        return self._samples

    @property
    def rounds(self):
        """{round name: one row per grid point}, as round-<name>.csv, for every round that ran, in order."""
        if self._rounds is None:
            self._rounds = {name: table(self._result.round_csv(name)) for name in self._result.round_names()}
        return self._rounds

    @property
    def requirements(self):
        """The dict of requirements.json (a fresh copy on every access)."""
        if self._requirements is None:
            self._requirements = self._result.requirements_json()
        return json.loads(self._requirements)

    @property
    def statement(self):
        """The requirement statement `seareq run` prints, e.g. "ωn ≥ 35 Hz (bandwidth ≥ 69.5 Hz), ξ ≥ 0.65"."""
        return self._result.statement()

    @property
    def timings(self):
        """[{stage, wall_s [s], cpu_s [s] (all threads), trials}] per stage of the study."""
        return self._result.timings()

    @property
    def config(self):
        """The Config that ran (a copy)."""
        return self._result.config

    def write(self, dir):
        """Writes into `dir` (created if needed) the files `seareq run -o dir` writes, as one transaction:
        samples.csv, round-<name>.csv, round-<name>-frontier.csv, requirements.json, trajectories.csv,
        joints.csv, spectrum.csv, report.html, config.toml, manifest.json and the .seareq-results marker
        (README lists what each holds). Returns dir."""
        self._result.write(os.fspath(dir))
        return dir

    def __repr__(self):
        return f"<seareq.Study: {self.statement}>"


def run(config, threads=None, progress=None):
    """Runs the study of `config` (a seareq.Config) as `seareq run` does and returns a Study.

    threads: worker threads, None for all cores (the results do not depend on it).
    progress: None, or a callable progress(stage, done, total) called from this thread as trials finish
              (stage: "slip+ideal_leg" or "round <name>"; done and total: trials).
    The simulation runs with the GIL released; Ctrl-C stops it within a second and raises KeyboardInterrupt.
    Raises seareq.InputError for a config the pipeline rejects (e.g. a round referring to a later round).
    """
    return Study(_seareq.run(config, threads, progress))
