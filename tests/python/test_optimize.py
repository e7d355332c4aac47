"""eigenhand.optimize against `eigenhand optimize` on the main job's spec: the
same params.yaml and params.json, the same counts."""
import json

import numpy as np
import pytest

import eigenhand
from conftest import ROOT, run_cli

SPEC = ROOT / "examples" / "gripper2f-household.yaml"


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("optimize") / "job"
    run_cli("optimize", SPEC, "--no-plot", "-o", out, "--quiet", "--threads", "2")
    return out


@pytest.fixture(scope="module")
def result():
    return eigenhand.optimize(SPEC, threads=2)


def test_optimize_writes_what_the_cli_writes(cli_run, result):
    assert result.solved and result.status == "optimal"
    assert result.to_params_yaml() == (cli_run / "params.yaml").read_text()
    assert result.to_json() == (cli_run / "params.json").read_text()
    assert result.to_per_grasp_csv() == (cli_run / "per_grasp.csv").read_text()


def printed(x):
    """x as params.json prints it (%.10g), read back."""
    return float(format(x, ".10g"))


def test_optimize_fields_are_the_params_file_numbers(cli_run, result):
    params = json.loads((cli_run / "params.json").read_text())
    assert result.objective == params["objective"]
    assert {k: printed(v) for k, v in result.free_parameters.items()} == {k: v["value"] for k, v in params["parameters"].items()}
    assert {k: printed(result.baseline[k]) for k in params["parameters"]} == {k: v["baseline"] for k, v in params["parameters"].items()}
    for design in ("baseline", "optimized"):
        for mode in ("tension_free", "at_actuator_force"):
            counts = result.counts[design][mode]
            if "note" in params["counts"][mode]:
                assert counts is None
            else:
                assert counts == params["counts"][mode][design]
                statuses = result.verdicts(design, mode)
                assert statuses.count("stable") == counts["stable"]
    # The optimum is no worse than the baseline (it is the QP's global minimum).
    assert result.objective <= params["baseline_objective"]
    assert result.optimized_residual.dtype == np.float64
    assert len(result.ids) == 140  # the household pool with its transposes
    assert np.sum(result.optimized_residual ** 2) <= np.sum(result.baseline_residual ** 2) * (1 + 1e-9)


def test_the_reloaded_optimum_analyses_to_the_reported_verdicts(result):
    # The design loaded with the optimum's parameters, analysed on its own, gives
    # the per-grasp verdicts the optimization reported (first 70: the pool itself,
    # the rest being its transposes), in both tension modes.
    design = eigenhand.load_design(ROOT / "designs" / "gripper2f", overrides=result.free_parameters)
    pool = eigenhand.load_pool(ROOT / "pools" / "household-2f.yaml", design)
    at_one = eigenhand.analyze(design, pool, tendon_force=1.0, threads=2)
    free = eigenhand.analyze(design, pool, threads=2)
    assert at_one.status == result.verdicts("optimized", "at_actuator_force")[: len(pool)]
    assert free.status == result.verdicts("optimized", "tension_free")[: len(pool)]
    assert at_one.counts["stable"] > 0


def test_a_spec_dict_gives_the_same_optimum(result):
    spec = {"design": "designs/gripper2f", "pool": "pools/household-2f.yaml", "transpose": True,
            "tendon_force": 1.0, "backend": "ipm"}
    r = eigenhand.optimize(spec, threads=2, base_dir=ROOT)
    assert r.solved
    assert r.free_parameters == result.free_parameters
    assert r.counts == result.counts
    assert repr(r).startswith("<eigenhand.OptimizeResult optimal, 140 grasps, stable ")


def test_a_bad_spec_key_names_its_line(tmp_path):
    with pytest.raises(eigenhand.InputError) as e:
        eigenhand.optimize({"design": "designs/gripper2f", "pool": "pools/household-2f.yaml", "colour": 3},
                           base_dir=ROOT)
    assert e.value.line > 0 and "colour" in str(e.value)
