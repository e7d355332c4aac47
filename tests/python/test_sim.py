"""eigenhand.candidates and eigenhand.simulate against the CLI's candidate
table and closing JSON; a mesh given as arrays closes as its file does."""
import csv
import io
import json
import math

import numpy as np
import pytest

import eigenhand
from conftest import ROOT, run_cli

SDM = ROOT / "designs" / "sdm4f"
GLASS = ROOT / "pools" / "objects" / "glass.obj"
COUNT = 6


def read_obj(path):
    """Vertices and triangles of a plain OBJ file (v and f lines)."""
    v, f = [], []
    for line in path.read_text().splitlines():
        parts = line.split()
        if parts and parts[0] == "v":
            v.append([float(x) for x in parts[1:4]])
        elif parts and parts[0] == "f":
            f.append([int(p.split("/")[0]) - 1 for p in parts[1:4]])
    return np.array(v), np.array(f, dtype=np.int64)


@pytest.fixture(scope="module")
def sdm():
    return eigenhand.load_design(SDM)


def number(text):
    return math.nan if text == "" else float(text)


def test_candidates_match_the_cli_table(tmp_path, sdm):
    table = tmp_path / "c.csv"
    run_cli("candidates", "--design", SDM, "--object", GLASS, "-n", COUNT, "--csv", table, "--threads", 2, "--quiet")
    rows = list(csv.DictReader(io.StringIO(table.read_text())))
    r = eigenhand.candidates(sdm, GLASS, count=COUNT, threads=2, name="glass")
    assert len(r) == COUNT == len(rows)
    assert r.outcome == [row["outcome"] for row in rows]
    assert list(r.contacts) == [int(row["contacts"]) for row in rows]
    for name in ("max_unbalance", "final_unbalance", "epsilon", "actuation", "advance"):
        ours = getattr(r, name)
        theirs = np.array([number(row[name]) for row in rows])
        assert np.array_equal(ours, theirs, equal_nan=True), name
    assert r.touched == sum(o != "miss" and c > 0 for o, c in zip(r.outcome, r.contacts))
    pool = r.to_pool()
    assert len(pool) == r.touched and all(i.startswith("glass-") for i in pool.ids)


def test_a_mesh_as_arrays_closes_as_its_file(sdm):
    by_file = eigenhand.candidates(sdm, GLASS, count=2, threads=1)
    by_arrays = eigenhand.candidates(sdm, read_obj(GLASS), count=2, threads=1)
    assert by_file.outcome == by_arrays.outcome
    assert np.array_equal(by_file.epsilon, by_arrays.epsilon, equal_nan=True)


def test_simulate_matches_the_cli(tmp_path, sdm):
    out = tmp_path / "s.json"
    position = (0.0, 0.0, 0.1)
    run_cli("simulate", "--design", SDM, "--object", GLASS, "--position", *position, "--json", out, "--quiet")
    cli = json.loads(out.read_text())
    c = eigenhand.simulate(sdm, GLASS, position=position)
    assert c.object_pose.shape == (4, 4) and np.array_equal(c.object_pose[:3, 3], position)
    assert c.outcome == cli["outcome"]
    assert c.actuation == cli["actuation"]
    assert list(c.posture) == [cli["joints"][name] for name in sdm.joint_names]
    assert c.contact_links == [e["link"] for e in cli["contacts"]]
    assert c.contact_positions.tolist() == [e["position"] for e in cli["contacts"]]
    assert c.contact_normals.tolist() == [e["normal"] for e in cli["contacts"]]
    for name in ("max_unbalance", "final_unbalance", "epsilon"):
        value = getattr(c, name)
        assert (cli[name] is None and math.isnan(value)) or value == cli[name], name


def test_an_open_mesh_is_refused(sdm):
    v, f = read_obj(GLASS)
    with pytest.raises(ValueError, match="allow_open"):
        eigenhand.candidates(sdm, (v, f[:-1]), count=1)
    with pytest.raises(ValueError, match="integer array"):
        eigenhand.candidates(sdm, (v, f.astype(float)), count=1)
    with pytest.raises(ValueError, match=r"vertices must be an \(n, 3\) float array"):
        eigenhand.candidates(sdm, (v[:, :2], f), count=1)
