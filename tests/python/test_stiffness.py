"""eigenhand.stiffness against `eigenhand stiffness --json` for the same inputs:
every number the CLI prints (9 significant digits) equals the module's to
that precision, for the default settings and for a locked tendon without the
geometric terms; bad input is InputError with the CLI's FILE:LINE message.
CandidatesResult.stiffness and .ranking: the order is the stiffness values
sorted, and the values those of `eigenhand candidates`' CSV."""
import csv
import io
import math

import numpy as np
import pytest

import eigenhand
from conftest import BASICS, GRIPPER, ROOT, cli_json, run_cli

# A printed number is the value rounded to 9 significant digits: within
# 5e-9 of it, relatively; 1e-8 leaves room for the last digit.
RTOL = 1e-8


def number(v):
    """A JSON number, null standing for infinity (docs/stiffness.md)."""
    return math.inf if v is None else v


def same(ours, printed, what):
    if np.asarray(ours).size == 0:  # an empty basis: [] or rows of []
        assert np.asarray(printed).size == 0, what
        return
    printed = np.vectorize(number, otypes=[float])(np.array(printed, dtype=object))
    ours = np.asarray(ours, dtype=float)
    assert ours.shape == printed.shape, what
    finite = np.isfinite(printed)
    assert np.array_equal(np.isfinite(ours), finite), what
    assert np.allclose(ours[finite], printed[finite], rtol=RTOL, atol=0), what


def compare(r, data):
    assert r.ids == [g["id"] for g in data["grasps"]]
    assert r.status == [g["status"] for g in data["grasps"]]
    analysed = 0
    for i, g in enumerate(data["grasps"]):
        same(r.rho[i], g["rho"], "rho")
        if "K" not in g:
            assert not r.analysed[i]
            assert np.isnan(r.K[i]).all() and r.rank[i] == -1 and r.internal_forces[i] is None
            continue
        analysed += 1
        assert r.analysed[i]
        same(r.K[i], g["K"], "K")
        same(r.compliance[i], g["compliance"], "compliance")
        same(r.eigenvalues[i], g["eigenvalues"], "eigenvalues")
        same(r.eigenvectors[i], g["eigenvectors"], "eigenvectors")
        same(r.min_eigenvalue[i], g["min_eigenvalue"], "min_eigenvalue")
        same(r.asymmetry[i], g["asymmetry"], "asymmetry")
        assert r.rank[i] == g["rank"] and r.hand_rank[i] == g["hand_rank"]
        assert r.internal_dimension[i] == g["internal_dimension"]
        axes = ["fx", "fy", "fz", "tx", "ty", "tz"]
        same(r.slip_plus[i], [g["slip_wrench"][a][0] for a in axes], "slip +")
        same(r.slip_minus[i], [g["slip_wrench"][a][1] for a in axes], "slip -")
        same(r.slip[i], [min(number(g["slip_wrench"][a][0]), number(g["slip_wrench"][a][1])) for a in axes], "slip")
        same(r.contact_stiffness[i], [[c["normal"], c["tangential"], c["torsional"]] for c in g["contacts"]], "contacts")
        for name, key in [("internal_forces", "controllable_internal_forces"), ("rigid_body_motions", "rigid_body_motions"),
                          ("motion_per_input", "motion_per_input"), ("wrench_per_input", "wrench_per_input"),
                          ("force_per_input", "force_per_input")]:
            same(getattr(r, name)[i], g[key], name)
        for name, key in [("kinematic_manipulability", "kinematic_manipulability"),
                          ("force_manipulability", "force_manipulability")]:
            axes_ours, lengths = getattr(r, name)[i]
            same(lengths, g[key]["semi_axes"], name)
            same(axes_ours, g[key]["axes"], name)
    return analysed


def test_the_numbers_are_the_clis(tmp_path, gripper, basics):
    data, text = cli_json(tmp_path, "stiffness", "-q", "--design", GRIPPER, "--pool", BASICS, "--threads", 1)
    r = eigenhand.stiffness(gripper, basics, threads=2)
    assert len(r) == len(data["grasps"])
    assert compare(r, data) == 12  # the pool's stable grasps
    # K is the stiffness the measure names: the smallest eigenvalue of the
    # scaled symmetric part, S K S with S = diag(1, 1, 1, 1/rho, ...).
    for i in np.flatnonzero(r.analysed):
        s = np.diag([1, 1, 1] + [1 / r.rho[i]] * 3)
        ks = s @ r.K[i] @ s
        assert np.linalg.eigvalsh(0.5 * (ks + ks.T))[0] == pytest.approx(r.min_eigenvalue[i], rel=1e-9)
    assert r.to_json() == text  # the same text, the pool named as the CLI was given it


def test_other_settings_map_as_the_cli_flags(tmp_path, gripper, basics):
    data, text = cli_json(tmp_path, "stiffness", "-q", "--design", GRIPPER, "--pool", BASICS, "--tendon", "locked",
                          "--tendon-stiffness", 2000, "--tendon-force", 1.5, "--no-geometric-terms",
                          "--contact-stiffness", 400, "--tangential-ratio", 0.5, "--threads", 1)
    r = eigenhand.stiffness(gripper, basics, contact_stiffness=400, tangential_ratio=0.5, tendon="locked",
                            tendon_stiffness=2000, tendon_force=1.5, geometric_terms=False, threads=1)
    assert compare(r, data) >= 1
    assert r.to_json() == text
    one = eigenhand.stiffness(gripper, basics, grasp=r.ids[0])
    assert one.ids == r.ids[:1]


def test_bad_input(gripper, basics):
    # The basics pool's contacts have no soft_model: the CLI's message, its line.
    cli = run_cli("stiffness", "--design", GRIPPER, "--pool", BASICS, "--contact-model-stiffness", expect=2)
    with pytest.raises(eigenhand.InputError) as e:
        eigenhand.stiffness(gripper, basics, contact_model_stiffness=True)
    assert str(e.value) in cli.stderr
    assert e.value.file == str(BASICS) and e.value.line > 0 and "soft_model" in e.value.reason
    with pytest.raises(eigenhand.InputError, match="no grasp with id 'nope'"):
        eigenhand.stiffness(gripper, basics, grasp="nope")
    for kwargs in [dict(tendon="slack"), dict(tendon="locked"), dict(tendon_stiffness=10.0),
                   dict(contact_stiffness=0.0), dict(contact_stiffness=math.nan), dict(tangential_ratio=-1.0),
                   dict(tendon_force=-2.0), dict(contact_stiffness=10.0, contact_model_stiffness=True)]:
        with pytest.raises(ValueError):
            eigenhand.stiffness(gripper, basics, **kwargs)


def test_candidates_rank_by_stiffness(tmp_path):
    design = eigenhand.load_design(ROOT / "designs" / "sdm4f")
    mug = ROOT / "pools" / "objects" / "mug.obj"
    c = eigenhand.candidates(design, mug, count=24, threads=2, name="mug")
    run_cli("candidates", "-q", "--object", mug, "-n", 24, "--threads", 2, "--csv", tmp_path / "c.csv")
    rows = list(csv.DictReader(io.StringIO((tmp_path / "c.csv").read_text())))
    printed = np.array([float(row["stiffness"]) if row["stiffness"] else math.nan for row in rows])
    k = c.stiffness
    assert np.array_equal(np.isnan(k), np.isnan(printed))
    assert np.allclose(k[~np.isnan(k)], printed[~np.isnan(printed)], rtol=1e-15, atol=0)
    stable = [i for i, o in enumerate(c.outcome) if o == "stable"]
    order = c.ranking("stiffness")
    assert sorted(order) == stable
    assert order == sorted(stable, key=lambda i: -k[i])  # the values differ, so no tie decides
    assert len(set(k[stable])) == len(stable)
    eps = c.epsilon
    assert c.ranking() == sorted(stable, key=lambda i: (-eps[i], i))
    with pytest.raises(ValueError):
        c.ranking("volume")
