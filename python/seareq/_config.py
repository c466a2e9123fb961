"""Item access of seareq.Config by key path, and the live views of its tables and table arrays.

The checks and messages are the C++ config schema's (io::path_kind, io::get, io::set, bound as Config._kind,
_get, _children and _assign): this module only walks paths and converts views to plain dicts and lists.
"""

from collections.abc import Mapping, Sequence

from . import _seareq


def _plain(value):
    """A view as the dict or list it shows (a snapshot); other values as they are."""
    if isinstance(value, (ConfigTable, ConfigArray)):
        return value.to_python()
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _item(config, path):
    kind = config._kind(path)
    if kind == "table":
        return ConfigTable(config, path)
    if kind == "table_array":
        return ConfigArray(config, path)
    return config._get(path)


def _join(prefix, name):
    return f"{prefix}.{name}" if prefix else name


class _View:
    """What the two views share: the config they show and the key path of what they show."""

    __slots__ = ("_config", "_path")

    def __init__(self, config, path):
        self._config, self._path = config, path

    @property
    def path(self):
        """The key path of the table or table array this view shows ("" for the whole config)."""
        return self._path

    def __repr__(self):
        return f"{type(self).__name__}({self._path!r}, {self.to_python()!r})"


class ConfigTable(_View, Mapping):
    """A live view of one table of a Config ("slip.box", "robot.links[0]", "rounds[1].x").

    view[name] is what config[path + "." + name] is: a key's value, or a view of a table or table array below;
    view[name] = value sets it through the config (checked as Config.__setitem__ checks). Iterating gives the
    names of the keys that have a value and of the tables below, in the order of docs/config.md. to_python()
    (or dict(view)) is a plain snapshot; a view compares equal to the dict it shows.
    """

    __slots__ = ()

    def __getitem__(self, name):
        return _item(self._config, _join(self._path, name))

    def __setitem__(self, name, value):
        self._config[_join(self._path, name)] = value

    def _names(self):
        # As the config's TOML has them: no key without a value, no table without a key.
        for name in self._config._children(self._path):
            item = self[name]
            if item is not None and not (isinstance(item, ConfigTable) and len(item) == 0):
                yield name

    def __iter__(self):
        return self._names()

    def __len__(self):
        return sum(1 for _ in self._names())

    def to_python(self):
        """A plain dict of this table: keys' values, and dicts and lists for the tables and arrays below."""
        return {name: _plain(self[name]) for name in self}

    def __eq__(self, other):
        if isinstance(other, (ConfigTable, Mapping)):
            return self.to_python() == _plain(other)
        return NotImplemented


class ConfigArray(_View, Sequence):
    """A live view of one table array of a Config ("robot.links", "rounds"): a sequence of ConfigTable views.

    view[k] is config[f"{path}[{k}]"] (negative k counts from the end); len(view) its number of entries.
    Assign a whole list of dicts through the config (config["rounds"] = [...]) to change the number of
    entries. to_python() (or list(...)) is a plain snapshot; a view compares equal to the list it shows.
    """

    __slots__ = ()

    def __len__(self):
        return self._config._get(self._path)

    def __getitem__(self, index):
        if isinstance(index, slice):
            return [self[k] for k in range(*index.indices(len(self)))]
        count = len(self)
        k = index + count if index < 0 else index
        if not 0 <= k < count:
            raise IndexError(f"{self._path}[{index}]: no such entry; expected an index below {count}")
        return ConfigTable(self._config, f"{self._path}[{k}]")

    def to_python(self):
        """A plain list of this array's entries, each a dict."""
        return [entry.to_python() for entry in self]

    def __eq__(self, other):
        if isinstance(other, (ConfigArray, list, tuple)):
            return self.to_python() == _plain(other)
        return NotImplemented



def _getitem(self, key):
    """config[key]: the value at a key path ("sampling.n", "robot.links[0].mass_kg", "slip.box.l0_m" as
    [min, max]; None for an optional key not set), or a live ConfigTable / ConfigArray view of a table
    ("slip.box", "rounds[0]") or table array ("robot.links"). Units are in the key names (docs/config.md).
    Raises seareq.ConfigKeyError (a KeyError) for a path that names nothing."""
    return _item(self, key)


def _setitem(self, key, value):
    """config[key] = value: sets a key (bool, int, float, str, [min, max] for a range), a table (a dict of the
    keys to set) or a table array (a list of dicts: its number of entries, then their keys), and checks the
    whole config as a config file is checked. Raises seareq.InputError (a ValueError) with the loader's message
    and leaves the config unchanged when a value is not allowed."""
    self._assign(key, _plain(value))


def _contains(self, key):
    """Whether a key path names a key, table or element of this config."""
    try:
        self._kind(key)
    except KeyError:
        return False
    return True


def _to_python(self):
    """The whole config as plain dicts and lists (what tomllib.loads(config.to_toml()) gives)."""
    return ConfigTable(self, "").to_python()


for _name, _function in (("__getitem__", _getitem), ("__setitem__", _setitem), ("__contains__", _contains),
                         ("to_python", _to_python)):
    _function.__name__, _function.__qualname__ = _name, f"Config.{_name}"  # as help() names them
    setattr(_seareq.Config, _name, _function)
