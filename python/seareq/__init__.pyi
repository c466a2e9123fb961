# Type stubs of the seareq package (editors complete names from these; the docstrings hold the units).
import os
from typing import Any, Callable, Iterator, Mapping, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str
git_revision: str

ConfigValue = Union[bool, int, float, str, list[float], None]
Table = Any  # a pandas.DataFrame when pandas is importable, else dict[str, np.ndarray]

class InputError(ValueError):
    """A value the user gave is not allowed; str(e) is the command line's message, one line per problem."""

class ConfigKeyError(InputError, KeyError):
    """A key path that names no key of the config, or an element that does not exist (the loader's message)."""

class ConfigTable(Mapping[str, Any]):
    """A live view of one table of a Config ("slip.box", "robot.links[0]"); assigning through it sets the config."""
    @property
    def path(self) -> str:
        """The key path of this table ("" for the whole config)."""
    def __getitem__(self, name: str) -> Union[ConfigValue, ConfigTable, ConfigArray]: ...
    def __setitem__(self, name: str, value: Any) -> None: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def to_python(self) -> dict[str, Any]:
        """A plain dict snapshot of this table."""

class ConfigArray(Sequence[ConfigTable]):
    """A live view of one table array of a Config ("robot.links", "rounds"): ConfigTable views of its entries."""
    @property
    def path(self) -> str:
        """The key path of this table array."""
    @overload
    def __getitem__(self, index: int) -> ConfigTable: ...
    @overload
    def __getitem__(self, index: slice) -> list[ConfigTable]: ...
    def __len__(self) -> int: ...
    def to_python(self) -> list[dict[str, Any]]:
        """A plain list snapshot of this array's entries."""

class Config:
    """The study's configuration; item access by key path ("sampling.n", "robot.links[0].mass_kg"), checked as a
    config file is checked."""
    def __init__(self) -> None: ...
    @staticmethod
    def default() -> Config:
        """The paper's study: N = 300 IHS samples of the Table 1 box, then its rounds."""
    @staticmethod
    def load(path: Union[str, os.PathLike[str]]) -> Config:
        """Reads a TOML config file (docs/config.md); raises InputError listing every problem."""
    @staticmethod
    def from_toml(text: str, source: str = "<string>") -> Config:
        """Parses TOML text; `source` is the name the messages start with."""
    def to_toml(self) -> str:
        """The complete config as TOML, every key spelled out."""
    def to_python(self) -> dict[str, Any]:
        """The whole config as plain dicts and lists (tomllib.loads(config.to_toml()))."""
    def __getitem__(self, key: str) -> Union[ConfigValue, ConfigTable, ConfigArray]:
        """A key's value, or a live view of a table or table array; ConfigKeyError when the path names nothing."""
    def __setitem__(self, key: str, value: Any) -> None:
        """Sets a key, a table (dict) or a table array (list of dicts); InputError (config unchanged) if not allowed."""
    def __contains__(self, key: str) -> bool: ...
    def __eq__(self, other: object) -> bool: ...
    def copy(self) -> Config:
        """An independent copy."""

class Trial:
    """One gait sample through the stages; the reports are the members of `seareq trial`'s JSON.

    A two-segment leg (shank, thigh) has knee and hip only: its reports leave the ankle out and its arrays'
    ankle column (phi_rad's foot column) is 0, as is tau_ankle_nm."""
    @property
    def slip(self) -> dict[str, Any]:
        """Shooting K: status, roots, k_opt [N/m], stance_time [s], r_min [m], ..."""
    @property
    def leg(self) -> dict[str, Any]:
        """Ideal leg: status, r_reach_min [m], stance_time [s], peak/rms torque [N·m], speed [rad/s], power [W]
        per joint (ankle, knee, hip; knee and hip for a two-segment leg)."""
    @property
    def sea(self) -> Optional[dict[str, Any]]:
        """SEA leg (None without sea=): bandwidth_hz [Hz], status, rmse_m [m], t_failed [s], peak_torque_nm
        {ankle, knee} ({knee} for a two-segment leg)."""
    @property
    def json(self) -> dict[str, Any]:
        """{slip, leg, sea}: json.loads of `seareq trial`'s output."""
    def to_json(self, indent: int = 2) -> str:
        """What `seareq trial` prints (indent=2), without the final newline."""
    @property
    def ideal_trajectory(self) -> Optional[dict[str, npt.NDArray[np.float64]]]:
        """t_s [s], hip_x_m, hip_y_m [m], phi_rad [rad] (n×3), joint_rate_rad_s [rad/s], torque_nm [N·m],
        power_w [W] (n×3: ankle, knee, hip; a two-segment leg's first column is 0); None without a gait."""
    @property
    def sea_trajectory(self) -> Optional[dict[str, npt.NDArray[np.float64]]]:
        """t_s [s], hip_x_m, hip_y_m [m], tau_ankle_nm (0 for a two-segment leg), tau_knee_nm [N·m]; None unless
        the SEA leg ran."""
    def trajectory_csv(self) -> str:
        """What `seareq trial --trajectory FILE` writes."""

def trial(config: Config, *, l0_m: float, u_m_s: float, v_m_s: float, theta0_deg: float,
          sea: Optional[Mapping[str, float]] = None) -> Trial:
    """One gait sample: l0_m [m], u_m_s, v_m_s [m/s], theta0_deg [deg]; sea {omega_n_hz [Hz] (or wn_hz), xi, ks [N·m/rad], rho [1/s]}."""

class Study:
    """The result of run(): the tables and files of `seareq run`."""
    @property
    def samples(self) -> Table:
        """samples.csv: one row per gait sample."""
    @property
    def rounds(self) -> dict[str, Table]:
        """round-<name>.csv per round that ran: one row per grid point."""
    @property
    def requirements(self) -> dict[str, Any]:
        """The dict of requirements.json."""
    @property
    def statement(self) -> str:
        """The requirement statement `seareq run` prints."""
    @property
    def timings(self) -> list[dict[str, Any]]:
        """Per stage: stage, wall_s [s], cpu_s [s], trials."""
    @property
    def config(self) -> Config:
        """The Config that ran (a copy)."""
    def write(self, dir: Union[str, os.PathLike[str]]) -> Union[str, os.PathLike[str]]:
        """Writes the files `seareq run -o dir` writes; returns dir."""

def run(config: Config, threads: Optional[int] = None,
        progress: Optional[Callable[[str, int, int], Any]] = None) -> Study:
    """Runs the study; threads None for all cores; progress(stage, done, total). Ctrl-C: KeyboardInterrupt."""

class Check:
    """The result of check(): check.json and check.csv of `seareq check`, and what they say."""
    @property
    def passed(self) -> bool:
        """True when the actuator does the study's task (`seareq check` exit status 0)."""
    @property
    def verdict(self) -> str:
        """The one-line verdict `seareq check` prints."""
    @property
    def threshold_m(self) -> float:
        """The RMSE threshold [m]."""
    @property
    def threshold_source(self) -> str:
        """Where the threshold came from."""
    @property
    def pooled_rmse_m(self) -> float:
        """The pooled RMSE (Eq. 11) over the checked gaits [m]."""
    @property
    def gaits(self) -> Table:
        """check.csv: one row per checked gait."""
    @property
    def json(self) -> dict[str, Any]:
        """The dict of check.json."""
    def write(self, dir: Union[str, os.PathLike[str]]) -> Union[str, os.PathLike[str]]:
        """Writes check.json, check.csv and check.html as `seareq check -o dir` does, as one transaction (dir
        replaced whole, or as it was); returns dir."""

def check(actuator: Union[str, os.PathLike[str], Mapping[str, Mapping[str, Union[bool, int, float, str]]]],
          config: Optional[Config] = None, study: Optional[Union[str, os.PathLike[str]]] = None,
          threads: Optional[int] = None) -> Check:
    """Checks an actuator (a file, or its tables as a dict; units in the key names) against the study's task.
    Ctrl-C: KeyboardInterrupt."""
