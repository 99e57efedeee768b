"""snakesim.Env: a Gymnasium-shaped environment for learning-based controllers (gymnasium not required).

    env = snakesim.Env("case1_sine_truth", action="torque")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Actions ("action="):
  "torque":   the n-1 joint torques [N m], clipped to +-max_torque; they replace the scenario's controller
              (Simulation(controller="external")), failed joints stay passive and the scenario's torque noise
              is added, as to any controller's command.
  "velocity": an operator velocity command [u (m/s), omega (rad/s)], clipped to [0, max_speed] x
              [-max_turn_rate, max_turn_rate]; the scenario's controller (cost_descent) tracks the operator
              reference it drives, which reset() restarts at the head.
Observation: [q, qdot] (the true state at t, or with observe="estimate" the estimate of the last control
step), then the head reference w^r(t) = [x^r, y^r, theta^r]: 2(n+2) + 3 numbers.
Reward (default): -(|p_h - p^r| + 0.1 |wrap(theta_1 - theta^r)|) at the new t; reward=callable(sim) replaces it.
terminated: the run diverged (reward -1000); truncated: episode_seconds (default the scenario's duration) reached.
Each step() takes steps_per_action control steps with the action held.
"""
import copy
import math
import os

import numpy

from . import _snakesim


class Box:
    """A box of real vectors, the shape of gymnasium.spaces.Box (used when gymnasium is not installed)."""

    def __init__(self, low, high, dtype=numpy.float64):
        self.low = numpy.asarray(low, dtype=dtype)
        self.high = numpy.asarray(high, dtype=dtype)
        self.shape = self.low.shape
        self.dtype = numpy.dtype(dtype)

    def sample(self, rng=None):
        rng = numpy.random.default_rng() if rng is None else rng
        finite = numpy.isfinite(self.low) & numpy.isfinite(self.high)
        x = rng.standard_normal(self.shape)
        x[finite] = rng.uniform(self.low[finite], self.high[finite])
        return x.astype(self.dtype)

    def contains(self, x):
        x = numpy.asarray(x)
        return x.shape == self.shape and bool(numpy.all(x >= self.low) and numpy.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


def _box(low, high):
    try:
        import gymnasium.spaces

        return gymnasium.spaces.Box(numpy.asarray(low, dtype=numpy.float64), numpy.asarray(high, dtype=numpy.float64),
                                    dtype=numpy.float64)
    except ImportError:
        return Box(low, high)


def tracking_reward(sim):
    """-(|p_h - p^r| + 0.1 |wrap(theta_1 - theta^r)|) at sim.t."""
    x = sim.state()
    w = sim.reference()
    return -(math.hypot(x[0] - w[0], x[1] - w[1]) + 0.1 * abs(_snakesim.wrap_angle(x[2] - w[2])))


class Env:
    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario="default", action="torque", observe="state", steps_per_action=1,
                 episode_seconds=None, max_torque=3.0, max_speed=0.2, max_turn_rate=0.5, reward=None, source=None):
        if action not in ("torque", "velocity"):
            raise ValueError(f"action = {action!r}: must be 'torque' or 'velocity'")
        if observe not in ("state", "estimate"):
            raise ValueError(f"observe = {observe!r}: must be 'state' or 'estimate'")
        if int(steps_per_action) < 1:
            raise ValueError(f"steps_per_action = {steps_per_action}: must be >= 1")
        if isinstance(scenario, dict):
            self._doc = copy.deepcopy(scenario)
            self._source = source or "<dict>"
        else:
            self._source = source or _snakesim.scenario_path(os.fspath(scenario))
            self._doc = _snakesim.load_scenario(self._source)
        self.action_mode = action
        self.observe = observe
        self.steps_per_action = int(steps_per_action)
        self.reward_fn = reward or tracking_reward
        self.sim = self._make()  # checks the scenario now
        if action == "velocity" and self._doc.get("controller", {}).get("type") != "cost_descent":
            raise ValueError(f"{self._source}: action='velocity' needs controller.type = 'cost_descent' (the gait "
                             "controller does not track the reference)")
        self.episode_seconds = float(self._doc.get("duration", 20.0) if episode_seconds is None else episode_seconds)
        n = self.sim.n
        if action == "torque":
            self.action_space = _box([-max_torque] * (n - 1), [max_torque] * (n - 1))
        else:
            self.action_space = _box([0.0, -max_turn_rate], [max_speed, max_turn_rate])
        size = 2 * (n + 2) + 3
        self.observation_space = _box([-numpy.inf] * size, [numpy.inf] * size)
        self.np_random = numpy.random.default_rng()

    def _make(self):
        return _snakesim.Simulation(self._doc, source=self._source,
                                    controller="external" if self.action_mode == "torque" else "scenario")

    def _obs(self):
        eta = self.sim.state() if self.observe == "state" else self.sim.estimate()
        return numpy.concatenate([eta, self.sim.reference()])

    def _info(self):
        x = self.sim.state()
        w = self.sim.reference()
        return {"t": self.sim.t, "err_pos": math.hypot(x[0] - w[0], x[1] - w[1]), "err_theta": _snakesim.wrap_angle(x[2] - w[2]),
                "divergence": self.sim.divergence}

    def reset(self, *, seed=None, options=None):
        """A new run from t = 0: returns (observation, info). seed sets the scenario's noise seed."""
        if seed is not None:
            self._doc["seed"] = int(seed)
            self.np_random = numpy.random.default_rng(seed)
        self.sim = self._make()
        if self.action_mode == "velocity":
            self.sim.set_operator_command(0.0, 0.0, restart=True)
        return self._obs(), self._info()

    def step(self, action):
        """Applies the action for steps_per_action control steps: (obs, reward, terminated, truncated, info)."""
        a = numpy.asarray(action, dtype=numpy.float64).reshape(self.action_space.shape)
        a = numpy.clip(a, self.action_space.low, self.action_space.high)
        if self.action_mode == "torque":
            self.sim.set_torque(a)
        else:
            self.sim.set_operator_command(float(a[0]), float(a[1]))
        for _ in range(self.steps_per_action):
            if not self.sim.step():
                break
        terminated = self.sim.diverged
        truncated = not terminated and self.sim.t >= self.episode_seconds - 1e-9
        reward = float(self.reward_fn(self.sim)) if not terminated else -1e3
        return self._obs(), reward, terminated, truncated, self._info()

    def close(self):
        pass
