"""Pools built in memory from arrays: the same grasps as the file gives the
same analysis, bit for bit."""
import numpy as np

import eigenhand


def arrays_of(pool):
    return dict(joints=pool.postures, contact_offsets=pool.contact_offsets, links=pool.contact_links,
                positions=pool.contact_positions, normals=pool.contact_normals, friction=pool.contact_friction,
                model=pool.contact_models, torsion=pool.contact_torsion, ids=pool.ids, objects=pool.objects,
                object_origins=pool.object_origins, friction_edges=pool.friction_edges)


def test_a_pool_rebuilt_from_its_arrays_analyses_identically(gripper, household):
    copy = eigenhand.Pool.from_arrays(gripper, **arrays_of(household))
    assert len(copy) == len(household) and copy.ids == household.ids
    a = eigenhand.analyze(gripper, household, threads=2)
    b = eigenhand.analyze(gripper, copy, threads=2)
    assert a.status == b.status
    assert np.array_equal(a.unbalanced, b.unbalanced, equal_nan=True)
    assert np.array_equal(a.normal_forces, b.normal_forces, equal_nan=True)
    assert np.array_equal(a.tendon_forces, b.tendon_forces, equal_nan=True)


def test_joints_as_a_dict_and_link_indices(gripper, basics):
    arrays = arrays_of(basics)
    arrays["joints"] = {name: basics.postures[:, k] for k, name in enumerate(gripper.joint_names)}
    arrays["links"] = [gripper.link_names.index(n) for n in basics.contact_links]
    copy = eigenhand.Pool.from_arrays(gripper, **arrays)
    assert np.array_equal(copy.postures, basics.postures)
    assert copy.contact_links == basics.contact_links
    a = eigenhand.analyze(gripper, basics, threads=1)
    b = eigenhand.analyze(gripper, copy, threads=1)
    assert np.array_equal(a.unbalanced, b.unbalanced, equal_nan=True)


def test_pool_arrays_have_documented_shapes(gripper, basics):
    g, n = len(basics), int(basics.contact_offsets[-1])
    assert basics.postures.shape == (g, gripper.dofs) and basics.postures.dtype == np.float64
    assert basics.contact_positions.shape == (n, 3) and basics.contact_normals.shape == (n, 3)
    assert np.allclose(np.linalg.norm(basics.contact_normals, axis=1), 1.0, atol=1e-6)
    assert basics.contact_friction.shape == (n,) and basics.contact_torsion.shape == (n,)
    assert basics.object_origins.shape == (g, 3)
    assert len(basics.contact_links) == n == len(basics.contact_models)
    assert repr(basics).startswith("<eigenhand.Pool ")
