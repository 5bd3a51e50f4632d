"""CSV export of time and frequency responses."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from symveh.errors import SymvehError


def write_csv(path: str | Path, columns: dict[str, np.ndarray], units: dict[str, str] | None = None) -> Path:
    """Write equal-length 1-D columns to ``path`` with a header ``name [unit]``.

    Parameters
    ----------
    path : str or Path
    columns : dict
        Column name -> 1-D array, all the same length.
    units : dict, optional
        Column name -> unit shown in the header.

    Returns
    -------
    Path
    """
    path = Path(path)
    arrays = {k: np.asarray(v) for k, v in columns.items()}
    lengths = {a.shape for a in arrays.values()}
    if len(lengths) != 1 or len(next(iter(lengths))) != 1:
        raise SymvehError("CSV columns must be 1-D and of equal length; export one design at a time.")
    units = units or {}
    header = [f"{k} [{units[k]}]" if units.get(k) else k for k in arrays]
    try:
        with path.open("w", newline="") as fh:
            writer = csv.writer(fh)
            writer.writerow(header)
            writer.writerows(zip(*(a.tolist() for a in arrays.values())))
    except OSError as exc:
        raise SymvehError(f"cannot write {path} ({exc.strerror}); give a writable path.") from None
    return path


def time_response_columns(response) -> tuple[dict[str, np.ndarray], dict[str, str]]:
    """Columns ``t``, every input, every output of a one-design :class:`~symveh.analysis.simulate.TimeResponse`."""
    if response.outputs.ndim != 2:
        raise SymvehError("this time response holds a batch of designs; export one design at a time.")
    cols = {"t": response.t}
    units = {"t": "s"}
    for i, name in enumerate(response.input_names):
        cols[name] = response.inputs[:, i]
    for i, name in enumerate(response.output_names):
        cols[name] = response.outputs[:, i]
        units[name] = response.output_units[i]
    return cols, units


def write_time_response(path: str | Path, response) -> Path:
    """CSV of a one-design time response: ``t``, the inputs, the outputs."""
    cols, units = time_response_columns(response)
    return write_csv(path, cols, units)
