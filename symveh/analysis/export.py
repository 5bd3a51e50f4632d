"""CSV export of time and frequency responses."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np

from symveh.errors import SymvehError
from symveh.units import header_unit


def render_csv(columns: dict[str, np.ndarray], units: dict[str, str] | None = None) -> str:
    """The CSV text of equal-length 1-D columns with a header ``name [unit]`` (``m/s^2``: pint reads it back).

    Parameters
    ----------
    columns : dict
        Column name -> 1-D array, all the same length.
    units : dict, optional
        Column name -> unit shown in the header.

    Returns
    -------
    str
    """
    arrays = {k: np.asarray(v) for k, v in columns.items()}
    lengths = {a.shape for a in arrays.values()}
    if len(lengths) != 1 or len(next(iter(lengths))) != 1:
        raise SymvehError("CSV columns must be 1-D and of equal length; export one design at a time.")
    units = units or {}
    header = [f"{k} [{header_unit(units[k])}]" if units.get(k) else k for k in arrays]
    buffer = io.StringIO(newline="")
    writer = csv.writer(buffer)
    writer.writerow(header)
    writer.writerows(zip(*(a.tolist() for a in arrays.values())))
    return buffer.getvalue()


def write_csv(path: str | Path, columns: dict[str, np.ndarray], units: dict[str, str] | None = None) -> Path:
    """Write :func:`render_csv` of the columns to ``path`` whole: a temporary file renamed into place.

    A failure (a full disk, a file-size limit) leaves no file and an
    existing one untouched, never a CSV cut mid-row.

    Returns
    -------
    Path
    """
    from symveh.codegen.files import atomic_write

    path = Path(path)
    try:
        atomic_write(path, render_csv(columns, units), make_parents=False)
    except OSError as exc:
        raise SymvehError(f"cannot write {path} ({exc.strerror}); give a writable path.") from None
    return path


def time_response_columns(response) -> tuple[dict[str, np.ndarray], dict[str, str]]:
    """Columns ``t``, every input, every output of a one-design :class:`~symveh.analysis.simulate.TimeResponse`."""
    if response.outputs.ndim != 2:
        raise SymvehError("this time response holds a batch of designs; export one design at a time.")
    cols = {"t": response.t}
    units = {"t": "s"}
    known = len(response.input_units) == len(response.input_names)
    for i, name in enumerate(response.input_names):
        cols[name] = response.inputs[:, i]
        units[name] = response.input_units[i] if known else ""
    for i, name in enumerate(response.output_names):
        cols[name] = response.outputs[:, i]
        units[name] = response.output_units[i]
    return cols, units


def write_time_response(path: str | Path, response) -> Path:
    """CSV of a one-design time response: ``t``, the inputs, the outputs."""
    cols, units = time_response_columns(response)
    return write_csv(path, cols, units)


def time_response_csv(response) -> str:
    """:func:`render_csv` of a one-design time response: ``t``, the inputs, the outputs."""
    cols, units = time_response_columns(response)
    return render_csv(cols, units)
