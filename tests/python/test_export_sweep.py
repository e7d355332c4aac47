"""eigenhand.export_mjcf and eigenhand.sweep against `eigenhand export mjcf`
and `eigenhand sweep` on the same inputs."""
import numpy as np

import eigenhand
from conftest import GRIPPER, ROOT, run_cli


def test_export_mjcf_matches_the_cli(tmp_path, gripper):
    out = tmp_path / "hand.xml"
    run_cli("export", "mjcf", "--design", GRIPPER, "--inline-meshes", "-o", out, "--quiet")
    e = eigenhand.export_mjcf(gripper)
    assert e.xml == out.read_text()
    assert e.dof_joints == gripper.joint_names
    assert e.start_q.shape == (gripper.dofs,) and not e.has_object
    written = tmp_path / "again.xml"
    eigenhand.export_mjcf(gripper, path=written)
    assert written.read_text() == e.xml
    d = e.to_dict()
    assert d["xml"] == e.xml and d["start_q"] == list(e.start_q) and repr(e).startswith("<eigenhand.MjcfExport ")


SPEC = """format: eigenhand-sweep/1
design: {root}/designs/sdm4f
candidates: 3
objects:
  - {root}/pools/objects/glass.obj
grid:
  torque_ratio: [0.4, 0.8]
output: {out}
"""


def test_sweep_table_matches_the_cli_csv(tmp_path):
    spec = tmp_path / "sweep.yaml"
    spec.write_text(SPEC.format(root=ROOT, out=tmp_path / "cli"))
    run_cli("sweep", spec, "--no-search", "--no-plots", "--quiet", "--threads", 2)
    r = eigenhand.sweep(spec, threads=2)
    assert r.to_csv() == (tmp_path / "cli" / "sweep.csv").read_text()
    t = r.table
    assert list(t["torque_ratio"]) == [0.4, 0.8]
    assert t["stable"].dtype == np.int64 or t["stable"].dtype == np.int32
    assert np.all(t["stable"] <= t["touched"]) and np.all(t["touched"] <= t["candidates"])
    assert list(t["candidates"]) == [3, 3]
    assert r.parameters == ["torque_ratio"]
    try:
        import pandas
    except ImportError:
        return
    frame = pandas.DataFrame(t)
    assert frame.shape == (2, len(t))
