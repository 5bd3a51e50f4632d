"""Hostile input to ``symveh verify``: bounded parsing, a time and memory budget, honest numeric verdicts."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest
from busy import cpu_seconds_of, run_cpu_bounded
from conftest import ROOT

from symveh import SymvehError, load_model
from symveh.verify import NUMERIC_POINTS, verify
from symveh.verify.budget import BudgetExceeded, run_bounded

QC = load_model("quarter_car", ROOT)
SMD = load_model("smd", ROOT)

# Within every parser limit (degree 24, exponents 12) yet expanding to millions of terms.
HEAVY = "(k_s+k_t+m_s+m_u+c_s+c_t)^12 (k_s+k_t+m_s+m_u+c_s+2c_t)^12"


def _children() -> list[int]:
    """Process ids whose parent is this process (Linux /proc), sorted."""
    me, found = os.getpid(), []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == me:
                found.append(int(entry.name))
    return sorted(found)


@pytest.mark.parametrize(("target", "text", "match"), [
    ("K[0,1]", "9**9**9", "exponent must be a number"),
    ("K[0,1]", "2**2**30", "exponent must be a number"),
    ("K[0,1]", "k_s**k_s**k_s", "exponent must be a number"),
    ("K[0,1]", "k_s^(1/2)^2", "exponent must be a number"),
    ("K[0,1]", "E^(E^k_s)", "exponent must be a number"),
    ("tf:z_r->z_s", "(s+1)**3000", "exponent 3000 is too large; the limit on a sum, product or function is 12"),
    ("K[0,1]", "(k_s+m_s+c_s+k_t)**200", "exponent 200 is too large"),
    ("K[0,1]", "k_s^31", "limit on a single name or number is 30"),
    ("K[0,1]", "((k_s+c_s)^12)^12", "polynomial degree reaches 144"),
    ("K[0,1]", "1e999999999", "outside 1e-15 .. 1e15"),
    ("K[0,1]", "1e-16 k_s", "outside 1e-15 .. 1e15"),
    ("K[0,1]", "1" * 31, "31 significant digits"),
    ("K[0,1]", "exp(" * 200 + "k_s" + ")" * 200, "nest more than 30 deep"),
    ("K[0,1]", "(" * 31 + "k_s" + ")" * 31, "nest more than 30 deep"),
    ("K[0,1]", "-" * 1990 + "k_s", "more operations than can be checked"),
    ("K[0,1]", "+".join(["1"] * 999), "more operations than can be checked"),
    ("K[0,1]", "exp(exp(exp(100)))", "exp tower"),
    ("K[0,1]", "exp(2 + E^2)", "exp tower"),
    ("K[0,1]", "5!", "'!'"),
    ("K[0,1]", "factorial(5)", "unknown name 'factorial'"),
    ("K[0,1]", "sqrt(1,2)", r"sqrt\(\) takes exactly one argument, not 2"),
    ("K[0,1]", "exp(k_s, k_t)", r"exp\(\) takes exactly one argument"),
    ("eom:z_s", "0/0", "not a finite number anywhere"),
    ("K[0,1]", "k_s/0", "not a finite number anywhere"),
])
def test_oversized_expressions_are_refused_before_sympy_builds_them(target, text, match):
    with pytest.raises(SymvehError, match=match) as err:
        run_bounded(lambda: verify(QC, target, text), seconds=5)  # a regression fails here, it does not hang
    message = str(err.value)
    assert "\n" not in message and message.startswith("cannot read") and len(message) < 600


@pytest.mark.parametrize(("target", "text"), [
    ("K[0,0]", "(k_s + k_t)^12/(k_s + k_t)^11 - k_t"),  # exponent 12 on a sum: the limit itself
    ("K[0,0]", "k_s^30/k_s^29"),
    ("K[0,0]", "sqrt(k_s^2)"),
    ("K[0,0]", "k_s^(1/2) k_s^0.5"),
    ("K[0,0]", "1e14 k_s/100000000000000"),
    ("K[0,0]", "exp(log(k_s))"),
    ("K[0,0]", "((((((((((k_s))))))))))"),
])
def test_expressions_at_the_limits_are_read(target, text):
    assert verify(QC, target, text).status == "equal"


def test_the_degree_bound_is_the_sum_over_a_product():
    # (x^12)(y^12)(z^12)(w^12)(v^12) has degree 60: allowed; one more factor is not.
    text = "(k_s+1)^12 (k_t+1)^12 (m_s+1)^12 (m_u+1)^12 (c_s+1)^12"
    assert verify(QC, "K[0,0]", f"0 {text} + k_s").status == "equal"
    with pytest.raises(SymvehError, match="degree reaches 72"):
        verify(QC, "K[0,0]", f"0 {text} (c_t+1)^12 + k_s")


def test_a_check_beyond_its_time_budget_is_undecided_and_leaves_no_process():
    before = _children()  # busy loops of SYMVEH_BUSY_CORES=1, if any
    v = verify(QC, "K[0,1]", HEAVY, seconds=0.5)
    assert (v.status, v.exit_code, v.equal, v.proof) == ("undecided", 2, False, "none")
    assert "too complex to check within 0.5 CPU seconds" in v.reason
    assert v.describe().count("\n") == 0 and "UNDECIDED" in v.describe()
    data = v.to_json()
    assert data["status"] == "undecided" and data["yours"] is None and data["reason"] == v.reason
    assert data["derived"] == "-k_s"
    assert _children() == before


def test_a_check_beyond_its_memory_budget_is_undecided():
    # In a fresh interpreter: a worker forked from a process that other tests left with threads may
    # block on a lock one of them held, and would then run out of time instead (see symveh.verify.budget).
    code = ("from symveh import load_model; from symveh.verify import verify; "
            f"v = verify(load_model('quarter_car'), 'K[0,1]', {HEAVY!r}, seconds=30, memory=2**20); "
            "print(v.status); print(v.reason)")
    proc = run_cpu_bounded([sys.executable, "-c", code], 60, cwd=ROOT, capture_output=True, text=True)
    status, reason = proc.stdout.splitlines()[:2]
    assert status == "undecided" and "within 1 MB of memory" in reason


def test_the_worker_returns_results_and_errors_and_reports_exhaustion():
    before = _children()
    assert run_bounded(lambda: [1, 2, 3]) == [1, 2, 3]
    with pytest.raises(SymvehError, match="exactly this"):
        run_bounded(lambda: (_ for _ in ()).throw(SymvehError("exactly this")))
    with pytest.raises(BudgetExceeded) as err:
        run_bounded(lambda: len(bytearray(2**31)), memory=64 * 2**20)
    assert err.value.resource == "memory"
    with pytest.raises(KeyError):
        run_bounded(lambda: {}["x"])
    assert _children() == before


def test_overflow_at_every_point_is_undecided_not_equal():
    # exp(k_s) overflows a float at every physical k_s (about 2e4): nothing is compared.
    v = verify(QC, "K[0,1]", "exp(k_s)")
    assert (v.status, v.compared, v.exit_code) == ("undecided", 0, 2)
    assert "only 0 of" in v.reason and f"needs {NUMERIC_POINTS}" in v.reason


def test_a_factor_is_never_nan_or_infinite():
    v = verify(QC, "eom:z_s", "0 z_s + m_s z_s'' - k_s (z_u - z_s) - c_s (z_u' - z_s')")
    assert v.status == "equal"
    v = verify(SMD, "tf:F->x", "2/(m s^2 + c s + k)")
    assert v.status == "factor" and v.factor == 2 and v.factor.is_finite


def test_a_finite_point_count_is_reported_with_the_numeric_proof():
    v = verify(QC, "K[0,0]", "2 k_s (atan(k_s) + atan(1/k_s))/pi")
    assert v.proof == "numeric" and v.compared == NUMERIC_POINTS == v.to_json()["compared_points"]


@pytest.mark.parametrize("seed", [-1, 1.5, True, "3"])
def test_a_bad_seed_is_refused(seed):
    with pytest.raises(SymvehError, match="seed"):
        verify(QC, "K[0,1]", "-k_s", seed=seed)


@pytest.mark.parametrize("args", [
    ("--seed", "-1", "K[0,1]", "k_s"),
    ("K[0,1]", "9**9**9"),
    ("K[0,1]", "exp(k_s)"),
    ("K[0,1]", "sqrt(1,2)"),
    ("eom:z_s", "0/0"),
    ("--timeout", "0.5", "K[0,1]", HEAVY),
])
def test_cli_hostile_verify_is_exit_2_with_one_line(cli, args):
    status, out, err = cli("verify", "quarter_car", *args)
    assert status == 2 and out == "" and err.count("\n") == 1 and err.startswith("symveh: error:"), (status, out, err)
    assert "Traceback" not in err


def test_cli_undecided_with_json_prints_the_verdict_and_one_line(cli):
    import json

    status, out, err = cli("verify", "quarter_car", "K[0,1]", "exp(k_s)", "--json")
    assert status == 2 and json.loads(out)["status"] == "undecided" and err.count("\n") == 1


@pytest.mark.parametrize("value", ["0", "-1", "nan", "inf", "1e7", "x"])
def test_cli_timeout_must_be_a_sensible_number_of_seconds(cli, value):
    status, out, err = cli("verify", "quarter_car", "K[0,1]", "k_s", "--timeout", value)
    assert status == 2 and "--timeout" in err


def _alive(pid: int) -> bool:
    """True while ``pid`` runs (a zombie awaiting its reaper counts as ended)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def test_a_worker_dies_with_its_killed_caller(tmp_path):
    import signal
    import subprocess
    import sys
    import time

    mark = tmp_path / "worker.pid"
    script = ("import os, time, sys\nfrom symveh.verify.budget import run_bounded\n"
              f"def work():\n    open({str(mark)!r}, 'w').write(str(os.getpid()))\n    time.sleep(60)\n"
              "run_bounded(work, seconds=60)\n")
    caller = subprocess.Popen([sys.executable, "-c", script], cwd=ROOT)
    try:
        # The worker announces itself; the caller's start-up is bounded by its CPU seconds, not by the clock.
        while not (mark.exists() and mark.read_text()) and caller.poll() is None and cpu_seconds_of(caller.pid) < 30:
            time.sleep(0.05)
        worker = int(mark.read_text())
        assert _alive(worker)
        caller.send_signal(signal.SIGKILL)
        caller.wait()
        # The kernel kills the worker at once (PR_SET_PDEATHSIG); the deadline only waits for that to be seen,
        # and is generous (120 s of the clock) so that a busy machine, slow to schedule the kill, cannot miss it.
        deadline = time.monotonic() + 120
        while _alive(worker) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not _alive(worker)
    finally:
        caller.kill()
        caller.wait()


@pytest.mark.slow  # spends the whole default budget (5 CPU seconds)
def test_cli_default_budget_is_the_documented_one(cli):
    from symveh.cli.verify import CLI_TIME_LIMIT

    status, out, err = cli("verify", "quarter_car", "K[0,1]", HEAVY)
    assert status == 2 and out == "" and f"too complex to check within {CLI_TIME_LIMIT:g} CPU seconds" in err
    assert f"default {CLI_TIME_LIMIT:g};" in (ROOT / "README.md").read_text()


def test_a_check_stopped_by_the_wall_backstop_says_so(monkeypatch):
    import symveh.verify.compare as compare

    def waited(fn, *, seconds, memory):
        raise BudgetExceeded("wall", 35.0, 0.4)

    monkeypatch.setattr(compare, "run_bounded", waited)
    v = verify(QC, "K[0,1]", "-k_s", seconds=5)
    assert (v.status, v.exit_code) == ("undecided", 2)
    assert "wall-clock backstop of 35 s after only 0.4 of its 5 CPU seconds" in v.reason and "\n" not in v.reason


def test_cli_timeout_is_documented_as_cpu_seconds(cli):
    status, out, _ = cli("verify", "--help")
    assert status == 0 and "CPU seconds" in " ".join(out.split())
