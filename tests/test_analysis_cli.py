"""symveh simulate, bode and sweep: JSON contracts, files written, errors with exit status 2."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from symveh import load_model
from symveh.analysis import plots
from symveh.analysis.frequency import frequency_response
from symveh.analysis.roads import Bump
from symveh.analysis.simulate import simulate_linear
from symveh.numeric import modes
from tests.conftest import ROOT


def test_simulate_quarter_bus_R3_json(cli):
    status, out, _ = cli("simulate", "quarter_bus", "--road", "step:10cm", "--t-end", "5", "--output", "Y1", "--json")
    assert status == 0
    data = json.loads(out)
    y1 = data["outputs"]["Y1"]
    assert y1["max"] == pytest.approx(0.082, abs=1e-3)       # REFERENCE R3
    assert data["hold"] == "foh" and data["inputs"] == {"W": 0.0}
    assert y1["transient"]["final_value"] == pytest.approx(0.0, abs=1e-12)


def test_simulate_writes_csv_and_png(cli, tmp_path):
    csv_path, png = tmp_path / "r.csv", tmp_path / "r.png"
    status, out, _ = cli("simulate", "half_car_4dof", "--road", "bump:height=0.05,length=0.5,speed=10,start=0.2",
                         "--t-end", "1", "--csv", str(csv_path), "--plot", str(png), "--nonlinear")
    assert status == 0, out
    rows = list(csv.reader(csv_path.open()))
    assert rows[0][:3] == ["t [s]", "y_f [m]", "y_r [m]"] and len(rows) == 1002
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "solve_ivp:Radau" in out


def test_simulate_force_input(cli):
    status, out, _ = cli("simulate", "quarter_bus", "--input", "U", "--road", "step:1kN", "--t-end", "20",
                         "--output", "Y1", "--json")
    assert status == 0
    # REFERENCE R3: G1(0) = 1.25e-5 m/N, so 1 kN settles the deflection at 12.5 mm
    assert json.loads(out)["outputs"]["Y1"]["transient"]["final_value"] == pytest.approx(0.0125, rel=1e-9)


@pytest.mark.parametrize("args, words", [
    (["simulate", "half_car", "--road", "step:0.1", "--t-end", "1"], "speed"),
    (["simulate", "quarter_car", "--road", "bump:height=0.05", "--t-end", "1"], "length"),
    (["simulate", "quarter_car", "--road", "step:0.1", "--t-end", "-1"], "end time"),
    (["simulate", "quarter_car", "--road", "step:0.1", "--t-end", "1", "--input", "F"], "unknown input"),
    (["bode", "smd", "--input", "F", "--output", "x", "--f-min", "10", "--f-max", "1"], "empty"),
    (["sweep", "quarter_car", "--param", "c_s=1:2"], "START:STOP:NUM"),
    (["sweep", "quarter_car", "--param", "c_s=1000:2000:3", "--road", "step:0.1"], "random road"),
])
def test_errors_are_one_line_and_exit_2(cli, args, words):
    status, out, err = cli(*args)
    assert status == 2
    assert words in err and err.count("\n") == 1


def test_bode_json_and_resonance(cli, tmp_path):
    status, out, _ = cli("bode", "smd", "--input", "F", "--output", "x", "--f-min", "1", "--f-max", "10",
                         "--points", "50", "--json", "--plot", str(tmp_path / "b.png"))
    assert status == 0
    data = json.loads(out)
    assert len(data["f_hz"]) == 50 and data["f_hz"][0] == pytest.approx(1.0)
    (peak,) = data["resonances"]
    assert peak["w"] == pytest.approx(np.sqrt(392.0))
    assert (tmp_path / "b.png").exists()


def test_sweep_json_matches_the_api(cli, tmp_path):
    status, out, _ = cli("sweep", "quarter_car", "--param", "c_s=2000:8000:4", "--metric", "wk:body_acceleration",
                         "--json", "--csv", str(tmp_path / "s.csv"))
    assert status == 0
    data = json.loads(out)
    assert data["grid"]["c_s"] == pytest.approx([2000, 4000, 6000, 8000])
    assert len(data["metrics"]["wk:body_acceleration"]) == 4
    assert len(list(csv.reader((tmp_path / "s.csv").open()))) == 5


def test_time_sweep_shows_progress(cli):
    status, out, err = cli("sweep", "quarter_car", "--param", "c_s=2000:8000:201", "--metric", "rms:travel",
                           "--time", "--t-end", "3", "--road", "iso:C,speed=20,profile_length=100")
    assert status == 0
    assert "201/201 designs" in err


def test_python_api_returns_figures():
    model = load_model("quarter_car", ROOT)
    r = simulate_linear(model, Bump(height=0.05, length=0.5, speed=10.0), 1.0)
    figs = [plots.time_history(r), plots.bode(frequency_response(model, "z_r", "z_s")), plots.mode_shapes(modes(model)),
            plots.sweep(np.arange(3.0), {"a": np.arange(3.0)}, "c_s", "N*s/m")]
    assert [len(f.axes) for f in figs] == [6, 2, 2, 1]
