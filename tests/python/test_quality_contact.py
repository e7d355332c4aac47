"""eigenhand.quality against `eigenhand quality --json`; eigenhand.soft_finger
against `eigenhand contact --json` and against the closed forms of a circular
contact (thesis App. C, eq. 7.7; Hertz, eq. 7.8)."""
import json
import math

import numpy as np
import pytest

import eigenhand
from conftest import BASICS, GRIPPER, cli_json, run_cli


def test_quality_matches_the_cli(tmp_path, gripper, basics):
    cli, text = cli_json(tmp_path, "quality", "--design", GRIPPER, "--pool", BASICS, "--quiet")
    q = eigenhand.quality(gripper, basics)
    assert q.to_json() == text
    assert q.to_dict() == cli
    g = len(basics)
    assert q.epsilon.shape == (g,) and q.epsilon.dtype == np.float64
    assert q.status_code.dtype == np.int32
    for i, e in enumerate(cli["grasps"]):
        assert float(format(q.epsilon[i], ".9g")) == e["epsilon"]  # the report's %.9g
        assert q.status[i] == e["status"]
    assert q.at_least_threshold == int(np.sum(q.epsilon >= 0.05))
    # Form-closed (status ok) exactly when epsilon is positive.
    assert all((s == "ok") == (eps > 0) for s, eps in zip(q.status, q.epsilon))


CASE = dict(model="winkler", load=1.0, friction=0.5, finger_radii=(0.01, 0.02), object_radii=(0.03, math.inf),
            angle=0.3, depth=0.002, modulus=1e6)


def test_soft_finger_matches_the_cli():
    p = run_cli("contact", "--model", "winkler", "--load", 1, "--friction", 0.5, "--finger-radii", 0.01, 0.02,
                "--object-radii", 0.03, "inf", "--angle", 0.3, "--depth", 0.002, "--modulus", 1e6, "--json")
    cli = json.loads(p.stdout)
    r = eigenhand.soft_finger(**CASE)
    assert r.ok and r.status == "ok"
    for key in ("r_major", "r_minor", "a", "b", "approach", "peak_pressure", "torsion_thesis", "torsion_exact", "torsion"):
        assert getattr(r, key) == cli[key], key


def test_winkler_circular_contact_closed_form():
    # A sphere of radius R on a flat layer: R' = R'' = R, delta = sqrt(P h / (K pi R)),
    # a = b = sqrt(2 delta R), e_z = (8/15) mu a (thesis eq. 7.7).
    R, P, h, K, mu = 0.02, 2.0, 0.003, 5e5, 0.6
    r = eigenhand.soft_finger("winkler", P, mu, (math.inf, math.inf), (R, R), depth=h, modulus=K)
    delta = math.sqrt(P * h / (K * math.pi * R))
    a = math.sqrt(2 * delta * R)
    assert r.a == pytest.approx(a, rel=1e-12) and r.b == pytest.approx(a, rel=1e-12)
    assert r.torsion == pytest.approx(8 / 15 * mu * a, rel=1e-12)
    assert r.torsion_exact == pytest.approx(r.torsion_thesis, rel=1e-12)  # a circle: both forms agree


def test_hertz_circular_contact_closed_form():
    # Elastic sphere on a rigid plane: a = (3 P R / (4 E*))^(1/3), E* = E / (1 - nu^2), e_z = (3 pi / 16) mu a.
    R, P, E, nu, mu = 0.01, 1.0, 2e6, 0.45, 0.8
    r = eigenhand.soft_finger("hertz", P, mu, (R, R), (math.inf, math.inf), finger_modulus=E, finger_poisson=nu,
                              object_modulus=math.inf, object_poisson=0.3)
    a = (3 * P * R / (4 * E / (1 - nu * nu))) ** (1 / 3)
    assert r.effective_modulus == pytest.approx(E / (1 - nu * nu), rel=1e-12)
    assert r.a == pytest.approx(a, rel=1e-9)
    assert r.torsion == pytest.approx(3 * math.pi / 16 * mu * a, rel=1e-9)


def test_soft_finger_statuses_and_bad_arguments():
    flat = eigenhand.soft_finger(**dict(CASE, finger_radii=(math.inf, math.inf), object_radii=(math.inf, math.inf)))
    assert not flat.ok and flat.status == "flat_contact" and math.isnan(flat.torsion)
    with pytest.raises(ValueError, match="needs depth"):
        eigenhand.soft_finger("winkler", 1.0, 0.5, (0.01, 0.01), (0.01, 0.01))
    with pytest.raises(ValueError, match="expected winkler or hertz"):
        eigenhand.soft_finger("rubber", 1.0, 0.5, (0.01, 0.01), (0.01, 0.01))
