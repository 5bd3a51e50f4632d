"""Measured and tabulated road profiles: samples from arrays or a CSV file, linear between them.

A profile is a table: one abscissa, either the distance along the road (which
needs the speed to become time) or the time, and one column per track.  The
wheel sees the samples joined by straight lines (the first-order hold the
linear simulation assumes, so a profile sampled at the simulation's own step
is followed exactly), zero before the first sample and the last value after
the last one.  A distance profile begins at the excitation's ``start``; a time
profile keeps its times (shifted by ``start``).

How the columns meet a model's road inputs (:meth:`TabulatedRoad.inputs_of`):

- one column drives every road contact, each delayed by its distance behind
  the first one over the speed, as the built-in roads do (a half car's rear
  axle ``(a + b) / V`` after the front);
- as many columns as road inputs drive one input each, undelayed: by name
  when the columns are named after the inputs (``z_fl, z_fr, ...``), else in
  the model's order;
- two columns on a model with contacts on both tracks (a full car) are the
  left and the right track, each delayed front to rear.

:func:`read_road_csv` reads such a table from a file with units in its
header (``x [m],z [m]`` or ``t [s],z_fl [mm],z_fr [mm],...``); ``--road
file:profile.csv[,speed=V][,start=S]`` on the command line goes through it.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from symveh.analysis.excitation import Excitation
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.units import split_header, to_si, unit_factor, value_to_base_si, value_to_si

#: Largest profile file read, in bytes (a million samples of four tracks is about 60 MB).
MAX_FILE_BYTES = 200_000_000


@dataclass(frozen=True, eq=False)  # identity: the samples are arrays
class TabulatedRoad(Excitation):
    """A road given by samples, linear between them (see the module's description).

    Build one with :meth:`from_arrays` or :func:`read_road_csv`.

    Attributes
    ----------
    times : numpy.ndarray, shape (n,)
        Sample times after ``start`` [s], strictly increasing.
    values : numpy.ndarray, shape (n, tracks)
        The profile of each track at those times, in the driven input's SI unit.
    track_names : tuple of str
        One name per column (input names when they match the model's).
    source : str
        Where the samples came from, for :meth:`describe`.
    """

    times: np.ndarray = field(default_factory=lambda: np.zeros(2))
    values: np.ndarray = field(default_factory=lambda: np.zeros((2, 1)))
    track_names: tuple[str, ...] = ("z",)
    source: str = "arrays"

    __eq__ = object.__eq__  # identity, as the dataclass says: the samples are arrays
    __hash__ = object.__hash__

    def __post_init__(self):
        object.__setattr__(self, "start", value_to_si(self.start, "s", "start"))
        if self.speed is not None:
            object.__setattr__(self, "speed", value_to_si(self.speed, "m/s", "speed"))
        if self.speed is not None and not (math.isfinite(self.speed) and self.speed > 0):
            raise SymvehError(f"road {self.source}: speed {self.speed:g} m/s is not positive; give speed > 0.")

    @classmethod
    def from_arrays(cls, values, t=None, x=None, speed=None, start=0.0, names: Sequence[str] | None = None,
                    source: str = "arrays") -> TabulatedRoad:
        """A profile from arrays: ``values`` against times ``t`` or distances ``x``.

        Parameters
        ----------
        values : array-like, shape (n,) or (n, tracks), or pint.Quantity
            The profile, SI (m for a road) unless a Quantity.
        t, x : array-like or pint.Quantity, optional
            Sample times [s] or distances [m]; give exactly one, strictly increasing.
        speed : float, str or pint.Quantity, optional
            Vehicle speed (``"60 mph"``); needed with ``x``, and for the delays
            between road contacts when one track drives several.
        start : float, str or pint.Quantity
            When the wheel reaches the profile [s] (a distance profile's first sample).
        names : sequence of str, optional
            Column names (default ``z`` for one track, ``z1, z2, ...`` for several).
        source : str
            Where the samples come from, for messages and :meth:`describe`.

        Raises
        ------
        SymvehError
            Unsorted, duplicated, missing or non-finite samples; neither or both
            of ``t`` and ``x``; a distance profile without a speed.
        """
        if (t is None) == (x is None):
            raise SymvehError(f"road {source}: give the sample times t or the distances x, one of them.")
        speed = None if speed is None else value_to_si(speed, "m/s", "speed")
        start = value_to_si(start, "s", "start")
        abscissa = np.atleast_1d(value_to_si(x if t is None else t, "s" if x is None else "m",
                                             "t" if x is None else "x")).astype(float)
        what = "distance x" if t is None else "time t"
        unit = "m" if t is None else "s"
        z = np.array(value_to_base_si(values, "z"), dtype=float)
        z = z[:, None] if z.ndim == 1 else z
        if z.ndim != 2 or abscissa.ndim != 1 or z.shape[0] != abscissa.size:
            raise SymvehError(f"road {source}: {z.shape[0] if z.ndim else 1} profile values against "
                              f"{abscissa.size} {what} samples; give one value per sample and track.")
        _check_samples(abscissa, z, what, unit, source, names)
        if t is None:
            if speed is None:
                raise SymvehError(f"road {source} is given against distance, which needs the speed; "
                                  "add speed=V (e.g. file:profile.csv,speed=20).")
            times = (abscissa - abscissa[0]) / speed
        else:
            times = abscissa
        names = tuple(names) if names is not None else (("z",) if z.shape[1] == 1
                                                       else tuple(f"z{i + 1}" for i in range(z.shape[1])))
        if len(names) != z.shape[1]:
            raise SymvehError(f"road {source}: {len(names)} names for {z.shape[1]} tracks; give one name per track.")
        times.setflags(write=False)
        z.setflags(write=False)
        return cls(start=start, speed=speed, times=times, values=z, track_names=names, source=source)

    @property
    def tracks(self) -> int:
        """Number of profile columns."""
        return self.values.shape[1]

    def track(self, index: int) -> TabulatedRoad:
        """One column as a profile of its own."""
        return TabulatedRoad(start=self.start, speed=self.speed, times=self.times,
                             values=self.values[:, index:index + 1], track_names=(self.track_names[index],),
                             source=self.source)

    def _at(self, t, column: int = 0) -> tuple[np.ndarray, np.ndarray]:
        tau = np.asarray(t, dtype=float) - self.start
        return tau, self.values[:, column]

    def value(self, t) -> np.ndarray:  # noqa: D102
        tau, z = self._at(t)
        return np.interp(tau, self.times, z, left=0.0, right=z[-1])

    def rate(self, t) -> np.ndarray:  # noqa: D102
        tau, z = self._at(t)
        slopes = np.append(np.diff(z) / np.diff(self.times), 0.0)
        i = np.searchsorted(self.times, tau, side="right") - 1
        return np.where((i >= 0) & (i < self.times.size - 1), slopes[np.clip(i, 0, None)], 0.0)

    def breakpoints(self):  # noqa: D102
        return [self.start + float(self.times[0]), self.start + float(self.times[-1])]

    def jumps(self):  # noqa: D102
        first = float(self.values[0, 0])
        return [(self.start + float(self.times[0]), first)] if first else []

    def active(self):  # noqa: D102
        return self.start + float(self.times[0]), self.start + float(self.times[-1])

    @property
    def time_scale(self):  # noqa: D102
        # A straight piece is no feature to resolve: an integrator may step over one sample interval.
        return 20.0 * float(np.min(np.diff(self.times)))

    @property
    def final_value(self):  # noqa: D102
        return float(self.values[-1, 0])

    def describe(self):  # noqa: D102
        speed = "" if self.speed is None else f" at {self.speed:g} m/s"
        tracks = f"track {self.track_names[0]}" if self.tracks == 1 else f"tracks {', '.join(self.track_names)}"
        return (f"road profile {self.source} ({self.times.size} samples, {tracks}, "
                f"{self.start + self.times[0]:g} to {self.start + self.times[-1]:g} s{speed})")

    def track_label(self) -> str:  # noqa: D102
        return f"column {self.track_names[0]}"

    def right_track(self) -> TabulatedRoad | None:
        """The second column as the right track of a two-column profile, else None."""
        return self.track(1) if self.tracks == 2 else None

    def inputs_of(self, model: Model, targets: Sequence[str], right: Sequence[str]) -> dict[str, Excitation] | None:
        """Which column drives which input, when each input gets a column of its own; None for the shared paths.

        Parameters
        ----------
        model : Model
        targets : sequence of str
            The inputs the road drives.
        right : sequence of str
            Those of them on the right track (empty for a model without one).

        Raises
        ------
        SymvehError
            When the columns fit none of the three ways of the module's description.
        """
        if self.tracks == 1:
            return None
        if self.tracks == len(targets):
            order = list(targets)
            if set(self.track_names) == set(targets):
                order = list(self.track_names)
            return {name: self.track(i) for i, name in enumerate(order)}
        if self.tracks == 2 and right:
            return None
        ways = sorted({1, len(targets)} | ({2} if right else set()))
        raise SymvehError(f"road {self.source} has {self.tracks} profile columns, but model {model.name!r} is driven "
                          f"on {len(targets)} road input(s) ({', '.join(targets)}); give "
                          f"{' or '.join(map(str, ways))} profile column(s).")


def _check_samples(abscissa: np.ndarray, z: np.ndarray, what: str, unit: str, source: str,
                   names: Sequence[str] | None) -> None:
    """Refuse too few, non-finite, duplicated or unsorted samples, naming the first bad row."""
    if abscissa.size < 2:
        raise SymvehError(f"road {source} has {abscissa.size} sample(s); give at least two.")
    bad = ~np.isfinite(abscissa)
    if bad.any():
        raise SymvehError(f"road {source}: {what} of sample {int(np.argmax(bad)) + 1} is not a finite number; "
                          "give a number in every row.")
    bad_z = ~np.isfinite(z)
    if bad_z.any():
        row, col = np.unravel_index(int(np.argmax(bad_z)), z.shape)
        column = names[col] if names is not None else f"column {col + 1}"
        raise SymvehError(f"road {source}: {column} of sample {row + 1} ({what} = {abscissa[row]:g} {unit}) is not a "
                          "finite number; give a number in every row.")
    step = np.diff(abscissa)
    if np.any(step == 0):
        i = int(np.argmax(step == 0))
        raise SymvehError(f"road {source}: samples {i + 1} and {i + 2} have the same {what} = {abscissa[i]:g} {unit}; "
                          "give each sample once.")
    if np.any(step < 0):
        i = int(np.argmax(step < 0))
        raise SymvehError(f"road {source} is not sorted: sample {i + 2} ({what} = {abscissa[i + 1]:g} {unit}) comes "
                          f"after {abscissa[i]:g} {unit}; sort the rows by {what.split()[-1]}.")


#: Names a header may give the abscissa without a unit.
_DISTANCE_NAMES = frozenset({"x", "distance", "s"})
_TIME_NAMES = frozenset({"t", "time"})


def read_road_csv(path: str | Path, speed=None, unit: str = "m", start=0.0) -> TabulatedRoad:
    """A :class:`TabulatedRoad` from a CSV file with units in its header.

    The first column is the distance (``x [m]``, ``distance [km]``) or the time
    (``t [s]``, ``time [ms]``), told apart by its unit (or, without one, by its
    name: ``x``/``distance`` or ``t``/``time``); every other column is one
    track (``z [m]``, ``z_fl [mm]``), its values converted to ``unit``.  A
    column without a unit is taken as SI.  Blank lines and lines starting
    with ``#`` are skipped.

    Parameters
    ----------
    path : str or Path
    speed : float, str or pint.Quantity, optional
        Needed for a distance column (and for the delays between road contacts).
    unit : str
        SI unit of the driven input (``"m"`` for a road).
    start : float, str or pint.Quantity

    Raises
    ------
    SymvehError
        A file that cannot be read; a header without a track column or with a
        unit of the wrong dimension; a row with a missing or non-numeric
        value; NaN, duplicated or unsorted samples; a distance column without
        a speed.
    """
    path = Path(path)
    source = str(path)
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise SymvehError(f"road file {path} is {size / 1e6:.0f} MB, over the limit of {MAX_FILE_BYTES / 1e6:.0f} MB; "
                              "give a shorter or coarser profile.")
        text = path.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise SymvehError(f"cannot read road file {path} ({exc.strerror}); give the path of a CSV file.") from None
    except UnicodeDecodeError:
        raise SymvehError(f"road file {path} is not UTF-8 text; give a CSV file.") from None
    rows = [(number, row) for number, row in enumerate(csv.reader(text.splitlines()), 1)
            if row and any(cell.strip() for cell in row) and not row[0].lstrip().startswith("#")]
    if not rows:
        raise SymvehError(f"road file {path} is empty; give a header (e.g. x [m],z [m]) and one row per sample.")
    (_, header), body = rows[0], rows[1:]
    if len(header) < 2:
        raise SymvehError(f"road file {path} has one column ({header[0].strip()!r}); give the distance or time and "
                          "at least one track, e.g. x [m],z [m].")
    names, units = zip(*(split_header(cell) for cell in header))
    first, first_unit = names[0], units[0]
    try:
        is_time = _is_time(first, first_unit)
    except SymvehError as exc:
        raise SymvehError(f"road file {path}: {exc}") from None
    scale = [unit_factor(first_unit, "s" if is_time else "m", first)]
    for name, u in zip(names[1:], units[1:]):
        try:
            scale.append(unit_factor(u, unit, name))
        except SymvehError:
            raise SymvehError(f"road file {path}: column {name} [{u}] is not in a unit of the driven input's {unit}; "
                              f"give e.g. {name} [{unit}].") from None
    data = np.empty((len(body), len(header)))
    for k, (number, row) in enumerate(body):
        if len(row) != len(header):
            raise SymvehError(f"road file {path}, line {number}: {len(row)} values for {len(header)} columns; "
                              "give a value in every column of every row.")
        for j, cell in enumerate(row):
            cell = cell.strip()
            if not cell:
                raise SymvehError(f"road file {path}, line {number}: {names[j]} is missing; "
                                  "give a value in every column of every row.")
            try:
                data[k, j] = float(cell)
            except ValueError:
                raise SymvehError(f"road file {path}, line {number}: {names[j]} {cell!r} is not a number; "
                                  "give plain numbers (the units go in the header).") from None
    data *= np.array(scale)
    abscissa = {"t": data[:, 0]} if is_time else {"x": data[:, 0]}
    return TabulatedRoad.from_arrays(data[:, 1:], speed=speed, start=start, names=names[1:], source=source,
                                     **abscissa)


def _is_time(name: str, unit: str) -> bool:
    """Whether the first column is time (else distance), from its unit or, without one, its name."""
    if unit:
        for target, answer in (("s", True), ("m", False)):
            try:
                to_si(f"1 {unit}", target, name)
                return answer
            except SymvehError:
                continue
        raise SymvehError(f"the first column {name} [{unit}] is neither a distance nor a time; "
                          "give e.g. x [m] or t [s].")
    if name.lower() in _TIME_NAMES:
        return True
    if name.lower() in _DISTANCE_NAMES:
        return False
    raise SymvehError(f"the first column {name!r} has no unit; write x [m] for a distance or t [s] for a time.")
