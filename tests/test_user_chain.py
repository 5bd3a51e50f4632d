"""A user's n-mass chain (examples/chain.py) through every command, at n = 12 and n = 20.

Each command runs as its own process, as a user runs it, with the kernel's limits on CPU time
and address space as a backstop (so a runaway build is stopped, not swapped).  It must finish:
exit 0, or exit 2 with one sentence when an estimate refuses the work.  Its peak resident
memory stays under the issue's 1 GB.  The numbers are checked against M, C, K built here by
hand from the chain's documented values, with numpy and scipy only.
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg
import scipy.signal

from tests.conftest import ROOT

pytestmark = pytest.mark.slow

EXAMPLE = ROOT / "examples" / "chain.py"
SIZE_LINE = "N = int(SIZE)"
CPU_BACKSTOP_S = 600  # RLIMIT_CPU: the kernel stops a child beyond it (counts CPU, not the clock)
MEMORY_BACKSTOP = 2 * 2**30  # RLIMIT_AS, bytes: a runaway stops at a MemoryError, not in swap
PEAK_RSS_GOAL_MB = 1024


def _limits() -> None:
    resource.setrlimit(resource.RLIMIT_CPU, (CPU_BACKSTOP_S, CPU_BACKSTOP_S))
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_BACKSTOP, MEMORY_BACKSTOP))


def symveh(*args: str, cwd: Path = ROOT, env: dict | None = None) -> tuple[int, str, str, float]:
    """Run ``python -m symveh ARGS`` in a limited child: (exit status, stdout, stderr, peak RSS in MB)."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        child = subprocess.Popen([sys.executable, "-m", "symveh", *map(str, args)], cwd=cwd, stdout=out,
                                 stderr=err, preexec_fn=_limits, env={**os.environ, "COLUMNS": "100", **(env or {})})
        _, raw, usage = os.wait4(child.pid, 0)  # this child's own usage, not all children's
        child.returncode = os.waitstatus_to_exitcode(raw)
        out.seek(0), err.seek(0)
        return child.returncode, out.read().decode(), err.read().decode(), usage.ru_maxrss / 1024


def symveh_env(env: dict, *args: str) -> tuple[int, str, str]:
    """``symveh ARGS`` with ``env`` added to the environment: (exit status, stdout, stderr)."""
    return symveh(*args, env=env)[:3]


def assert_bounded(result, allow_refusal: bool = True) -> None:
    """Exit 0, or (when allowed) exit 2 with one sentence on stderr; under the memory goal."""
    status, _, err, rss = result
    assert status == 0 or (allow_refusal and status == 2), f"exit {status}: {err[-2000:]}"
    if status == 2:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in err, err
    assert rss < PEAK_RSS_GOAL_MB, f"peak RSS {rss:.0f} MB"


class Chain:
    """The chain of ``n`` masses as a user's loose file and as a project's model, with M, C, K by hand."""

    def __init__(self, n: int, folder: Path):
        self.n = n
        source = EXAMPLE.read_text()
        assert SIZE_LINE in source
        source = source.replace(SIZE_LINE, f"N = {n}")
        (folder / "user").mkdir()
        (folder / "project" / "models").mkdir(parents=True)
        self.file = folder / "user" / f"chain_{n}.py"
        self.file.write_text(source)
        (folder / "project" / "models" / f"chain_{n}.py").write_text(source)
        self.project = folder / "project"
        self.model: tuple[str, ...] = (str(self.file),)  # what a command names the model by
        self.folder = folder
        # The documented values: m_i = 10 + 0.5 i, k_i = 20000 + 1000 i, c_i = 400 + 20 i (no c_1).
        i = np.arange(1, n + 1)
        self.m, self.k = 10.0 + 0.5 * i, 20000.0 + 1000.0 * i
        self.c = np.where(i == 1, 0.0, 400.0 + 20.0 * i)
        self.M = np.diag(self.m)
        self.K, self.C = self._tridiagonal(self.k), self._tridiagonal(self.c)
        self.B_base = np.zeros(n)
        self.B_base[0] = self.k[0]  # the base y pushes mass 1 through k_1 only

    def _tridiagonal(self, link: np.ndarray) -> np.ndarray:
        """Link i joins mass i - 1 (the base for i = 1) and mass i."""
        out = np.diag(link + np.append(link[1:], 0.0))
        off = -link[1:]
        return out + np.diag(off, 1) + np.diag(off, -1)

    def defaults(self) -> dict[str, float]:
        names = {f"m{i + 1}": v for i, v in enumerate(self.m)} | {f"k{i + 1}": v for i, v in enumerate(self.k)}
        return names | {f"c{i + 1}": v for i, v in enumerate(self.c) if i > 0}

    def response(self, w: np.ndarray) -> np.ndarray:
        """x_last / y at ``w`` (rad/s): x = (-w^2 M + j w C + K)^-1 B y, by numpy's solve."""
        return np.array([np.linalg.solve(-wk**2 * self.M + 1j * wk * self.C + self.K, self.B_base)[-1] for wk in w])

    def state_space(self):
        """A, B (base input), C (x_last) of x = [q, q'], numpy only."""
        n, Mi = self.n, np.linalg.inv(self.M)
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ self.K, -Mi @ self.C]])
        B = np.concatenate([np.zeros(n), Mi @ self.B_base])[:, None]
        C = np.zeros((1, 2 * n))
        C[0, n - 1] = 1.0
        return A, B, C, np.zeros((1, 1))


#: How each size is run: the 12-mass chain as a loose file (its code built in memory by every command), the
#: 20-mass one as a project's model after ``generate --root`` (the code read from generated/).
AS_PROJECT = {12: False, 20: True}


@pytest.fixture(scope="module", params=[12, 20], ids=lambda n: f"n{n}")
def chain(request, tmp_path_factory):
    chain = Chain(request.param, tmp_path_factory.mktemp(f"chain_{request.param}"))
    if AS_PROJECT[chain.n]:
        assert_bounded(symveh("generate", f"chain_{chain.n}", "--root", chain.project), allow_refusal=False)
        chain.model = (f"chain_{chain.n}", "--root", str(chain.project))
    return chain


def test_show(chain):
    result = symveh("show", *chain.model)
    assert_bounded(result, allow_refusal=False)
    assert f"chain_{chain.n}" in result[1] and "x_last" in result[1]


def test_modes_against_numpy(chain):
    result = symveh("modes", *chain.model, "--json")
    assert_bounded(result, allow_refusal=False)
    data = json.loads(result[1])
    wn = np.sqrt(np.sort(scipy.linalg.eigh(chain.K, chain.M, eigvals_only=True)))
    np.testing.assert_allclose(data["undamped_wn_rad_s"], wn, rtol=1e-9)
    poles = np.linalg.eigvals(chain.state_space()[0])
    got = np.array([complex(re, im) for re, im in data["poles"]])
    assert len(got) == 2 * chain.n
    np.testing.assert_allclose(np.sort_complex(got), np.sort_complex(poles), rtol=1e-8)


def test_bode_against_a_direct_solve(chain):
    result = symveh("bode", *chain.model, "--input", "y", "--output", "x_last", "--f-min", "0.2", "--f-max", "40",
                    "--points", "60", "--json")
    assert_bounded(result, allow_refusal=False)
    data = json.loads(result[1])
    assert data["parameters"] == pytest.approx(chain.defaults(), rel=1e-15)
    w = np.array(data["w_rad_s"])
    got = np.array(data["magnitude"]) * np.exp(1j * np.radians(data["phase_deg"]))
    # x = (-w^2 M + j w C + K)^-1 B y; the output is the last mass.
    want = chain.response(w)
    # The far tail (gains of 1e-13, 200 dB below the peak) holds only to rounding of the largest gain on
    # the state-space route (one eigendecomposition) and to 1e-5 on the coefficient route (a ratio of
    # degree-2n polynomials in floats).
    np.testing.assert_allclose(got, want, rtol=1e-5, atol=1e-12 * np.abs(want).max())
    # The first resonance: the largest gain of a fine grid around it, from the same direct solve.
    peak = data["resonances"][0]
    fine = np.linspace(0.9, 1.1, 2001) * peak["w"]
    gains = np.abs(chain.response(fine))
    assert peak["gain"] == pytest.approx(gains.max(), rel=1e-6)
    assert peak["w"] == pytest.approx(fine[gains.argmax()], rel=2e-4)


def test_simulate_against_scipy(chain):
    result = symveh("simulate", *chain.model, "--road", "step:0.01", "--t-end", "2", "--dt", "1ms", "--output",
                    "x_last", "--json")
    assert_bounded(result, allow_refusal=False)
    got = json.loads(result[1])["outputs"]["x_last"]
    t = np.arange(0, 2001) * 1e-3
    _, y, _ = scipy.signal.lsim(chain.state_space(), np.full(t.size, 0.01), t)
    assert got["max"] == pytest.approx(y.max(), rel=1e-6)
    assert got["final"] == pytest.approx(y[-1], rel=1e-6, abs=1e-9)


def test_check(chain):
    result = symveh("check", *chain.model, "--json")
    assert_bounded(result, allow_refusal=False)
    checks = json.loads(result[1])
    assert checks and all(c["passed"] for c in checks), checks


def test_generate_into_a_project(chain):
    name = f"chain_{chain.n}"
    assert_bounded(symveh("generate", name, "--root", chain.project), allow_refusal=False)
    written = chain.project / "generated" / f"{name}.py"
    assert written.is_file() and "def state_space" in written.read_text()
    assert_bounded(symveh("generate", name, "--check", "--root", chain.project), allow_refusal=False)


def _steps_value(part: dict, values: dict) -> complex:
    """The value of a compact or nested form's ``steps`` and ``result`` at ``values`` (sympy, no symveh)."""
    import sympy as sp

    known = dict(values)
    for name, text in part["steps"]:
        known[sp.Symbol(name)] = complex(sp.sympify(text).xreplace(known))
    return complex(sp.sympify(part["result"]).xreplace(known))


def test_tf_numbers_and_short_form(chain):
    result = symveh("tf", *chain.model, "--input", "y", "--output", "x_last", "--json")
    assert_bounded(result)
    if result[0] == 2:
        return
    data = json.loads(result[1])
    w = np.array([1.0, 7.0, 30.0, 120.0])
    want = chain.response(w)
    got = np.polyval(data["num"], 1j * w) / np.polyval(data["den"], 1j * w)
    np.testing.assert_allclose(got, want, rtol=1e-8)
    form = data["form"]
    assert form in ("expanded", "nested", "compact")
    if form != "expanded":  # the short form, its steps evaluated by sympy, is the same function
        import sympy as sp

        part = data[form]
        values = {sp.Symbol(name): sp.Float(v) for name, v in data["parameters"].items()}
        for wk, ref in zip(w[:2], want[:2]):
            at = values | {sp.Symbol("s"): sp.I * sp.Float(wk)}
            ratio = _steps_value(part["numerator"], at) / _steps_value(part["denominator"], at)
            assert ratio == pytest.approx(ref, rel=1e-8)


def test_report(chain):
    target = chain.folder / "report.md"
    result = symveh("report", *chain.model, "--format", "markdown", "--output", target)
    assert_bounded(result)
    assert target.is_file() == (result[0] == 0)
    if result[0] == 0:
        assert f"chain_{chain.n}" in target.read_text()


def test_verify(chain):
    n = chain.n
    written = f"m{n} x{n}'' = k{n} (x{n - 1} - x{n}) + c{n} (x{n - 1}' - x{n}') + F"
    result = symveh("verify", *chain.model, f"eom:x{n}", written)
    assert_bounded(result, allow_refusal=False)
    assert "EQUAL" in result[1]
    wrong = symveh("verify", *chain.model, "K[0,0]", "k1")  # k1 + k2 by hand: the check can fail
    assert wrong[0] == 1 and "EQUAL" not in wrong[1].replace("NOT EQUAL", ""), wrong


def test_export(chain):
    folder = chain.folder / "octave"
    result = symveh("export", *chain.model, "--lang", "octave", "--output", folder)
    assert_bounded(result, allow_refusal=False)
    assert any(folder.iterdir())


@pytest.mark.parametrize("size", ["1", "twelve"])
def test_a_bad_size_is_one_sentence(size):
    status, out, err = symveh_env({"SYMVEH_CHAIN_N": size}, "show", EXAMPLE)
    assert status == 2 and not out and len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert f"SYMVEH_CHAIN_N={size!r}" in err and "SYMVEH_CHAIN_N=12" in err


def test_the_size_comes_from_the_environment():
    status, out, err = symveh_env({"SYMVEH_CHAIN_N": "3"}, "show", EXAMPLE, "--json")
    assert status == 0, err
    data = json.loads(out)
    assert data["model"] == "chain_3" and len(data["coordinates"]) == 3


def test_resonances_of_a_long_chain_from_its_coefficients(tmp_path):
    """A 40-mass chain's x_last/y as num/den, built here with numpy: |H|^2 in w^2 overflows unscaled."""
    from symveh.analysis.frequency import resonances

    chain = Chain(40, tmp_path)
    # det(M s^2 + C s + K) = prod(m) prod(s - pole); the numerator is k_1 prod_{i>=2}(c_i s + k_i).
    den = np.prod(chain.m) * np.real(np.poly(np.linalg.eigvals(chain.state_space()[0])))
    num = np.array([chain.k[0]])
    for c, k in zip(chain.c[1:], chain.k[1:]):
        num = np.polymul(num, [c, k])
    with np.errstate(over="ignore"):
        assert not np.all(np.isfinite(np.polymul(den, den)))  # the overflow the scaling avoids
    peaks = resonances(num, den)
    assert peaks
    fine = np.linspace(0.9, 1.1, 4001) * peaks[0].w
    gains = np.abs(chain.response(fine))
    assert peaks[0].gain == pytest.approx(gains.max(), rel=1e-6)
    assert peaks[0].w == pytest.approx(fine[gains.argmax()], rel=1e-4)
