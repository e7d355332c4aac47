"""eigenhand.plan against `eigenhand plan --csv` with the same seed: the same
pre-grasps (quality, palm pose, amplitudes), closings and verdicts."""
import csv
import io

import numpy as np

import eigenhand
from conftest import GRIPPER, ROOT, run_cli

GLASS = ROOT / "pools" / "objects" / "glass.obj"


def test_plan_matches_the_cli_rows(tmp_path, gripper):
    table = tmp_path / "plan.csv"
    run_cli("plan", "--design", GRIPPER, "--object", GLASS, "--iterations", 300, "--best", 3, "--runs", 1, "--seed", 1,
            "--csv", table, "--threads", 1, "-q")
    rows = list(csv.DictReader(io.StringIO(table.read_text())))
    r = eigenhand.plan(gripper, GLASS, iterations=300, best=3, seed=1, threads=1, name="glass")
    assert len(r) == len(rows) == 3
    # The CSV holds shortest round-trip digits: the same doubles.
    assert list(r.quality) == [float(row["quality"]) for row in rows]
    assert r.outcome == [row["status"] for row in rows]
    assert [int(row["form_closed"]) for row in rows] == [int(d["form_closed"]) for d in r.to_dict()["grasps"]]
    for k, row in enumerate(rows):
        d = r.to_dict()["grasps"][k]
        assert d["contacts"] == int(row["contacts"])
        assert d["posture"] == [float(row["q_" + name]) for name in gripper.joint_names]
        if row["epsilon"]:
            assert r.epsilon[k] == float(row["epsilon"])
    assert r.pregrasps.shape == (3, gripper.dofs) and r.pregrasps.dtype == np.float64
    assert len(r.to_pool()) == r.form_closed
