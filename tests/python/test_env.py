"""snakesim.Env: the Gymnasium API shape (reset -> obs, info; step -> obs, reward, terminated, truncated, info)."""
import math

import numpy
import pytest

import snakesim


def test_torque_env_api():
    env = snakesim.Env("case1_sine_truth", action="torque", episode_seconds=0.05)
    n = env.sim.n
    assert env.action_space.shape == (n - 1,) and env.observation_space.shape == (2 * (n + 2) + 3,)
    obs, info = env.reset(seed=3)
    assert isinstance(obs, numpy.ndarray) and obs.shape == env.observation_space.shape
    assert isinstance(info, dict) and info["t"] == 0.0
    numpy.testing.assert_array_equal(obs[: 2 * (n + 2)], env.sim.state())
    numpy.testing.assert_array_equal(obs[2 * (n + 2):], env.sim.reference())
    steps, truncated = 0, False
    while not truncated:
        a = env.action_space.sample(numpy.random.default_rng(steps)) if hasattr(env.action_space, "low") else None
        assert env.action_space.contains(a)
        obs, reward, terminated, truncated, info = env.step(a)
        steps += 1
        assert obs.shape == env.observation_space.shape
        assert isinstance(reward, float) and math.isfinite(reward) and reward <= 0.0
        assert terminated is False and isinstance(truncated, bool)
        numpy.testing.assert_allclose(env.sim.torque(commanded=True), a)
    assert steps == 50 and info["t"] == pytest.approx(0.05)
    assert reward == pytest.approx(-(info["err_pos"] + 0.1 * abs(info["err_theta"])))


def test_actions_are_clipped_to_the_space():
    env = snakesim.Env("case1_sine_truth", action="torque", max_torque=0.5)
    env.reset()
    env.step(numpy.full(9, 7.0))
    numpy.testing.assert_array_equal(env.sim.torque(commanded=True), numpy.full(9, 0.5))
    with pytest.raises(ValueError):
        env.step(numpy.zeros(4))


def test_velocity_env_steers_the_operator_reference():
    env = snakesim.Env("default", action="velocity", steps_per_action=10)
    obs, _ = env.reset()
    head = env.sim.state()[:3]
    numpy.testing.assert_allclose(obs[-3:], head, atol=1e-15)  # the reference restarts at the head
    for _ in range(100):  # 1 s at u = 0.1 m/s, omega = 0
        obs, reward, terminated, truncated, info = env.step([0.1, 0.0])
    assert env.sim.t == pytest.approx(1.0)
    assert math.hypot(obs[-3] - head[0], obs[-2] - head[1]) == pytest.approx(0.1, rel=1e-9)
    assert not terminated and not truncated
    assert env.sim.controller == "cost_descent"
    with pytest.raises(ValueError, match="cost_descent"):
        snakesim.Env("gait", action="velocity")


def test_seed_repeats_an_episode_with_noise():
    env = snakesim.Env("case1_sine", action="torque", observe="estimate")  # EKF with the paper's noise

    def episode(seed):
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for _ in range(20):
            out.append(env.step(numpy.zeros(9))[0])
        return numpy.array(out)

    a, b, c = episode(1), episode(1), episode(2)
    numpy.testing.assert_array_equal(a, b)
    assert not numpy.array_equal(a, c)
    assert env.sim.metrics()["seed"] == 2


def test_divergence_terminates():
    env = snakesim.Env("case1_sine_truth", action="torque", max_torque=1e6)
    env.reset()
    for _ in range(5000):
        obs, reward, terminated, truncated, info = env.step(numpy.full(9, 1e6))
        if terminated:
            break
    assert terminated and not truncated and reward == -1000.0 and info["divergence"]


def test_bad_arguments():
    with pytest.raises(ValueError, match="action"):
        snakesim.Env("default", action="position")
    with pytest.raises(ValueError, match="observe"):
        snakesim.Env("default", observe="pixels")
    with pytest.raises(snakesim.InputError, match="no such scenario"):
        snakesim.Env("nope")


def test_wrap_angle_is_the_cpp_one():
    """snakesim.wrap_angle is sim/angles.h's WrapAngle: (-pi, pi], pi itself kept, -pi sent to pi."""
    assert snakesim.wrap_angle(math.pi) == math.pi
    assert snakesim.wrap_angle(-math.pi) == math.pi
    assert snakesim.wrap_angle(1.5 * math.pi) == pytest.approx(-0.5 * math.pi, abs=1e-15)
    assert snakesim.wrap_angle(-7.0) == pytest.approx(-7.0 + 2 * math.pi, abs=1e-15)
    for a in numpy.linspace(-20.0, 20.0, 101):
        w = snakesim.wrap_angle(float(a))
        assert -math.pi < w <= math.pi
        assert math.cos(w) == pytest.approx(math.cos(a), abs=1e-12)
