"""Scripted controllers with no learning, SB3-style, so that a table shows what learning adds.

They follow SB3's interface (``cls(policy, env, **kwargs)``, ``learn``, ``predict``,
``save``, ``load``) so that ``train``, ``evaluate`` and ``reproduce`` treat them as
any agent; ``learn`` only counts steps. What they need to know of the robot they
read from the env once, at construction, and keep in the saved file.
"""

import json
import zipfile
from pathlib import Path

import numpy as np
from gymnasium import spaces


class ScriptedController:
    """Base of the scripted controllers: saving, loading and an SB3-like ``predict``.

    :param policy: ignored (SB3's signature); scripted controllers have no network.
    :param env: the env (or VecEnv) whose robot it drives; None only when loading.
    :param kwargs: the controller's gains (see each subclass).
    """

    supported_action_spaces = (spaces.Box,)
    gains: dict[str, float] = {}

    def __init__(self, policy=None, env=None, seed=None, verbose=0, device="cpu",
                 tensorboard_log=None, _settings: dict | None = None, **gains) -> None:  # fmt: skip
        unknown = set(gains) - set(self.gains)
        if unknown:
            raise ValueError(f"{type(self).__name__}: unknown gain(s) {sorted(unknown)}")
        self.settings = dict(_settings) if _settings else self.read_env(env)
        self.settings.update({**self.gains, **gains} if not _settings else gains)
        self.num_timesteps = 0
        self.env = env

    @staticmethod
    def _attr(env, name: str):
        if hasattr(env, "get_attr"):  # a VecEnv
            return env.get_attr(name, indices=[0])[0]
        return getattr(env.unwrapped, name)

    def read_env(self, env) -> dict:
        """What the controller needs to know of the env's robot, as plain numbers."""
        raise NotImplementedError

    def act(self, obs: np.ndarray) -> np.ndarray:
        """Actions for a batch of observations (n, obs_dim)."""
        raise NotImplementedError

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(observation, dtype=float)
        single = obs.ndim == 1
        actions = self.act(obs[None] if single else obs).astype(np.float32)
        return (actions[0] if single else actions), state

    def learn(self, total_timesteps: int, reset_num_timesteps: bool = True, **_):
        """Nothing to learn: the step count moves on so that logs stay consistent."""
        self.num_timesteps = (0 if reset_num_timesteps else self.num_timesteps) + total_timesteps
        return self

    def set_random_seed(self, seed: int | None = None) -> None:
        pass

    def save(self, path) -> None:
        path = Path(path)
        if path.suffix != ".zip":
            path = path.with_suffix(".zip")
        with zipfile.ZipFile(path, "w") as z:
            z.writestr("settings.json", json.dumps({"class": type(self).__name__, **self.settings}))

    @classmethod
    def load(cls, path, env=None, device="cpu", **kwargs) -> "ScriptedController":
        with zipfile.ZipFile(path) as z:
            settings = json.loads(z.read("settings.json"))
        if settings.pop("class") != cls.__name__:
            raise ValueError(f"{path} was saved by another controller than {cls.__name__}")
        return cls(env=env, _settings=settings)


class PotentialField(ScriptedController):
    """A potential-field controller for a differential-drive robot with range sensors.

    The goal attracts with a unit vector along its bearing; each sonar reading r
    below ``influence`` repels along its beam with k_rep (1/r - 1/influence), plus a
    ``swirl`` share of that turned 90 degrees towards the goal's side (so that the
    robot slides round an obstacle instead of stopping in front of it). The robot
    turns towards the sum at gain ``k_turn`` and slows when it must turn or an
    obstacle is ahead. Reads: sonar / range, goal distance, bearing / pi, v, w.

    :param k_rep: repulsion gain [m].
    :param influence: range within which obstacles repel [m].
    :param swirl: share of the repulsion turned sideways.
    :param k_turn: turning rate per radian of heading error [1/s].
    :param slow_down: obstacles ahead closer than this slow the robot [m].
    """

    gains = {"k_rep": 0.25, "influence": 0.8, "swirl": 0.6, "k_turn": 4.0, "slow_down": 0.5}

    def read_env(self, env) -> dict:
        if env is None:
            raise ValueError("PotentialField needs the env to read its robot from")
        robot, params = self._attr(env, "robot"), self._attr(env, "params")
        return {
            "sensor_angles": [float(a) for a in self._attr(env, "sensor_angles")],
            "sonar_range": float(params.sonar_range),
            "wheel_radius": robot.wheel_radius,
            "track": robot.track,
            "wheel_speed_range": list(robot.wheel_speed_range),
            "v_max": robot.v_max,
            "w_max": robot.w_max,
        }

    def act(self, obs: np.ndarray) -> np.ndarray:
        s = self.settings
        angles = np.asarray(s["sensor_angles"])
        n = len(angles)
        ranges = np.maximum(obs[:, :n] * s["sonar_range"], 1e-3)
        bearing = obs[:, n + 1] * np.pi
        force = np.stack([np.cos(bearing), np.sin(bearing)], axis=1)
        push = np.where(ranges < s["influence"], s["k_rep"] * (1 / ranges - 1 / s["influence"]), 0)
        beams = np.stack([np.cos(angles), np.sin(angles)], axis=1)
        repulsion = -push @ beams
        side = np.where(bearing >= 0, 1.0, -1.0)[:, None]
        swirl = s["swirl"] * side * np.stack([-repulsion[:, 1], repulsion[:, 0]], axis=1)
        total = force + repulsion + swirl
        error = np.arctan2(total[:, 1], total[:, 0])
        front = ranges[:, np.abs(angles) < np.radians(35)].min(axis=1)
        w = np.clip(s["k_turn"] * error, -s["w_max"], s["w_max"])
        v = s["v_max"] * np.clip(np.cos(error), 0, 1) * np.clip(front / s["slow_down"], 0.2, 1)
        lo, hi = s["wheel_speed_range"]
        half = w * s["track"] / 2
        left = np.clip((v - half) / s["wheel_radius"], lo, hi)
        right = np.clip((v + half) / s["wheel_radius"], lo, hi)
        return np.stack([2 * (left - lo) / (hi - lo) - 1, 2 * (right - lo) / (hi - lo) - 1], axis=1)
