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
from numba import njit

from envs import collective_transport as ct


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
        repulsion = -(push[:, :, None] * beams).sum(1)  # row by row, as TransportField's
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


@njit(cache=True)
def _frontier_actions(obs: np.ndarray) -> np.ndarray:
    """Frontier greedy on (n, 4, rows, cols) grid images: each robot heads for the nearest
    uncovered cell it is closer to than any other robot (else the nearest uncovered),
    along a shortest path round the other robots."""
    n, _, rows, cols = obs.shape
    moves = np.array([[-1, 0], [1, 0], [0, -1], [0, 1]])  # actions 1-4: up, down, left, right
    actions = np.zeros(n, dtype=np.int64)
    for k in range(n):
        free = obs[k, 0] < 0.5
        robots = np.argwhere(obs[k, 1] + obs[k, 2] > 0.5)
        me = np.argwhere(obs[k, 1] > 0.5)[0]
        dist = np.full((len(robots), rows, cols), 1 << 20, dtype=np.int64)
        first = np.full((rows, cols), -1, dtype=np.int64)  # my first move towards each cell
        for j in range(len(robots)):  # breadth-first distances from every robot
            mine = robots[j, 0] == me[0] and robots[j, 1] == me[1]
            queue = np.empty((rows * cols, 2), dtype=np.int64)
            queue[0] = robots[j]
            dist[j, robots[j, 0], robots[j, 1]] = 0
            head, tail = 0, 1
            while head < tail:
                r, c = queue[head]
                head += 1
                for m in range(4):
                    rr, cc = r + moves[m, 0], c + moves[m, 1]
                    # my own paths go round the other robots, or two could block each other
                    if not (0 <= rr < rows and 0 <= cc < cols) or not free[rr, cc]:
                        continue
                    blocked = mine and obs[k, 2, rr, cc] > 0.5
                    if not blocked and dist[j, rr, cc] > dist[j, r, c] + 1:
                        dist[j, rr, cc] = dist[j, r, c] + 1
                        queue[tail, 0], queue[tail, 1] = rr, cc
                        tail += 1
                        if mine:
                            first[rr, cc] = m + 1 if dist[j, r, c] == 0 else first[r, c]
        j_me = 0
        for j in range(len(robots)):
            if robots[j, 0] == me[0] and robots[j, 1] == me[1]:
                j_me = j
        best, best_any, action, action_any = 1 << 20, 1 << 20, 0, 0
        for r in range(rows):
            for c in range(cols):
                d = dist[j_me, r, c]
                if not free[r, c] or obs[k, 3, r, c] > 0.5 or d <= 0 or d >= 1 << 20:
                    continue
                closest = True
                for j in range(len(robots)):
                    if j != j_me and dist[j, r, c] < d:
                        closest = False
                if closest and d < best:
                    best, action = d, first[r, c]
                if d < best_any:
                    best_any, action_any = d, first[r, c]
        chosen = action if best < 1 << 20 else action_any
        if chosen > 0:  # a cell another robot may enter too: the robot first in (row, col) goes
            tr, tc = me[0] + moves[chosen - 1, 0], me[1] + moves[chosen - 1, 1]
            for j in range(len(robots)):
                rj, cj = robots[j, 0], robots[j, 1]
                near = abs(rj - tr) + abs(cj - tc) == 1 and not (rj == me[0] and cj == me[1])
                if near and (rj < me[0] or (rj == me[0] and cj < me[1])):
                    chosen = 0
        actions[k] = chosen
    return actions


class FrontierGreedy(ScriptedController):
    """Grid coverage without learning: each robot walks (breadth-first) to the nearest
    uncovered cell that no other robot is nearer to, else to the nearest uncovered cell;
    where another robot could enter the same cell, the one first in (row, column) order
    goes and the others wait. Reads only the 4-channel grid image."""

    supported_action_spaces = (spaces.Discrete,)
    gains: dict[str, float] = {}

    def read_env(self, env) -> dict:
        return {}

    def act(self, obs: np.ndarray) -> np.ndarray:
        return _frontier_actions(np.ascontiguousarray(obs, dtype=np.float32))

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(observation, dtype=np.float32)
        single = obs.ndim == 3
        actions = self.act(obs[None] if single else obs)
        return (actions[0] if single else actions), state


class TransportField(ScriptedController):
    """Collective transport without learning: every robot steers its wheels towards the speed
    its share of a potential field asks of it. The field is the goal's pull (a unit vector
    along the goal's bearing in the robot's frame) plus a push away from each proximity
    reading closer than ``influence``; a robot's wheels aim at ``v_max`` times the field's
    component along its heading, one increment a tick, so the team drives the object along
    the field without turning it. It is trapped by the V, as potential fields are.
    Reads the env's observation only (goal and object angles, wheel speeds, proximity);
    rays within 60 degrees of the object's bearing, which see the object, are ignored.

    :param k_rep: push per metre inside ``influence``.
    :param influence: proximity range within which obstacles push [m].
    """

    supported_action_spaces = (spaces.Discrete, spaces.MultiDiscrete)
    gains = {"k_rep": 1.5, "influence": 0.6}

    def read_env(self, env) -> dict:
        if env is None:
            raise ValueError("TransportField needs the env to read its sensors from")
        params = self._attr(env, "params")
        return {
            "n_proximity": int(params.n_proximity),
            "proximity_range": float(params.proximity_range),
            "multi_discrete": isinstance(self._attr(env, "_action_space"), spaces.MultiDiscrete),
        }

    def act(self, obs: np.ndarray) -> np.ndarray:
        s = self.settings
        n = s["n_proximity"]
        bearing = obs[:, ct.GOAL_ANGLE] * np.pi
        field = np.stack([np.cos(bearing), np.sin(bearing)], axis=1)
        ranges = obs[:, ct.PROXIMITY : ct.PROXIMITY + n] * s["proximity_range"]
        angles = 2 * np.pi * np.arange(n) / n
        push = np.where(ranges < s["influence"], s["k_rep"] * (s["influence"] - ranges), 0.0)
        towards_object = np.abs(
            np.angle(np.exp(1j * (angles[None] - obs[:, [ct.OBJECT_ANGLE]] * np.pi)))
        )
        push[towards_object < np.radians(60)] = 0.0  # these rays see the gripped object
        # a sum per row, not a matrix product: BLAS would round differently for other batch
        # sizes, and an episode's actions must not depend on which episodes share its batch
        field -= (push[:, :, None] * np.stack([np.cos(angles), np.sin(angles)], axis=1)).sum(1)
        target = np.clip(field[:, 0], -1.0, 1.0)  # along the heading, as a share of v_max
        steps = [np.where(w < target - 0.005, 2, np.where(w > target + 0.005, 0, 1))
                 for w in (obs[:, ct.WHEEL_LEFT], obs[:, ct.WHEEL_RIGHT])]  # fmt: skip
        motion = 3 * steps[0] + steps[1]
        if s["multi_discrete"]:
            return np.stack([motion, np.zeros_like(motion)], axis=1)
        return motion

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(observation, dtype=np.float32)
        single = obs.ndim == 1
        actions = self.act(obs[None] if single else obs)
        return (actions[0] if single else actions), state


class GreedyTargets(ScriptedController):
    """Scattered targets without learning: each robot drives straight for the nearest target
    not yet reached (the slides' state: targets' relative positions and reached flags),
    blind to obstacles and to the other robots' choices.

    :param n_targets: targets in the state.
    :param n_beams: beams before them in the state.
    """

    supported_action_spaces = (spaces.Box,)
    gains: dict[str, float] = {}

    def read_env(self, env) -> dict:
        if env is None:
            raise ValueError("GreedyTargets needs the env to read its state layout from")
        params = self._attr(env, "params")
        return {"n_targets": int(params.n_targets), "n_beams": int(params.n_beams),
                "n_actions": int(self._attr(env, "_action_space").shape[0])}  # fmt: skip

    def act(self, obs: np.ndarray) -> np.ndarray:
        b, m = self.settings["n_beams"], self.settings["n_targets"]
        targets = obs[:, b : b + 3 * m].reshape(len(obs), m, 3)
        distance = np.where(
            targets[:, :, 2] > 0.5, np.inf, np.hypot(targets[:, :, 0], targets[:, :, 1])
        )
        nearest = targets[np.arange(len(obs)), distance.argmin(axis=1)]
        steer = np.clip(np.arctan2(nearest[:, 1], nearest[:, 0]) / (np.pi / 2), -1.0, 1.0)
        actions = np.zeros((len(obs), self.settings["n_actions"]))
        actions[:, 0] = steer
        return actions
