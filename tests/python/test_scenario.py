"""load_scenario -> dict -> Simulation: the file's JSON document, checked by the file reader, round trip."""
import copy
import json

import numpy
import pytest

import snakesim


def test_load_scenario_is_the_files_json_document():
    path = snakesim.scenario_path("case1_sine_truth")
    with open(path) as f:
        file_doc = json.load(f)
    doc = snakesim.load_scenario("case1_sine_truth")
    assert doc == file_doc and list(doc) == list(file_doc)  # the file's keys, in its order
    assert list(snakesim.Simulation("case1_sine_truth").scenario) == list(file_doc)
    assert snakesim.load_scenario(path) == snakesim.load_scenario("case1_sine_truth")
    assert "case1_sine_truth" in snakesim.list_scenarios() or "paper/case1_sine_truth" in snakesim.list_scenarios()


def test_unknown_scenario_names_the_known_ones():
    with pytest.raises(snakesim.InputError, match=r"no_such_case: no such scenario.*default"):
        snakesim.load_scenario("no_such_case")


def test_changed_dict_round_trips_into_the_simulation():
    doc = snakesim.load_scenario("case1_sine_truth")
    doc["robot"]["n"] = 6
    doc["controller"]["gains"]["K_phi"] = [10.0, 20.0, 20.0, 20.0, 20.0]
    doc["reference"]["vx"] = 0.08
    sim = snakesim.Simulation(doc)
    assert sim.n == 6
    assert sim.state().shape == (16,)
    assert sim.scenario == doc  # the document it was given, kept as is
    numpy.testing.assert_array_equal(sim.gains()["K_phi"], [10.0, 20.0, 20.0, 20.0, 20.0])
    # The changed reference speed is the one simulated: the sine of eq. 17 at v_x = 0.08 moves x^r by -v_x t.
    sim.run(1.0)
    assert sim.reference()[0] == pytest.approx(-0.08 * sim.t, rel=1e-12)
    # The document goes back into a dict with the same content (a copy, not the object given).
    again = sim.scenario
    again["robot"]["n"] = 3
    assert sim.scenario["robot"]["n"] == 6


def test_unknown_key_raises_the_file_readers_message_naming_the_key():
    doc = snakesim.load_scenario("default")
    doc["robot"]["mas"] = 0.2
    with pytest.raises(snakesim.InputError, match=r"<dict>: unknown key 'robot.mas' \(did you mean 'robot.mass'\?\)"):
        snakesim.Simulation(doc)
    with pytest.raises(ValueError):  # InputError is a ValueError
        snakesim.Simulation(doc, source="mine.json")
    with pytest.raises(snakesim.InputError, match=r"^mine.json: unknown key 'robot.mas'"):
        snakesim.check_scenario(doc, source="mine.json")


def test_bad_value_names_key_and_value():
    doc = snakesim.load_scenario("default")
    doc["robot"]["n"] = 1
    with pytest.raises(snakesim.InputError, match=r"robot.n = 1: must be an integer from 2"):
        snakesim.Simulation(doc)
    doc["robot"]["n"] = 10
    doc["plant"]["dt"] = float("nan")
    with pytest.raises(snakesim.InputError, match=r"plant.dt"):
        snakesim.Simulation(doc)


def test_values_that_json_cannot_hold_are_type_errors_naming_the_key():
    doc = snakesim.load_scenario("default")
    doc["robot"]["n"] = object()
    with pytest.raises(TypeError, match=r"scenario key 'robot.n': a value of type object is not a JSON value"):
        snakesim.Simulation(doc)
    doc = snakesim.load_scenario("default")
    doc["robot"] = {1: 2}
    with pytest.raises(TypeError, match=r"keys must be strings"):
        snakesim.Simulation(doc)
    with pytest.raises(TypeError, match=r"expected a dict"):
        snakesim.Simulation(42)


def test_numpy_values_and_tuples_are_json_values():
    doc = snakesim.load_scenario("case1_sine_truth")
    doc["robot"]["n"] = numpy.int64(10)
    doc["controller"]["gains"]["K_w1"] = numpy.array([2.0, 2.0, 3.0])
    doc["controller"]["gains"]["K_w2"] = (400.0, 400.0, 45.0)
    doc["plant"]["box2d"] = {"joint_limits": numpy.bool_(False)}
    sim = snakesim.Simulation(doc)
    assert sim.n == 10
    ref = snakesim.Simulation("case1_sine_truth")
    sim.run(0.2)
    ref.run(0.2)
    numpy.testing.assert_array_equal(sim.state(), ref.state())


def test_a_dict_without_name_is_named_by_its_source():
    doc = copy.deepcopy(snakesim.load_scenario("default"))
    del doc["name"]
    assert snakesim.Simulation(doc).metrics()["scenario"] == "<dict>"
    m = snakesim.Simulation(doc, source="studies/mine.json").metrics()
    assert (m["scenario"], m["source"]) == ("mine", "studies/mine.json")
