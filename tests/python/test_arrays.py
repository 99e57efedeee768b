"""Simulation's arrays (numpy shapes, what they hold, when) and its requests (joints, gains, reference)."""
import math

import numpy
import pytest

import snakesim


@pytest.fixture
def sim():
    return snakesim.Simulation("case1_sine_truth")


def test_shapes_and_types(sim):
    n = sim.n
    assert n == 10 and sim.control_dt == 0.001 and sim.t == 0.0 and sim.steps == 0
    for a, shape in [(sim.state(), (2 * (n + 2),)), (sim.estimate(), (2 * (n + 2),)), (sim.reference(), (3,)),
                     (sim.torque(), (n - 1,)), (sim.torque(commanded=True), (n - 1,))]:
        assert isinstance(a, numpy.ndarray) and a.dtype == numpy.float64 and a.shape == shape
    assert sim.failed().dtype == numpy.bool_ and sim.failed().shape == (n - 1,)
    # Before the first step: the initial state (the estimate starts there too), no torque yet.
    numpy.testing.assert_array_equal(sim.estimate(), sim.state())
    numpy.testing.assert_array_equal(sim.torque(), numpy.zeros(n - 1))
    assert sim.state()[2] == pytest.approx(math.pi + math.pi / 6)  # theta_1 of the file
    assert sim.step() and sim.steps == 1 and sim.t == 0.001
    assert numpy.linalg.norm(sim.torque()) > 0


def test_arrays_are_copies(sim):
    x = sim.state()
    x[:] = 0.0
    assert sim.state()[2] != 0.0
    sim.step()
    assert x[2] == 0.0


def test_run_record_has_one_row_per_step_and_stops_at_the_clis_step(sim):
    trace = sim.run(0.25, record=True)
    assert sim.steps == 250 and math.isclose(sim.t, 0.25)
    assert all(v.shape == (250,) for v in trace.values())
    numpy.testing.assert_array_equal(trace["t"], numpy.arange(250) * 0.001)
    assert sim.run(0.0) is None and sim.steps == 250
    with pytest.raises(ValueError, match="duration"):
        sim.run(-1.0)


def test_fail_and_repair_joint(sim):
    sim.run(0.1)
    sim.fail_joint(3)
    assert sim.failed()[2] and sim.failed().sum() == 1  # pending requests count
    trace = sim.run(0.05, record=True)
    assert numpy.all(trace["failed_3"] == 1.0) and numpy.all(trace["tau_3"] == 0.0)
    assert numpy.all(trace["tau_cmd_3"] == 0.0) and numpy.any(trace["tau_2"] != 0.0)
    sim.repair_joint(3)
    trace = sim.run(0.05, record=True)
    assert numpy.all(trace["failed_3"] == 0.0) and numpy.any(trace["tau_3"] != 0.0)
    assert sim.metrics()["failed_joints"] == [3]
    for bad in (0, 10, -1):
        with pytest.raises(IndexError, match=r"joints are numbered 1 to 9"):
            sim.fail_joint(bad)


def test_set_gains_through_the_file_reader(sim):
    g = sim.gains()
    numpy.testing.assert_array_equal(g["K_w1"], [2.0, 2.0, 3.0])
    assert g["torque_limit"] == math.inf and g["alpha"] == pytest.approx(math.pi / 6)
    sim.set_gains(K_w1=[1.0, 1.0, 1.5], torque_limit=0.05, T=2.0)
    g = sim.gains()
    numpy.testing.assert_array_equal(g["K_w1"], [1.0, 1.0, 1.5])
    assert (g["torque_limit"], g["T"]) == (0.05, 2.0)
    numpy.testing.assert_array_equal(g["K_w2"], [400.0, 400.0, 45.0])  # unset: kept
    trace = sim.run(0.2, record=True)
    taus = numpy.array([trace[f"tau_cmd_{i}"] for i in range(1, 10)])
    assert numpy.abs(taus).max() == pytest.approx(0.05)  # the limit binds
    sim.set_gains(torque_limit=math.inf)
    assert sim.gains()["torque_limit"] == math.inf
    with pytest.raises(snakesim.InputError, match=r"controller.gains.K_w1"):
        sim.set_gains(K_w1=[1.0, 2.0])
    with pytest.raises(snakesim.InputError, match=r"controller.serpenoid.alpha"):
        sim.set_gains(alpha=4.0)
    assert sim.gains()["alpha"] == pytest.approx(math.pi / 6)  # a rejected call changes nothing
    with pytest.raises(TypeError):
        sim.set_gains(period=0.01)
    with pytest.raises(snakesim.InputError, match="gait"):
        snakesim.Simulation("gait").set_gains(K_w1=[1.0, 1.0, 1.0])
    # The failure-aware variant takes live gains, as in the window (one validator: Session::set_gains).
    doc = snakesim.load_scenario("case1_sine_truth")
    doc["controller"]["type"] = "cost_descent_adaptive"
    adaptive = snakesim.Simulation(doc)
    adaptive.set_gains(K_w2=[300.0, 300.0, 40.0])
    numpy.testing.assert_array_equal(adaptive.gains()["K_w2"], [300.0, 300.0, 40.0])
    with pytest.raises(snakesim.InputError, match=r"controller.gains.K_w1\[0\] = -1: must be a finite number >= 0"):
        adaptive.set_gains(K_w1=[-1.0, 2.0, 3.0])


def test_gains_change_the_run_as_a_scenario_file_would():
    doc = snakesim.load_scenario("case1_sine_truth")
    doc["controller"]["gains"]["K_w2"] = [200.0, 200.0, 30.0]
    from_file = snakesim.Simulation(doc)
    live = snakesim.Simulation("case1_sine_truth")
    live.set_gains(K_w2=[200.0, 200.0, 30.0])
    from_file.run(0.5)
    live.run(0.5)
    numpy.testing.assert_array_equal(live.state(), from_file.state())


def test_operator_command_and_target(sim):
    sim.run(0.5)
    head = sim.state()[:3]
    sim.set_operator_command(0.1, 0.2)
    numpy.testing.assert_allclose(sim.reference(), head, atol=1e-15)  # restarted at the head
    sim.run(1.0)
    w = sim.reference()
    # A unicycle at u = 0.1 m/s, omega = 0.2 rad/s for 1 s: heading +0.2, chord 2 (u/omega) sin(0.1).
    assert w[2] - head[2] == pytest.approx(0.2, abs=1e-9)
    assert math.hypot(w[0] - head[0], w[1] - head[1]) == pytest.approx(2 * 0.5 * math.sin(0.1), rel=1e-9)
    sim.set_target(10.0, 10.0)
    sim.run(0.1)
    assert sim.reference()[2] != pytest.approx(w[2] + 0.02, abs=1e-6)


def test_reset_starts_again(sim):
    x0 = sim.state()
    sim.set_gains(K_w1=[1.0, 1.0, 1.0])
    sim.fail_joint(2)
    sim.run(0.3)
    sim.reset()
    assert sim.t == 0.0 and sim.steps == 0 and not sim.failed().any()
    numpy.testing.assert_array_equal(sim.state(), x0)
    numpy.testing.assert_array_equal(sim.gains()["K_w1"], [1.0, 1.0, 1.0])  # live gains stay, as in the app
    # Case 2's own failure (joint 5 from t = 0) comes back with a reset.
    case2 = snakesim.Simulation("case2_right_turn_truth")
    case2.repair_joint(5)
    case2.step()
    assert not case2.failed()[4]
    case2.reset()
    case2.step()
    assert case2.failed()[4]


def test_external_torque(tmp_path):
    sim = snakesim.Simulation("case1_sine_truth", controller="external")
    assert sim.controller == "external_torque"
    tau = numpy.linspace(-0.2, 0.2, 9)
    sim.set_torque(tau)
    sim.step()
    numpy.testing.assert_array_equal(sim.torque(commanded=True), tau)
    numpy.testing.assert_allclose(sim.torque(), tau, atol=1e-12)  # torque actuation, no noise
    sim.fail_joint(1)
    sim.step()
    assert sim.torque()[0] == 0.0 and sim.torque()[1] == tau[1]
    sim.reset()  # the external controller survives a reset
    sim.step()
    assert sim.controller == "external_torque" and sim.torque()[1] == tau[1]
    with pytest.raises(ValueError, match="expected n - 1 = 9"):
        sim.set_torque(numpy.zeros(3))
    with pytest.raises(snakesim.InputError, match="controller='external'"):
        snakesim.Simulation("case1_sine_truth").set_torque(tau)
    with pytest.raises(snakesim.InputError, match="set_torque"):
        sim.set_gains(K_w1=[1.0, 1.0, 1.0])
    with pytest.raises(snakesim.InputError, match="controller = 'nope'"):
        snakesim.Simulation("default", controller="nope")


def test_divergence_is_reported_not_raised():
    doc = snakesim.load_scenario("case1_sine_truth")
    sim = snakesim.Simulation(doc, controller="external")
    sim.set_torque(numpy.full(9, 1e6))
    sim.run(5.0)
    assert sim.diverged and not sim.step()
    assert "at t =" in sim.divergence and sim.t < 5.0
    assert sim.metrics()["diverged"] is True
