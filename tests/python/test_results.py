"""The Python module's results are the command line's: the same history.csv to the last digit,
a Python-built model gives the same bytes as its YAML, the summary's numbers."""

import copy
import json
import os

import numpy as np
import pytest

import chord
from conftest import ROOT, as_written, cli_run, history_text

LEE = os.path.join(ROOT, "configs", "lee_frame_5.yaml")

# configs/lee_frame_5.yaml written in Python: the same keys and numbers.
LEE_FRAME = {
    "title": "Lee's frame, 5 quartic elements",
    "dimension": 2,
    "materials": {"steel": {"type": "elastic", "E": 720, "nu": 0.3}},
    "sections": {"bar": {"type": "rectangular", "material": "steel", "width": 3, "depth": 2}},
    "nodes": {1: [0, 0], 2: [0, 120], 3: [24, 120], 4: [120, 120], 5: [0, 60], 6: [72, 120]},
    "elements": [{"id": i + 1, "type": "quartic", "section": "bar", "nodes": n}
                 for i, n in enumerate([[1, 5], [5, 2], [2, 3], [3, 6], [6, 4]])],
    "restraints": [{"node": 1, "dofs": ["ux", "uy"]}, {"node": 4, "dofs": ["ux", "uy"]}],
    "loads": {"reference": [{"node": 3, "dof": "uy", "force": -1.0}]},
    "analysis": {
        "type": "static",
        "phases": [
            {"control": "load", "increment": 0.1, "steps": 20, "sign": "keep"},
            {"control": "automatic", "kind": "translation", "sign": "load",
             "stop": [{"load_factor": {"between": [-2.0, 2.0]}},
                      {"node": 3, "dof": "uy", "displacement": {"between": [-120, 120]}},
                      {"node": 3, "dof": "ux", "displacement": {"between": [-120, 120]}}]},
        ],
        "solution": {"iterations": 6, "reformations": 6, "step_reduction": 5,
                     "divergence_check_after": 5, "tolerance": 1.0e-6, "norm": "force",
                     "reference": {"force": 2.0, "moment": 100.0}, "max_norm": 100.0},
    },
    "output": {"track": [{"node": 3, "dof": "uy"}, {"node": 3, "dof": "ux"},
                         {"node": 2, "dof": "ux"}, {"reaction": {"node": 1, "dof": "uy"}}]},
}


def test_lee_frame_limit_load():
    r = chord.load(LEE).run(progress=False)
    assert r.completed, r.message
    # The limit load: the first peak of the load factor. Thesis Appendix B.3.2: 1.857 with 5
    # elements; chord 1.85705 (docs/verification.md). (summary.json's max_load_factor is the
    # largest of the whole path, which rises past 2 after the snap-back.)
    lf = r.history["load_factor"]
    first_peak = lf[int(np.argmax(np.diff(lf) < 0))]
    assert abs(first_peak - 1.857) < 5e-4
    assert r.summary["max_load_factor"] == lf.max()
    assert r.limit_load == first_peak
    assert r.directory is None


def test_history_equals_the_command_lines_to_the_last_digit(work):
    assert cli_run(LEE, work / "cli") == 0
    lines = history_text(work / "cli").splitlines()
    header = lines[0].split(",")
    r = chord.load(LEE).run(progress=False)
    assert r.columns == header
    rows = [line.split(",") for line in lines[1:]]
    assert len(r.history["step"]) == len(rows)
    for k, name in enumerate(header):
        column = r.history[name]
        assert column.dtype == np.float64
        written = [as_written(x) for x in column]
        assert written == [row[k] for row in rows], name
    with open(work / "cli" / "summary.json") as f:
        summary = json.load(f)
    for key in ("status", "steps", "iterations", "step_reductions", "max_front", "nodes"):
        assert r.summary[key] == summary[key], key
    assert as_written(r.summary["max_load_factor"]) == "%.12g" % summary["max_load_factor"]


def test_python_model_gives_the_yaml_history_byte_for_byte(work):
    chord.load(LEE).run(out=work / "yaml", progress=False, plots_and_vtk=False)
    r = chord.model(LEE_FRAME).run(out=work / "python", progress=False, plots_and_vtk=False)
    assert r.directory == str(work / "python")
    assert history_text(work / "python") == history_text(work / "yaml")


@pytest.mark.parametrize("config", ["lee_frame_3.yaml", "arch_2.yaml", "bend_45.yaml",
                                    "linear/portal_2d.yaml", "dynamic/cantilever_tip_mass.yaml",
                                    "dynamic/dome_eigen.yaml", "space_truss.yaml"])
def test_a_run_files_tree_through_python_gives_the_same_history(work, config):
    path = os.path.join(ROOT, "configs", config)
    tree = chord.load(path).to_dict()
    a = chord.load(path).run(out=work / "file", progress=False, plots_and_vtk=False)
    b = chord.model(tree).run(out=work / "tree", progress=False, plots_and_vtk=False)
    assert a.status == b.status
    assert history_text(work / "tree") == history_text(work / "file")
    if a.modes is not None:
        assert np.array_equal(a.modes["omega"], b.modes["omega"])


def test_out_folder_has_the_files_of_chord_run(work):
    r = chord.load(LEE).run(out=work / "lee", progress=False)
    for f in ("history.csv", "summary.json", "progress.log", "steps.pvd"):
        assert (work / "lee" / f).exists(), f
    assert r.exit_code == 0


def test_states_final_state_and_shapes():
    r = chord.load(LEE).run(progress=False)
    assert r.state_steps[0] == 0 and r.state_steps[-1] == r.summary["steps"]
    u = r.displacements()
    assert u.shape == (6, 3)
    # node 3 (index 2) uy: the last history row
    assert u[2, 1] == r.history["node3.uy"][-1]
    assert np.array_equal(r.final.displacements, u)
    assert r.final.node(3)["uy"] == u[2, 1]
    assert len(r.lines()) == 5 and r.lines()[0].shape[1] == 3
    assert r.deformed(step=0).tolist() == r.final.positions.tolist()
    assert set(r.element_reports) == {1, 2, 3, 4, 5}
    reaction = r.columns[-1]  # {reaction: {node: 1, dof: uy}}
    assert r.final.reaction(1)["uy"] == r.history[reaction][-1]


def test_history_frame_when_pandas_is_installed():
    r = chord.load(LEE).run(progress=False)
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pandas"):
            r.history_frame()
        return
    frame = r.history_frame()
    assert list(frame.columns) == r.columns
    assert np.array_equal(frame["step"].to_numpy(), r.history["step"])


def test_with_values_changes_a_value_by_path():
    m = chord.load(LEE)
    weaker = m.with_values({"materials.steel.E": 360, "analysis.phases.0.steps": 5})
    assert weaker.to_dict()["materials"]["steel"]["E"] == 360
    r = weaker.run(progress=False)
    assert r.summary["steps"] >= 5
    with pytest.raises(KeyError, match="materials.stel"):
        m.with_values({"materials.stel.E": 1})


def test_numpy_values_in_a_python_model_are_the_same_numbers():
    tree = copy.deepcopy(LEE_FRAME)
    tree["nodes"] = {k: np.array(v, dtype=float) for k, v in tree["nodes"].items()}
    tree["materials"]["steel"]["E"] = np.float64(720.0)
    tree["elements"][0]["id"] = np.int64(1)
    a = chord.model(tree).run(progress=False)
    b = chord.model(LEE_FRAME).run(progress=False)
    for c in b.columns:
        assert np.array_equal(a.history[c], b.history[c], equal_nan=True), c


def test_summary_counts_geometric_splits_as_summary_json(work):
    elastica = os.path.join(ROOT, "configs", "geometric", "elastica_adaptive.yaml")
    assert cli_run(elastica, work / "cli") == 0
    with open(work / "cli" / "summary.json") as f:
        summary = json.load(f)
    r = chord.load(elastica).run(progress=False)
    # the elastica from one quartic splits twice, both geometric (docs/geometric-refinement.md)
    assert summary["subdivisions_by_reason"] == {"geometric": summary["subdivisions"]}
    assert r.summary["subdivisions_by_reason"] == summary["subdivisions_by_reason"]
    assert r.summary["subdivisions"] == summary["subdivisions"] >= 1


def test_summary_lists_phases_cut_short_as_summary_json(work):
    # Lee's frame: load control ends at the limit point (level 3 fails) and hands over to
    # automatic control (thesis 7.3.1.2): the run completes, one phase cut short.
    lee = os.path.join(ROOT, "configs", "lee_frame_5.yaml")
    assert cli_run(lee, work / "cli") == 0
    with open(work / "cli" / "summary.json") as f:
        summary = json.load(f)
    r = chord.load(lee).run(progress=False)
    assert summary["status"] == r.summary["status"] == "completed"
    assert len(summary["phases_cut_short"]) == 1
    assert summary["phases_cut_short"][0].startswith("phase 1 (load control) terminated")
    assert r.summary["phases_cut_short"] == summary["phases_cut_short"]
    assert r.summary["message"] == summary["message"]
