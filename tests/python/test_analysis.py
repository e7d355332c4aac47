"""eigenhand.analyze against `eigenhand analyze --json` on the same inputs:
the same statuses and the same numbers, to the digits the CLI prints (9
significant: the arrays hold the full doubles, which round to exactly the
printed text)."""
import math

import numpy as np
import pytest

import eigenhand
from conftest import BASICS, GRIPPER, HOUSEHOLD, cli_json


def printed(x):
    """x as the analysis report prints it (%.9g), read back; NaN is null."""
    return None if math.isnan(x) else float(format(float(x), ".9g"))


def assert_matches_cli(result, cli):
    grasps = cli["grasps"]
    assert result.ids == [g["id"] for g in grasps]
    assert result.status == [g["status"] for g in grasps]
    assert result.counts == cli["summary"]
    for i, g in enumerate(grasps):
        assert printed(result.unbalanced[i]) == g["unbalanced"]
        assert printed(result.total_normal_force[i]) == g["total_normal_force"]
        assert printed(result.joint_residual[i]) == g["joint_residual"]
        assert [printed(x) for x in result.normal_forces_of(i)] == g["normal_forces"]
        assert [printed(x) for x in result.tendon_forces[i][: len(g["tendon_forces"])]] == g["tendon_forces"]
        assert [printed(x) for x in result.object_wrench[i]] == g["object_wrench"]
        assert result.iterations[i] == g["solver"]["iterations"]


@pytest.mark.parametrize("pool_file,tendon_force", [(BASICS, None), (HOUSEHOLD, 1.0)])
def test_analyze_matches_the_cli(tmp_path, gripper, pool_file, tendon_force):
    args = ["analyze", "--design", GRIPPER, "--pool", pool_file, "--threads", "2", "--quiet"]
    if tendon_force is not None:
        args += ["--tendon-force", tendon_force]
    cli, text = cli_json(tmp_path, *args)
    pool = eigenhand.load_pool(pool_file, gripper)
    result = eigenhand.analyze(gripper, pool, tendon_force=tendon_force, threads=2)
    assert_matches_cli(result, cli)
    # The same renderer: byte-identical JSON, and to_dict() is its parse.
    assert result.to_json() == text
    assert result.to_dict() == cli


def test_result_arrays_have_documented_dtypes_and_shapes(gripper, basics):
    r = eigenhand.analyze(gripper, basics, threads=1)
    g = len(basics)
    assert len(r) == g
    assert r.status_code.dtype == np.int32 and r.status_code.shape == (g,)
    for name in ("unbalanced", "total_normal_force", "joint_residual"):
        a = getattr(r, name)
        assert a.dtype == np.float64 and a.shape == (g,), name
    assert r.contact_offsets.shape == (g + 1,) and r.contact_offsets[0] == 0
    assert r.normal_forces.shape == (r.contact_offsets[-1],)
    assert r.contact_offsets[-1] == basics.contact_offsets[-1]
    assert r.tendon_forces.shape == (g, len(gripper.actuator_names))
    assert r.object_wrench.shape == (g, 6)
    # Views of the result's storage, not copies, and read-only.
    assert r.unbalanced.base is not None and not r.unbalanced.flags.writeable
    assert np.shares_memory(r.normal_forces, r.normal_forces)
    codes = {"stable": 0, "unbalanced": 1, "slip": 2, "solver_failure": 3}
    assert [codes[s] for s in r.status] == list(r.status_code)


def test_stable_grasps_balance_within_the_design_tolerance(gripper, basics):
    # The verdict's definition (conventions: stable iff ||W G y|| <= tol * sum(nu)).
    r = eigenhand.analyze(gripper, basics, threads=2)
    stable = r.status_code == 0
    assert stable.any()
    tol = gripper.stable_tolerance * r.total_normal_force[stable]
    assert np.all(r.unbalanced[stable] <= tol)
    # Per grasp, the normal forces sum to the total.
    for i in np.flatnonzero(stable):
        assert r.normal_forces_of(int(i)).sum() == pytest.approx(r.total_normal_force[i], rel=1e-12)


def test_thread_count_does_not_change_results(gripper, household):
    a = eigenhand.analyze(gripper, household, threads=1)
    b = eigenhand.analyze(gripper, household, threads=2)
    assert a.to_json() == b.to_json()


def test_repr_and_bad_arguments(gripper, basics):
    r = eigenhand.analyze(gripper, basics, threads=1)
    assert repr(r).startswith("<eigenhand.AnalysisResult 15 grasps: stable 12, ")
    with pytest.raises(ValueError, match="backend"):
        eigenhand.analyze(gripper, basics, backend="simplex")
    with pytest.raises(ValueError, match="tendon_force"):
        eigenhand.analyze(gripper, basics, tendon_force=-1.0)


def test_joint_torques_are_linear_in_the_tension(gripper, basics):
    # tau = J_d' t + tau_spring: at fixed tensions 0, 1 and 2 N the torques lie
    # on one line (the springs' torque at 0 N), and each grasp's row has one
    # entry per joint.
    rs = [eigenhand.analyze(gripper, basics, tendon_force=f, threads=2) for f in (0.0, 1.0, 2.0)]
    for r in rs:
        assert r.joint_torques.dtype == np.float64 and r.joint_torques.shape == (len(basics), gripper.dofs)
        assert np.isfinite(r.joint_torques).all()
    t0, t1, t2 = (r.joint_torques for r in rs)
    assert np.allclose(t2 - t1, t1 - t0, rtol=0, atol=1e-12)
    # The tendon pulls every joint of the shipped gripper closed: more tension, more torque.
    assert (t1 - t0 > 0).all()
