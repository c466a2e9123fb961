"""Tables from the CSV text the C++ io writers produce (the very text `seareq run` writes to its files).

Numbers are read back exactly: the writers print the shortest representation that round-trips, and both
pandas (float_precision="round_trip") and float() read it to the same double.
"""

import csv
import io

import numpy as np

try:
    import pandas as _pd
except ImportError:  # pandas is optional: tables are then dicts of numpy arrays
    _pd = None


def _column(cells):
    """One CSV column as a numpy array: int64 when every cell is an integer, float64 when every non-empty cell
    is a number (empty cells: NaN), else an object array of the strings."""
    if cells and all(c.lstrip("-").isdigit() for c in cells):
        return np.array([int(c) for c in cells], dtype=np.int64)
    try:
        return np.array([float(c) if c != "" else np.nan for c in cells], dtype=np.float64)
    except ValueError:
        return np.array(cells, dtype=object)


def table(text):
    """A pandas DataFrame of the CSV text when pandas is importable, else a dict {column: numpy array}."""
    if _pd is not None:
        return _pd.read_csv(io.StringIO(text), float_precision="round_trip", keep_default_na=False,
                            na_values=[""])
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    return {name: _column([row[k] for row in body]) for k, name in enumerate(header)}
