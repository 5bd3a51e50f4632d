"""The passive / semi-active / active comparison table, against metrics computed here from plain simulations."""

from __future__ import annotations

import numpy as np
import pytest

from symveh import load_model
from symveh.analysis.iso2631 import weight_signal
from symveh.analysis.roads import Bump
from symveh.analysis.simulate import simulate_linear
from symveh.control import close_loop, lqr
from symveh.control.compare import COLUMNS, Variant, compare, table_csv
from tests.conftest import ROOT

BUMP = Bump(height=0.05, length=0.5, speed=10.0)


@pytest.fixture(scope="module")
def rows():
    qa = load_model("quarter_car_active", ROOT)
    active = close_loop(qa, lqr(qa, "U", outputs={"body_acceleration": 1.0, "travel": 1e4, "tyre_deflection": 1e5},
                                r=1e-8), "U")
    return compare({"passive": Variant(load_model("quarter_car", ROOT), "passive"),
                    "MR skyhook": Variant(load_model("quarter_car_semiactive", ROOT), "semi-active", "damper_force",
                                          True),
                    "LQR": Variant(active.model, "active", "U")}, BUMP, 0.5)


def test_passive_row_is_the_plain_simulations_metrics(rows):
    run = simulate_linear(load_model("quarter_car", ROOT), BUMP, 0.5, 1e-3)
    a, x, d = run.output("body_acceleration"), run.output("travel"), run.output("tyre_deflection")
    row = rows[0]
    assert row["body_acc_rms_m_s2"] == pytest.approx(np.sqrt(np.mean(a**2)))
    assert row["body_acc_wk_rms_m_s2"] == pytest.approx(np.sqrt(np.mean(weight_signal(a, 1000.0, "Wk") ** 2)))
    assert row["travel_peak_m"] == pytest.approx(np.max(np.abs(x)))
    assert row["tyre_load_peak_N"] == pytest.approx(350000.0 * np.max(np.abs(d)))       # c_t = 0
    assert row["actuator_force_rms_N"] is None


def test_active_needs_power_the_semiactive_damper_absorbs_it_and_both_ride_better(rows):
    passive, semi, active = rows
    assert semi["actuator_mean_power_W"] > 0 > active["actuator_mean_power_W"]
    assert active["body_acc_wk_rms_m_s2"] < semi["body_acc_wk_rms_m_s2"] < passive["body_acc_wk_rms_m_s2"]


def test_table_is_csv_with_every_column(rows):
    text = table_csv(rows)
    lines = text.splitlines()
    assert lines[0].split(",") == list(COLUMNS) and len(lines) == 4
    assert lines[1].endswith(",,,")


def test_compare_command_gives_the_table_as_json_and_csv(cli, tmp_path):
    import json

    status, out, _ = cli("suspension-types", "quarter_bus", "--t-end", "2", "--dt", "2ms", "--json", "--csv",
                         str(tmp_path / "table.csv"))
    data = json.loads(out)
    assert status == 0 and data["columns"] == list(COLUMNS)
    assert [r["kind"] for r in data["rows"]] == ["passive", "semi-active", "active"]
    assert data["rows"][0]["actuator_force_rms_N"] is None and data["rows"][1]["actuator_mean_power_W"] > 0
    assert (tmp_path / "table.csv").read_text().splitlines()[0] == ",".join(COLUMNS)
    status, _, err = cli("suspension-types", "quarter_bus", "--road", "hop:1")
    assert status == 2 and err.count("\n") == 1
