"""seareq: what a running leg's series-elastic actuators must be able to do, from Python.

The same library as the `seareq` command line, with the same numbers:

    import seareq
    config = seareq.Config.default()          # the paper's study; Config.load("study.toml") for a file
    config["sampling.n"] = 100                # any key of docs/config.md, by key path, checked on assignment
    config["robot.links"][0]["mass_kg"] = 0.2 # tables and table arrays are live views
    study = seareq.run(config)                # Study: .samples, .rounds["I"], .requirements, .write(dir)
    trial = seareq.trial(config, l0_m=0.363, u_m_s=1.95, v_m_s=0.08, theta0_deg=35.9,
                         sea={"omega_n_hz": 35, "xi": 0.65, "ks": 100, "rho": 5})

Units are in the names (l0_m [m], u_m_s [m/s], omega_n_hz [Hz], torque_nm [N·m]); docs/method.md explains the
method, docs/config.md every config key.
"""

from ._seareq import Config, ConfigKeyError, InputError, Trial, __version__, git_revision, trial
from ._check import Check, check
from ._config import ConfigArray, ConfigTable
from ._study import Study, run

__all__ = ["Check", "Config", "ConfigArray", "ConfigKeyError", "ConfigTable", "InputError", "Study", "Trial", "check", "run", "trial",
           "__version__", "git_revision"]
