"""Bad input: eigenhand.InputError (a ValueError) with the CLI's text,
FILE:LINE: reason, and the parts as attributes."""
import numpy as np
import pytest

import eigenhand
from conftest import BASICS, GRIPPER, run_cli


def bad_normal_pool(tmp_path):
    """The basics pool with its first contact normal made non-unit; returns (path, line)."""
    lines = BASICS.read_text().splitlines(keepends=True)
    for k, line in enumerate(lines):
        if "normal: [1.0, 0.0, 0.0]" in line:
            lines[k] = line.replace("normal: [1.0, 0.0, 0.0]", "normal: [2.0, 0.0, 0.0]", 1)
            break
    path = tmp_path / "bad.yaml"
    path.write_text("".join(lines))
    return path, k + 1


def test_bad_pool_line_raises_input_error_with_file_and_line(tmp_path, gripper):
    path, line = bad_normal_pool(tmp_path)
    with pytest.raises(eigenhand.InputError) as e:
        eigenhand.load_pool(path, gripper)
    text = str(e.value)
    assert text.startswith(f"{path}:{line}: ")
    assert "not a unit vector" in text
    assert isinstance(e.value, ValueError)
    assert (e.value.file, e.value.line) == (str(path), line)
    assert text == f"{e.value.file}:{e.value.line}: {e.value.reason}"
    # The CLI refuses the same file with the same message and exit code 2.
    p = run_cli("analyze", "--design", GRIPPER, "--pool", path, "--quiet", expect=2)
    assert text in p.stderr


def test_missing_design_is_an_input_error(tmp_path):
    with pytest.raises(eigenhand.InputError) as e:
        eigenhand.load_design(tmp_path / "nowhere")
    assert str(e.value).startswith(str(tmp_path / "nowhere"))


def test_unknown_override_is_an_input_error():
    with pytest.raises(eigenhand.InputError, match="no_such_parameter"):
        eigenhand.load_design(GRIPPER, overrides={"no_such_parameter": 1.0})


def test_arrays_are_checked_like_a_file(gripper, basics):
    base = dict(joints=basics.postures, contact_offsets=basics.contact_offsets, links=basics.contact_links,
                positions=basics.contact_positions, normals=basics.contact_normals,
                friction=basics.contact_friction, model=basics.contact_models, torsion=basics.contact_torsion)
    normals = basics.contact_normals.copy()
    normals[3] *= 2
    with pytest.raises(eigenhand.InputError, match=r"^Pool.from_arrays: grasp \d+ .*contact 3: normals: not a unit vector"):
        eigenhand.Pool.from_arrays(gripper, **dict(base, normals=normals))
    with pytest.raises(eigenhand.InputError, match="has no link 'thumb'"):
        eigenhand.Pool.from_arrays(gripper, **dict(base, links=["thumb"] * len(basics.contact_links)))
    q = basics.postures.copy()
    q[0, 0] = 3.0
    with pytest.raises(eigenhand.InputError, match="outside its limits"):
        eigenhand.Pool.from_arrays(gripper, **dict(base, joints=q))
    with pytest.raises(eigenhand.InputError, match=r"positions: shape \(\d+, 3\) needed"):
        eigenhand.Pool.from_arrays(gripper, **dict(base, positions=np.zeros((2, 3))))


def test_a_pool_of_another_design_is_refused(basics):
    sdm = eigenhand.load_design(GRIPPER.parent / "sdm4f")
    with pytest.raises(ValueError, match="the pool was made for design gripper2f"):
        eigenhand.analyze(sdm, basics)
