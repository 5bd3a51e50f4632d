"""Road and excitation signals: step, ramp, half-sine bump, sine, ISO 8608 random road.

An excitation is a function of time with an analytic rate, the times where it
or its rate is discontinuous (so integrators never step across them), and the
time scale of its shortest feature (so integrators bound their step by it).
The same shapes drive force and steer inputs: the amplitude is in the driven
input's unit.

:func:`apply_excitation` maps one excitation onto a model's inputs, with the
wheelbase delay ``l / V`` (``l = a + b``) from the front to the rear road input
of a half or full car, the left/right delay of an oblique crossing, and for a
random road with ``right_seed`` a right track on a profile of its own.
:func:`parse_road` reads the command line's ``--road`` text.  Measured
profiles (``file:`` roads, or arrays) are in :mod:`symveh.analysis.road_table`;
a random road sampled on an even grid is summed through FFTs
(:meth:`RandomRoad._on_grid`).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from symveh.analysis.contacts import lateral_spread, right_track_inputs, road_delays
from symveh.analysis.excitation import Excitation, as_time_array
from symveh.analysis.road_psd import class_gd0, iso8608_psd
from symveh.analysis.road_table import read_road_csv
from symveh.errors import SymvehError
from symveh.model import Model
from symveh.units import to_si

#: ISO 8608's usual band of spatial frequencies for a profile [cycles/m].
N_MIN, N_MAX = 0.011, 2.83


@dataclass(frozen=True)
class Step(Excitation):
    """A step of ``height`` at ``start``."""

    height: float = 0.1

    def value(self, t) -> np.ndarray:  # noqa: D102
        return np.where(as_time_array(t) >= self.start, self.height, 0.0)

    def rate(self, t) -> np.ndarray:  # noqa: D102
        return np.zeros_like(as_time_array(t))

    def jumps(self):  # noqa: D102
        return [(self.start, self.height)]

    def active(self):  # noqa: D102
        return self.start, self.start

    @property
    def final_value(self):  # noqa: D102
        return self.height

    def describe(self):  # noqa: D102
        return f"step of {self.height:g} at t = {self.start:g} s"


@dataclass(frozen=True)
class Ramp(Excitation):
    """A road rising at ``rate`` from ``start``; it levels off at ``height`` when one is given."""

    slope: float = 0.1
    height: float | None = None

    @property
    def _end(self) -> float:
        return np.inf if self.height is None else self.start + self.height / self.slope

    def value(self, t) -> np.ndarray:  # noqa: D102
        t = as_time_array(t)
        v = self.slope * np.clip(t - self.start, 0.0, None)
        return v if self.height is None else np.minimum(v, self.height) if self.slope > 0 else np.maximum(v, self.height)

    def rate(self, t) -> np.ndarray:  # noqa: D102
        t = as_time_array(t)
        return np.where((t >= self.start) & (t < self._end), self.slope, 0.0)

    def breakpoints(self):  # noqa: D102
        return [self.start] + ([self._end] if np.isfinite(self._end) else [])

    def active(self):  # noqa: D102
        return self.start, self._end

    @property
    def time_scale(self):  # noqa: D102
        return self._end - self.start

    @property
    def final_value(self):  # noqa: D102
        return self.height

    def describe(self):  # noqa: D102
        cap = "" if self.height is None else f" up to {self.height:g}"
        return f"ramp at {self.slope:g}/s from t = {self.start:g} s{cap}"


@dataclass(frozen=True)
class Bump(Excitation):
    """A half-sine bump of ``height`` and ``length`` [m] crossed at ``speed`` [m/s]."""

    height: float = 0.05
    length: float = 0.5

    def __post_init__(self):
        self._to_si()
        if self.speed is None or self.speed <= 0 or self.length <= 0:
            raise SymvehError("a bump needs a positive length and speed; write e.g. bump:height=0.05,length=0.5,speed=10.")

    @property
    def duration(self) -> float:
        """Time the wheel spends on the bump, ``length / speed`` [s]."""
        return self.length / self.speed

    def value(self, t) -> np.ndarray:  # noqa: D102
        tau = as_time_array(t) - self.start
        on = (tau >= 0) & (tau <= self.duration)
        return np.where(on, self.height * np.sin(np.pi * np.clip(tau, 0, self.duration) / self.duration), 0.0)

    def rate(self, t) -> np.ndarray:  # noqa: D102
        tau = as_time_array(t) - self.start
        on = (tau >= 0) & (tau < self.duration)
        w = np.pi / self.duration
        return np.where(on, self.height * w * np.cos(w * np.clip(tau, 0, self.duration)), 0.0)

    def breakpoints(self):  # noqa: D102
        return [self.start, self.start + self.duration]

    def active(self):  # noqa: D102
        return self.start, self.start + self.duration

    @property
    def time_scale(self):  # noqa: D102
        return self.duration

    @property
    def final_value(self):  # noqa: D102
        return 0.0

    def describe(self):  # noqa: D102
        return (f"half-sine bump {self.height:g} high, {self.length:g} m long at {self.speed:g} m/s "
                f"({1e3 * self.duration:.4g} ms from t = {self.start:g} s)")


@dataclass(frozen=True)
class Sine(Excitation):
    """A sinusoidal road of ``amplitude`` and ``wavelength`` [m] at ``speed``: ``f = V / wavelength``."""

    amplitude: float = 0.01
    wavelength: float = 5.0

    def __post_init__(self):
        self._to_si()
        if self.speed is None or self.speed <= 0 or self.wavelength <= 0:
            raise SymvehError("a sine road needs a positive wavelength and speed; write e.g. "
                              "sine:amplitude=0.01,wavelength=5,speed=20.")

    @property
    def frequency_hz(self) -> float:
        """Excitation frequency ``V / wavelength`` [Hz]."""
        return self.speed / self.wavelength

    def value(self, t) -> np.ndarray:  # noqa: D102
        tau = as_time_array(t) - self.start
        return np.where(tau >= 0, self.amplitude * np.sin(2 * np.pi * self.frequency_hz * tau), 0.0)

    def rate(self, t) -> np.ndarray:  # noqa: D102
        tau = as_time_array(t) - self.start
        w = 2 * np.pi * self.frequency_hz
        return np.where(tau >= 0, self.amplitude * w * np.cos(w * tau), 0.0)

    @property
    def time_scale(self):  # noqa: D102
        return 1.0 / self.frequency_hz

    def describe(self):  # noqa: D102
        return f"sine road {self.amplitude:g} amplitude, {self.wavelength:g} m wavelength at {self.speed:g} m/s ({self.frequency_hz:.4g} Hz)"


@dataclass(frozen=True)
class RandomRoad(Excitation):
    """An ISO 8608 random road, reproducible from a seed (harmonic superposition).

    The profile is ``z(x) = sum_i A_i cos(2 pi n_i x + phi_i)`` with ``n_i``
    the midpoints of equal bands of width ``dn`` (about ``1 / profile_length``)
    covering ``[n_min, n_max]``, ``A_i = sqrt(2 Gd(n_i) dn)`` and phases
    uniform in ``[0, 2 pi)`` from ``numpy.random.default_rng(seed)``; its
    variance is exactly ``sum_i Gd(n_i) dn``, the midpoint rule for the PSD's
    integral over the band.  A wheel at
    ``speed`` sees ``z(V (t - start))``.

    With ``right_seed`` a four-corner model's right track runs on a second,
    independent realization of the same class (:meth:`right_track`); without
    it both tracks share one profile.  Real tracks are partly coherent (fully
    at long wavelengths), so the two bound the roll excitation from above and
    below.
    """

    def right_track(self) -> RandomRoad | None:
        """The right track's road: the same class and band from ``right_seed``, or None (shared profile)."""
        if self.right_seed is None:
            return None
        return dataclasses.replace(self, seed=self.right_seed, right_seed=None)

    road_class: str = "C"
    seed: int = 0
    n_min: float = N_MIN
    n_max: float = N_MAX
    profile_length: float = 1000.0
    right_seed: int | None = None
    _components: tuple = field(default=(), init=False, repr=False, compare=False)

    def __post_init__(self):
        self._to_si()
        class_gd0(self.road_class)  # validates the class
        if self.speed is None or self.speed <= 0:
            raise SymvehError("a random road needs a positive speed; write e.g. iso:C,speed=20,seed=1.")
        if not 0 < self.n_min < self.n_max:
            raise SymvehError(f"random road band {self.n_min:g} to {self.n_max:g} cycles/m is empty; give 0 < n_min < n_max.")
        if not (np.isfinite(self.profile_length) and self.profile_length > 0):
            raise SymvehError(f"random road profile_length {self.profile_length!r} m is not positive; give e.g. 1000.")
        wanted = (self.n_max - self.n_min) * self.profile_length
        if not wanted <= MAX_COMPONENTS:
            # Every sample sums every component: the work grows with both.
            raise SymvehError(f"a random road of {wanted:.3g} sine components (band x profile_length) is over the "
                              f"limit of {MAX_COMPONENTS:,}; give a shorter profile_length or a narrower band.")
        count = max(1, int(round(wanted)))
        dn = (self.n_max - self.n_min) / count
        n = self.n_min + (np.arange(count) + 0.5) * dn
        amp = np.sqrt(2 * iso8608_psd(n, self.road_class) * dn)
        phase = np.random.default_rng(self.seed).uniform(0, 2 * np.pi, n.size)
        object.__setattr__(self, "_components", (n, amp, phase))

    @property
    def spatial_frequencies(self) -> np.ndarray:
        """The profile's spatial frequencies ``n_i`` [cycles/m]."""
        return self._components[0]

    @property
    def band_hz(self) -> tuple[float, float]:
        """The band the wheel sees in time, ``(V n_min, V n_max)`` [Hz]."""
        return self.speed * self.n_min, self.speed * self.n_max

    @property
    def variance(self) -> float:
        """Exact variance of the profile, ``sum_i A_i^2 / 2`` [m^2]."""
        return float(np.sum(self._components[1] ** 2) / 2)

    def _sum(self, t, derivative: bool) -> np.ndarray:
        t = as_time_array(t)
        x = self.speed * (t.ravel() - self.start)
        out = self._on_grid(x, derivative) if x.size >= _FFT_MIN_SAMPLES else None
        if out is None:
            out = self._direct(x, derivative)
        return np.where(t.ravel() >= self.start, out, 0.0).reshape(t.shape)

    def _direct(self, x: np.ndarray, derivative: bool) -> np.ndarray:
        """The cosine sum at each position, every component at every sample (any positions)."""
        n, amp, phase = self._components
        k = 2 * np.pi * n
        out = np.empty(x.size)
        chunk = max(1, 2_000_000 // max(n.size, 1))
        for i in range(0, x.size, chunk):
            arg = np.multiply.outer(x[i:i + chunk], k) + phase
            out[i:i + chunk] = (-(np.sin(arg) @ (amp * k * self.speed)) if derivative else np.cos(arg) @ amp)
        return out

    def _on_grid(self, x: np.ndarray, derivative: bool) -> np.ndarray | None:
        """The same sum on evenly spaced positions through FFTs (Bluestein), or None off such a grid.

        On ``x_j = x_0 + j h`` and ``n_i = n_0 + i dn`` the sum is
        ``Re e^(2 pi i n_0 h j) sum_i c_i w^(i j)`` with
        ``c_i = A_i e^(i (phi_i + 2 pi n_i x_0))`` and ``w = e^(2 pi i dn h)``:
        a chirp z-transform on the unit circle, three FFTs of about
        ``N + M`` points instead of the direct sum's ``N M`` cosines.  Written
        here rather than calling ``scipy.signal.czt``, whose chirp
        ``w^(k^2 / 2)`` loses about 1e-8 of the phase at 20,000 samples; the
        chirp's phase is reduced modulo one cycle before ``exp``, which keeps
        the profile equal to the direct sum to rounding.  Measured in
        ``benchmarks/bench_iso_road.py``.
        """
        import scipy.fft

        h = (x[-1] - x[0]) / (x.size - 1)
        if not h > 0 or np.max(np.abs(x - (x[0] + h * np.arange(x.size)))) > 1e-9 * h:
            return None
        n, amp, phase = self._components
        dn = n[1] - n[0] if n.size > 1 else 0.0
        c = amp * np.exp(1j * (phase + 2 * np.pi * np.mod(n * x[0], 1.0)))
        if derivative:
            c = c * (1j * 2 * np.pi * n * self.speed)
        count, samples = n.size, x.size
        theta = dn * h  # cycles per unit of i j

        def chirp(k: np.ndarray) -> np.ndarray:
            return np.exp(1j * np.pi * _cycles(theta, k.astype(float) ** 2, 2.0))  # w^(k^2 / 2)

        size = scipy.fft.next_fast_len(count + samples - 1)
        kernel = np.zeros(size, dtype=complex)
        kernel[:samples] = np.conj(chirp(np.arange(samples)))
        kernel[size - count + 1:] = np.conj(chirp(np.arange(count - 1, 0, -1)))
        spectrum = scipy.fft.fft(c * chirp(np.arange(count)), size) * scipy.fft.fft(kernel)
        j = np.arange(samples)
        total = scipy.fft.ifft(spectrum)[:samples] * chirp(j)
        return np.real(total * np.exp(2j * np.pi * _cycles(n[0] * h, j.astype(float), 1.0)))

    def value(self, t) -> np.ndarray:  # noqa: D102
        return self._sum(t, False)

    def rate(self, t) -> np.ndarray:  # noqa: D102
        return self._sum(t, True)

    @property
    def time_scale(self):  # noqa: D102
        return 1.0 / (self.speed * self.n_max)

    def describe(self):  # noqa: D102
        right = "" if self.right_seed is None else f", right track seed {self.right_seed}"
        return (f"ISO 8608 class {self.road_class.upper()} random road at {self.speed:g} m/s, seed {self.seed}"
                f"{right} ({self.n_min:g} to {self.n_max:g} cycles/m)")


def _cycles(rate: float, k: np.ndarray, period: float) -> np.ndarray:
    """``rate * k`` modulo ``period``, exact for whole ``k`` below 2**29: a phase kept to rounding at any ``k``.

    ``rate`` is split into a 24-bit head, whose products with such ``k`` are
    exact in float64, and a small tail; the head's product is reduced first.
    """
    head = float(np.float32(rate))
    return np.mod(np.mod(head * k, period) + (rate - head) * k, period)


# --------------------------------------------------------------------------- applying to a model


@dataclass(frozen=True)
class InputSignals:
    """One excitation applied to some of a model's inputs, each with its own delay.

    Attributes
    ----------
    input_names : tuple of str
        All the model's inputs, in order.
    excitation : Excitation
    delays : dict
        Driven input name -> delay [s]; inputs not listed stay zero.
    sources : dict
        Driven input name -> the excitation it follows instead of ``excitation``
        (the right track of a random road with its own seed).
    """

    input_names: tuple[str, ...]
    excitation: Excitation
    delays: dict[str, float]
    sources: dict[str, Excitation] = field(default_factory=dict)

    def source(self, name: str) -> Excitation:
        """The excitation input ``name`` follows."""
        return self.sources.get(name, self.excitation)

    def _each(self, t, method: str) -> np.ndarray:
        t = as_time_array(t)
        u = np.zeros(t.shape + (len(self.input_names),))
        if t.ndim == 0:
            # One time (what an ODE solver asks thousands of times): each excitation once, at the times its
            # inputs see, instead of once per input; the full car's four road inputs cost a quarter.
            for source, columns, delays in self._by_source():
                u[columns] = getattr(source, method)(t - delays)
            return u
        for name, delay in self.delays.items():
            u[..., self.input_names.index(name)] = getattr(self.source(name), method)(t - delay)
        return u

    def _by_source(self) -> list[tuple[Excitation, np.ndarray, np.ndarray]]:
        """``(excitation, input columns, their delays)`` for each distinct excitation, built once."""
        groups = self.__dict__.get("_groups")
        if groups is None:
            members: dict[int, tuple[Excitation, list, list]] = {}
            for name, delay in self.delays.items():
                source = self.source(name)
                entry = members.setdefault(id(source), (source, [], []))
                entry[1].append(self.input_names.index(name))
                entry[2].append(delay)
            groups = [(src, np.array(cols), np.array(ds, dtype=float)) for src, cols, ds in members.values()]
            object.__setattr__(self, "_groups", groups)  # frozen: a cache, not part of the value
        return groups

    def value(self, t) -> np.ndarray:
        """Inputs at times ``t``, shape ``t.shape + (inputs,)``."""
        return self._each(t, "value")

    def rate(self, t) -> np.ndarray:
        """Input rates at times ``t``, shape ``t.shape + (inputs,)``."""
        return self._each(t, "rate")

    def breakpoints(self) -> list[float]:
        """Every time where an input or its rate is discontinuous, sorted."""
        return sorted({b + d for n, d in self.delays.items() for b in self.source(n).breakpoints()})

    def jumps(self) -> list[tuple[float, np.ndarray]]:
        """``(time, jump of the input vector)`` of every step, sorted by time."""
        out: dict[float, np.ndarray] = {}
        for name, delay in self.delays.items():
            for when, size in self.source(name).jumps():
                vec = out.setdefault(when + delay, np.zeros(len(self.input_names)))
                vec[self.input_names.index(name)] += size
        return sorted(out.items())

    @property
    def time_scale(self) -> float:
        """The excitation's shortest feature [s]."""
        return self.excitation.time_scale

    def varies(self, lo: float, hi: float) -> bool:
        """Whether any driven input varies somewhere inside ``(lo, hi)``."""
        spans = [(self.source(n).active(), d) for n, d in self.delays.items()]
        return any(a + d < hi and b + d > lo for (a, b), d in spans)

    def describe(self) -> str:
        """One line: the excitation and where it goes."""
        where = ", ".join(f"{n}" + (f" (delay {d * 1e3:.4g} ms)" if d else "")
                          + (f" ({self.sources[n].track_label()})" if n in self.sources else "")
                          for n, d in self.delays.items())
        return f"{self.excitation.describe()} on {where}"


def road_inputs(model: Model) -> list[str]:
    """The model's road inputs: those of its declared road contacts, in declaration order."""
    return list(model.roles.road_inputs)


def target_inputs(model: Model, input: str | None = None) -> list[str]:
    """The inputs an excitation drives: ``input`` alone, else the model's road contacts (else its only input)."""
    if input is not None:
        model.input_index(input)
        return [input]
    roads = road_inputs(model)
    if not roads and len(model.inputs) == 1:
        return [model.inputs[0].name]
    if not roads:
        names = ", ".join(u.name for u in model.inputs)
        raise SymvehError(f"model {model.name!r} declares no road contact; choose the input to drive with --input "
                          f"({names}).")
    return roads


def apply_excitation(
    model: Model, excitation: Excitation, params: Mapping[str, float], input: str | None = None,
    angle: float = 0.0,
) -> InputSignals:
    """Apply ``excitation`` to ``model``'s inputs.

    With ``input`` the excitation drives that input alone, undelayed.  Without
    it, it drives every declared road contact, each delayed by its distance
    behind the first contact over the speed (a half car's rear axle ``l / V``
    after the front one; a full car's rear pair ``l / V`` after the front
    pair and, with an ``angle``, the right track ``track tan(angle) / V`` after
    the left: :func:`symveh.analysis.contacts.road_delays`).  A random road
    with a right track of its own drives the contacts declared on the right
    track with that profile.

    Parameters
    ----------
    model : Model
    excitation : Excitation
    params : mapping
        SI parameter values (for the contacts' positions).
    input : str, optional
        The one input to drive (a force, a steer angle, or one road input).
    angle : float, default 0
        Obliqueness of the road feature [rad] (models with contacts on both tracks).

    Returns
    -------
    InputSignals
    """
    names = tuple(u.name for u in model.inputs)
    targets = target_inputs(model, input)
    on_roads = input is None and bool(model.roles.contacts)
    right_inputs = right_track_inputs(model, targets) if on_roads else []
    own = excitation.inputs_of(model, targets, right_inputs)
    if own is not None:
        if angle:
            raise SymvehError(f"an oblique crossing (angle {angle:g} rad) delays one profile between the tracks; "
                              "a road that gives every input its own profile has no such delay; give angle 0.")
        return InputSignals(names, excitation, {target: 0.0 for target in targets}, own)
    right = excitation.right_track()
    if right is not None and not right_inputs:
        raise SymvehError(f"a right track of its own (right_seed) needs road contacts on the right track, like the "
                          f"four road inputs of a full car; model {model.name!r} is driven on {len(targets)} input(s) "
                          "with none on the right.")
    if angle and (not on_roads or lateral_spread(model, params, targets) == 0):
        raise SymvehError(f"an oblique crossing (angle {angle:g} rad) needs road contacts on both tracks, like the "
                          f"four road inputs of a full car; model {model.name!r} has none side by side.")
    if not on_roads or len(targets) == 1:
        return InputSignals(names, excitation, {target: 0.0 for target in targets})
    delays = road_delays(model, excitation.speed, params, angle, targets)
    sources = {name: right for name in right_inputs} if right is not None else {}
    return InputSignals(names, excitation, delays, sources)


# --------------------------------------------------------------------------- the --road text

_KINDS = {
    "step": ("height", {"height": "U", "start": "s", "speed": "m/s"}),
    "ramp": ("rate", {"rate": "U/s", "height": "U", "start": "s", "speed": "m/s"}),
    "bump": ("height", {"height": "U", "length": "m", "speed": "m/s", "start": "s"}),
    "sine": ("amplitude", {"amplitude": "U", "wavelength": "m", "speed": "m/s", "start": "s"}),
    "iso": ("class", {"class": "", "speed": "m/s", "seed": "", "start": "s", "n_min": "1/m", "n_max": "1/m",
                      "profile_length": "m", "right_seed": ""}),
}

#: Samples from which an evenly spaced evaluation of a random road goes through FFTs (below, the direct sum is as quick).
_FFT_MIN_SAMPLES = 64

#: Sine components a random road may have (each sample sums all of them).
MAX_COMPONENTS = 100_000

#: Road settings that only make sense above zero.
_POSITIVE = frozenset({"length", "wavelength", "speed", "profile_length", "n_min", "n_max"})

ROAD_SYNTAX = ("step:HEIGHT[,start=S][,speed=V] | ramp:RATE[,height=H][,start=S][,speed=V] | "
               "bump:height=H,length=L,speed=V[,start=S] | sine:amplitude=A,wavelength=L,speed=V[,start=S] | "
               "iso:CLASS,speed=V[,seed=N][,right_seed=N][,start=S][,n_min=N][,n_max=N] | "
               "file:PROFILE.csv[,speed=V][,start=S] (header x [m] or t [s], then one column per track)")


def _file_road(text: str, rest: str, unit: str) -> Excitation:
    """``file:PATH[,speed=V][,start=S]``: a measured profile (:func:`symveh.analysis.road_table.read_road_csv`)."""
    path, *options = rest.split(",")
    if not path.strip():
        raise SymvehError(f"road {text!r} names no file; write file:profile.csv[,speed=V].")
    settings: dict[str, str] = {}
    for item in options:
        name, sep, value = item.partition("=")
        name = name.strip()
        if not sep or name not in ("speed", "start"):
            raise SymvehError(f"road {text!r}: {item!r} is not speed=V or start=S; write file:profile.csv,speed=20.")
        if name in settings:
            raise SymvehError(f"road {text!r} gives {name} twice; give each setting once.")
        settings[name] = value.strip()
    speed = to_si(settings["speed"], "m/s", "speed") if "speed" in settings else None
    start = to_si(settings.get("start", "0"), "s", "start")
    if start < 0:
        raise SymvehError(f"road {text!r}: start {settings['start']!r} is negative; give start >= 0.")
    return read_road_csv(path.strip(), speed=speed, unit=unit, start=start)


def parse_road(text: str, unit: str = "m") -> Excitation:
    """An excitation from ``--road`` text; amplitudes are in ``unit`` (the driven input's).

    Parameters
    ----------
    text : str
        ``KIND:FIRST,NAME=VALUE,...``, e.g. ``step:0.1``, ``ramp:rate=0.1,height=0.05``,
        ``bump:height=5cm,length=0.5,speed=36km/h``, ``sine:amplitude=0.01,wavelength=5,speed=20``,
        ``iso:C,speed=20,seed=1``.  Values may carry units.
    unit : str
        SI unit of the driven input (``"m"`` for a road, ``"N"`` for a force).

    Returns
    -------
    Excitation

    Examples
    --------
    >>> parse_road("bump:height=5cm,length=0.5,speed=10").duration
    0.05
    """
    kind, _, rest = text.strip().partition(":")
    kind = kind.strip().lower()
    if kind == "file":
        return _file_road(text, rest, unit)
    if kind not in _KINDS:
        raise SymvehError(f"road {text!r} has an unknown kind {kind!r}; write one of {ROAD_SYNTAX}.")
    first, units = _KINDS[kind]
    values: dict[str, str] = {}
    for i, item in enumerate(p for p in rest.split(",") if p.strip()):
        name, sep, value = item.partition("=")
        if not sep:
            if i:
                raise SymvehError(f"road {text!r}: {item!r} needs a name; write NAME=VALUE after the first value.")
            name, value = first, item
        name = name.strip()
        if name not in units:
            raise SymvehError(f"road {text!r}: unknown setting {name!r} for {kind}; known: {', '.join(units)}.")
        if name in values:
            raise SymvehError(f"road {text!r} gives {name} twice; give each setting once.")
        values[name] = value.strip()

    def num(name: str, default: float | None = None, required: bool = False) -> float | None:
        if name not in values:
            if required:
                raise SymvehError(f"road {text!r} needs {name}=...; write e.g. {ROAD_SYNTAX.split(' | ')[list(_KINDS).index(kind)]}.")
            return default
        u = units[name].replace("U", unit) if unit else units[name]
        value = to_si(values[name], u, name)
        if not np.isfinite(value):
            raise SymvehError(f"road {text!r}: {name} {values[name]!r} is not a finite number; give a finite value.")
        if name in _POSITIVE and value <= 0:
            raise SymvehError(f"road {text!r}: {name} {values[name]!r} must be positive; give {name} > 0.")
        if name == "start" and value < 0:
            raise SymvehError(f"road {text!r}: start {values[name]!r} is negative; give start >= 0.")
        return value

    start = num("start", 0.0)
    speed = num("speed")
    if kind == "step":
        return Step(start=start, speed=speed, height=num("height", required=True))
    if kind == "ramp":
        slope = num("rate", required=True)
        if slope == 0:
            raise SymvehError("a ramp's rate is zero; give a nonzero rate=.")
        height = num("height")
        if height is not None and np.sign(height) != np.sign(slope):
            raise SymvehError("a ramp's height has the opposite sign to its rate; give them the same sign.")
        return Ramp(start=start, speed=speed, slope=slope, height=height)
    if kind == "bump":
        return Bump(start=start, speed=num("speed", required=True), height=num("height", required=True),
                    length=num("length", required=True))
    if kind == "sine":
        return Sine(start=start, speed=num("speed", required=True), amplitude=num("amplitude", required=True),
                    wavelength=num("wavelength", required=True))
    if "class" not in values:
        raise SymvehError(f"road {text!r} needs an ISO 8608 class; write e.g. iso:C,speed=20,seed=1.")
    seeds = {}
    for key in ("seed", "right_seed"):
        if key in values or key == "seed":
            seed_text = values.get(key, "0")
            if not seed_text.isdigit():
                raise SymvehError(f"road {text!r}: {key} {seed_text!r} is not a whole number; write {key}=1.")
            seeds[key] = int(seed_text)
    n_min, n_max = num("n_min", N_MIN), num("n_max", N_MAX)
    if n_min >= n_max:
        raise SymvehError(f"road {text!r}: n_min {n_min:g} is not below n_max {n_max:g} cycles/m; give n_min < n_max.")
    return RandomRoad(start=start, speed=num("speed", required=True), road_class=values["class"], seed=seeds["seed"],
                      n_min=n_min, n_max=n_max,
                      profile_length=num("profile_length", 1000.0), right_seed=seeds.get("right_seed"))
