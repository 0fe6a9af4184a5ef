import dataclasses
import warnings

import numpy as np
import pytest
import yaml

from affordance.files import affordance_to_dict, load_affordance, save_affordance
from affordance.inference import AffordanceEvaluator
from affordance.interop import to_dot, write_xmlbif
from modelio import ModelFileError

warnings.filterwarnings("ignore", category=FutureWarning)


def evidence(tuples, i):
    return {v.name: tuples.Z[i, j] for j, v in enumerate(tuples.variables)}


def test_round_trip_gives_identical_answers(tmp_path, tea):
    tuples, _, test, learner = tea
    for k, aff in enumerate(learner.affordances_[:8]):
        path = tmp_path / f"{aff.name}.yaml"
        save_affordance(path, aff)
        back = load_affordance(path)
        assert back.actions == aff.actions and back.cluster == aff.cluster
        for i in test[:5]:
            assert np.array_equal(AffordanceEvaluator([back]).evaluate(evidence(tuples, i)),
                                  AffordanceEvaluator([aff]).evaluate(evidence(tuples, i)))
    context = dataclasses.replace(aff, variables=[dataclasses.replace(v, effect=False) if k == 0 else v
                                                  for k, v in enumerate(aff.variables)])
    save_affordance(tmp_path / "context.yaml", context)
    assert load_affordance(tmp_path / "context.yaml").variables == context.variables
    assert "effect: false" in (tmp_path / "context.yaml").read_text()
    assert "effect:" not in (tmp_path / f"{aff.name}.yaml").read_text()
    save_affordance(tmp_path / "a.json", learner.affordances_[0])
    assert load_affordance(tmp_path / "a.json").name == learner.affordances_[0].name


def test_editing_a_cpd_changes_the_answer(tmp_path, tea):
    tuples, _, _, learner = tea
    aff = next(a for a in learner.affordances_ if a.action == "grasp_teabag")
    i = tuples.labels.index("grasp_teabag")
    path = tmp_path / "grasp.yaml"
    save_affordance(path, aff)
    before = AffordanceEvaluator([load_affordance(path)]).evaluate(evidence(tuples, i))[0]
    data = yaml.safe_load(path.read_text())
    data["cpds"]["teabag_contact"]["post"]["grasp_teabag"] = [[0.9, 0.1], [0.5, 0.5]]
    path.write_text(yaml.safe_dump(data))
    after = AffordanceEvaluator([load_affordance(path)]).evaluate(evidence(tuples, i))[0]
    assert after < 0.2 * before


def broken(data, how):
    cpds = data["cpds"]
    if how == "sum":
        cpds["teabag_contact"]["pre"] = [0.5, 0.6]
    elif how == "negative_std":
        cpds["teabag_distance"]["pre"]["std"] = -0.1
    elif how == "missing_node":
        del cpds["cup_weight"]
    elif how == "unknown_action":
        cpds["teabag_distance"]["post"]["fly"] = {"bias": 0.0, "std": 1.0}
    elif how == "structure":
        data["structure"] = data["structure"][1:]
    elif how == "state":
        cpds["teabag_contact"]["postcondition"][data["action"]] = 7
    elif how == "interval":
        cpds["cup_distance"]["postcondition"][data["action"]] = [0.3, 0.1]
    elif how == "kind":
        data["variables"][0]["kind"] = "fuzzy"
    elif how == "effect":
        data["variables"][0]["effect"] = "no"
    return data


@pytest.mark.parametrize("how, field", [
    ("sum", "cpds.teabag_contact.pre"),
    ("negative_std", "cpds.teabag_distance.pre.std"),
    ("missing_node", "cpds.cup_weight"),
    ("unknown_action", "cpds.teabag_distance.post"),
    ("structure", "structure"),
    ("state", "cpds.teabag_contact.postcondition"),
    ("interval", "cpds.cup_distance.postcondition"),
    ("kind", "variables[0].kind"),
    ("effect", "variables[0].effect"),
])
def test_malformed_files_name_file_and_field(tmp_path, tea, how, field):
    data = broken(affordance_to_dict(tea[3].affordances_[0]), how)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ModelFileError) as info:
        load_affordance(path)
    assert info.value.field is not None and info.value.field.startswith(field)
    assert str(path) in str(info.value)


def test_xmlbif_round_trip_and_dot(tmp_path, tea):
    from pgmpy.readwrite import XMLBIFReader

    aff = tea[3].affordances_[2]
    write_xmlbif(tmp_path / "aff.xml", aff)
    model = XMLBIFReader(str(tmp_path / "aff.xml")).get_model()
    n_discrete = sum(v.discrete for v in aff.variables)
    assert len(model.nodes()) == 3 * n_discrete + 1
    cpd = model.get_cpds("Z_teabag_contact")
    assert np.allclose(cpd.values, aff.cpds["teabag_contact"].pre.values)
    dot = to_dot(aff)
    assert '"S_cup_distance" [shape=box, style=dashed]' in dot and '"a" -> "Y_hand_weight"' in dot


def test_per_state_error_rates_set_the_sensor_rows_and_survive_the_file(tmp_path):
    """P(S | Z = z) is right with 1 - e_z; the rates are written with the variable and read back."""
    from affordance.learning import AffordanceLearner
    from affordance.synthetic import tea_service_tuples
    from affordance.tuples import TupleSet

    tuples, _ = tea_service_tuples(4, 3, seed=1)
    name = next(v.name for v in tuples.variables if v.discrete and len(v.states) == 2)
    variables = [dataclasses.replace(v, state_noise=(0.01, 0.2)) if v.name == name else v for v in tuples.variables]
    tuples = TupleSet(variables, tuples.Z, tuples.Y, tuples.labels)
    aff = AffordanceLearner().fit(tuples).affordances_[0]
    assert np.allclose(aff.cpds[name].sensor.values, [[0.99, 0.01], [0.2, 0.8]])
    save_affordance(tmp_path / "a.yaml", aff)
    back = load_affordance(tmp_path / "a.yaml")
    assert next(v for v in back.variables if v.name == name).state_noise == (0.01, 0.2)
    assert np.allclose(back.cpds[name].sensor.values, aff.cpds[name].sensor.values)
