"""Measured road profiles (files and arrays) and the FFT synthesis of ISO 8608 roads."""

from __future__ import annotations

import numpy as np
import pytest

from symveh.analysis.road_table import TabulatedRoad, read_road_csv
from symveh.analysis.roads import Bump, RandomRoad, apply_excitation, parse_road
from symveh.analysis.simulate import simulate_linear
from symveh.loader import load_model
from symveh.numeric import parameter_values
from tests.conftest import ROOT


def _write(path, header, rows):
    path.write_text(header + "\n" + "".join(",".join(repr(float(v)) for v in row) + "\n" for row in rows))
    return path


def test_a_bump_written_as_csv_gives_the_built_in_bump_response(tmp_path):
    # 1,234 samples (a spacing the 1 ms grid does not meet), x in mm and z in cm: only the straight lines
    # between samples differ from the half sine, by at most h^2/8 max|z''| = h^2/8 H (pi/L)^2.
    model = load_model("half_car", ROOT)
    H, L, V = 0.05, 0.5, 10.0
    x = np.linspace(0.0, L, 1234)
    path = _write(tmp_path / "bump.csv", "x [mm],z [cm]", np.column_stack([x * 1e3, 100 * H * np.sin(np.pi * x / L)]))
    road = parse_road(f"file:{path},speed=36km/h,start=0.1")
    built_in = simulate_linear(model, Bump(height=H, length=L, speed=V, start=0.1), 1.5)
    measured = simulate_linear(model, road, 1.5)
    # The rear axle follows the front by (a + b) / V, as on the built-in road.
    p = parameter_values(model)
    front, rear = measured.input("y_f"), measured.input("y_r")
    lag = int(round((p["a"] + p["b"]) / V / 1e-3))
    assert np.allclose(rear[lag:], front[:-lag], atol=1e-12) and np.max(front) > 0.9 * H
    input_error = (x[1] - x[0]) ** 2 / 8 * H * (np.pi / L) ** 2
    assert np.max(np.abs(measured.inputs - built_in.inputs)) <= input_error
    for k, name in enumerate(built_in.output_names):
        peak = np.max(np.abs(built_in.outputs[:, k]))
        assert np.max(np.abs(measured.outputs[:, k] - built_in.outputs[:, k])) < 1e-4 * peak, name


def test_columns_named_after_inputs_drive_them_and_two_columns_are_the_tracks(tmp_path):
    model = load_model("full_car", ROOT)
    p = parameter_values(model)
    t = np.array([0.0, 0.1, 0.2, 0.3])
    # Columns in another order than the model's inputs, in mm: matched by name.
    columns = {"r_rr": [0, 4, 0, 0], "r_fl": [0, 1, 2, 0], "r_fr": [0, 0, 3, 0], "r_rl": [0, 0, 0, 5]}
    path = _write(tmp_path / "four.csv", "t [s]," + ",".join(f"{n} [mm]" for n in columns),
                  np.column_stack([t, *columns.values()]))
    signals = apply_excitation(model, read_road_csv(path), p)
    grid = np.linspace(0, 0.4, 81)
    u = signals.value(grid)
    for name, values in columns.items():
        assert np.allclose(u[:, model.input_index(name)], np.interp(grid, t, np.array(values) / 1e3))  # the last value held
    # Two columns: the left and the right track, each rear wheel (a + b) / V behind its front one.
    path = _write(tmp_path / "two.csv", "t [s],left [m],right [m]", np.column_stack([t, [0, 1, 0, 0], [0, 0, 2, 0]]))
    signals = apply_excitation(model, parse_road(f"file:{path},speed=20"), p)
    delay = (p["a"] + p["b"]) / 20
    u, late = signals.value(grid), signals.value(grid - delay)
    assert np.allclose(u[:, model.input_index("r_rl")], late[:, model.input_index("r_fl")])
    assert np.allclose(u[:, model.input_index("r_fr")], np.interp(grid, t, [0, 0, 2, 0]))


def test_a_profile_from_arrays_takes_quantities():
    import pint

    Q_ = pint.UnitRegistry().Quantity
    road = TabulatedRoad.from_arrays(Q_([0.0, 10.0, 0.0], "mm"), x=Q_([0.0, 1.0, 2.0], "ft"), speed="60 mph")
    # 1 ft at 60 mph (26.8224 m/s) is 0.3048 / 26.8224 s.
    assert road.times[1] == pytest.approx(0.3048 / 26.8224) and road.value(road.times[1]) == pytest.approx(0.01)
    assert road.rate(road.times[1] / 2) == pytest.approx(0.01 / road.times[1])


BAD = {
    "unsorted": ("t [s],z [mm]", "0,0\n0.2,1\n0.1,0\n", "not sorted"),
    "duplicated": ("t [s],z [mm]", "0,0\n0.1,1\n0.1,0\n", "the same time"),
    "nan": ("t [s],z [mm]", "0,0\n0.1,nan\n0.2,0\n", "not a finite number"),
    "missing": ("t [s],z [mm]", "0,0\n0.1,\n0.2,0\n", "missing"),
    "short row": ("t [s],z [mm]", "0,0\n0.1\n0.2,0\n", "values for 2 columns"),
    "no speed": ("x [m],z [mm]", "0,0\n1,1\n2,0\n", "needs the speed"),
    "wrong unit": ("t [s],z [kg]", "0,0\n0.1,1\n0.2,0\n", "not in a unit"),
    "time unit": ("t [N],z [m]", "0,0\n0.1,1\n0.2,0\n", "neither a distance nor a time"),
    "too many columns": ("t [s],a [m],b [m],c [m]", "0,0,0,0\n0.1,1,1,1\n", "profile columns"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_a_bad_profile_is_one_line_and_exit_2_with_nothing_written(cli, tmp_path, case):
    header, body, message = BAD[case]
    path = tmp_path / "road.csv"
    path.write_text(header + "\n" + body)
    out = tmp_path / "out.csv"
    status, _, err = cli("simulate", "quarter_car", "--road", f"file:{path}", "--t-end", "0.3", "--csv", str(out))
    assert status == 2 and err.count("\n") == 1 and message in err, err
    assert not out.exists()


def test_the_fft_road_is_the_cosine_sum():
    road = RandomRoad(road_class="D", speed=15.0, seed=4, profile_length=200.0, start=0.05)
    t = np.arange(3001) * 1e-3
    x = road.speed * (t - road.start)
    for derivative in (False, True):
        direct = road._direct(x, derivative)
        assert np.max(np.abs(road._on_grid(x, derivative) - direct)) < 1e-12 * np.max(np.abs(direct))
    # An uneven grid takes the direct sum; the two routes meet where they overlap.
    assert road._on_grid(x[[0, 1, 3]], False) is None
    assert np.allclose(road.value(t)[[5, 900]], road.value(t[[5, 900]]), rtol=1e-12, atol=0)
