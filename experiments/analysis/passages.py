"""Why the robots of the difficult map (Fig. 6.6) do not go round: routes, rewards and beams.

    python -m experiments.analysis.passages --env nav_circle4_difficult \
        --model results/trained_agents/ppo/nav_circle4_difficult_2/nav_circle4_difficult.zip

Issue 18 asks for a row that goes round through a passage, or the reason it cannot. The
map's four rooms are its quadrants, joined by passages in the walls on the centre lines
(``envs/core/maps/difficult.yaml``). The shipped agent plays seeded test episodes (the
table's seeds, deterministic actions, as the table does); for each robot, by where its goal
lies (its own room, an adjacent one, the opposite one), it measures:

- the outcome, and how far from its goal a robot that hit a wall stopped;
- the shortest route a robot of its radius can drive (a grid search over the free
  configuration space, cells of v_max's step), in steps against the episode's limit, and
  the goal distance the route gives up (the sum of its rises: what eq. 4.4 charges);
- the discounted return, by eqs. 4.2-4.6 with the experiment's weights and gamma, of two
  plans at v_max: drive straight at the goal until the first wall (then eq. 4.6's
  collision), or drive the shortest route (then eq. 4.2's arrival; a timeout if it is too
  long). Turning takes no step and the laser penalty (eq. 4.3) is left out of both;
- whether the robot's beams saw into another room (a beam ending beyond a wall, through a
  passage) at any step, and in the 5 steps before its end.

Written to ``results/tables/passages_<experiment>.md``.
"""

import sys
from pathlib import Path

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

import envs
from envs.core.sensors import clearance
from envs.core.units import DT
from experiments import cli
from experiments.agents import write_text_atomic
from experiments.evaluate import TEST_SEED, torch_threads
from experiments.paths import ROOT
from experiments.policy_memory import PolicyMemory

LOOKBACK = 5
RELATIONS = ("own room", "adjacent room", "opposite room")
"""Where a robot's goal lies, seen from its start: rooms are the map's quadrants."""


def room(points: np.ndarray, size: tuple[float, float]) -> np.ndarray:
    """The quadrant (0-3) of each point ``(..., 2)`` [m]."""
    return (points[..., 0] >= size[0] / 2).astype(int) + 2 * (points[..., 1] >= size[1] / 2)


def relation(start_room: int, goal_room: int) -> str:
    """Own, adjacent (one centre line between) or opposite room (both)."""
    return RELATIONS[bin(start_room ^ goal_room).count("1")]


class Routes:
    """Shortest collision-free routes on a grid of the walls' free configuration space.

    :param base: the raw navigation env (its map, robot and world: walls only are used).
    :param cell: the grid's cell [m]; v_max's step, so a route's cells are its steps.
    """

    def __init__(self, base, cell: float) -> None:
        w, h = base.map.size
        self.cell, self.size = cell, (w, h)
        nx, ny = int(round(w / cell)), int(round(h / cell))
        self.shape = (nx, ny)
        gx, gy = np.meshgrid(
            (np.arange(nx) + 0.5) * cell, (np.arange(ny) + 0.5) * cell, indexing="ij"
        )
        self.points = np.column_stack([gx.ravel(), gy.ravel()])
        segs, seg_owner, circles, circle_owner = base.world.sensing_scene(base.pose)
        walls, posts = seg_owner < 0, circle_owner < 0
        gap = clearance(
            self.points, segs[walls], seg_owner[walls], circles[posts], circle_owner[posts],
            np.full(len(self.points), -2, dtype=np.int64),
        )  # fmt: skip
        self.free = gap >= base.robot.bounding_radius
        index = np.arange(nx * ny).reshape(nx, ny)
        rows, cols, lengths = [], [], []
        for di, dj in ((1, 0), (0, 1), (1, 1), (1, -1)):  # 8-connected, each edge once
            j0, j1 = max(0, -dj), ny - max(0, dj)
            a, b = index[: nx - di, j0:j1].ravel(), index[di:, j0 + dj : j1 + dj].ravel()
            ok = self.free[a] & self.free[b]
            rows.append(a[ok]), cols.append(b[ok])
            lengths.append(np.full(ok.sum(), cell * np.hypot(di, dj)))
        n = nx * ny
        self.graph = coo_matrix(
            (np.concatenate(lengths), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n)
        ).tocsr()
        self._to_goal: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    def is_free(self, xy: np.ndarray) -> np.ndarray:
        """Whether the grid cell of each point ``(k, 2)`` [m] is free."""
        cells = np.clip((xy / self.cell).astype(int), 0, np.array(self.shape) - 1)
        return self.free[cells[:, 0] * self.shape[1] + cells[:, 1]]

    def nearest_free(self, xy: np.ndarray) -> int:
        d = np.linalg.norm(self.points - xy, axis=1)
        d[~self.free] = np.inf
        return int(np.argmin(d))

    def route(self, start: np.ndarray, goal: np.ndarray) -> np.ndarray:
        """The shortest route's cell centres from ``start`` to ``goal``, shape (k, 2) [m]."""
        g = self.nearest_free(goal)
        if g not in self._to_goal:
            self._to_goal[g] = dijkstra(
                self.graph, directed=False, indices=g, return_predecessors=True
            )
        dist, pred = self._to_goal[g]
        s = self.nearest_free(start)
        if not np.isfinite(dist[s]):
            raise ValueError(f"no route from {start} to {goal} on map {self.size}")
        path = [s]
        while path[-1] != g:
            path.append(int(pred[path[-1]]))
        return np.vstack([start, self.points[path], goal])


def resample(path: np.ndarray, step: float) -> np.ndarray:
    """Points every ``step`` metres along a polyline (its first point kept)."""
    along = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])
    at = np.arange(0.0, along[-1], step)[1:]
    return np.vstack(
        [path[:1], np.column_stack([np.interp(at, along, path[:, k]) for k in (0, 1)]), path[-1:]]
    )


def plan_return(
    points: np.ndarray, goal: np.ndarray, ends: str, weights: dict, gamma: float, max_steps: int
) -> float:
    """Discounted return of driving through ``points`` (one step apart), by eqs. 4.2-4.6.

    :param points: the robot's positions, start first [m].
    :param goal: its goal [m].
    :param ends: ``arrival`` (eq. 4.2's r_goal at the last point) or ``collision`` (eq. 4.6's
        -c_world there); a plan longer than ``max_steps`` ends in a timeout (reward 0).
    :param weights: ``r_goal, c_world, r_dir_max, r_dist_max`` and ``v_step`` [m].
    :param gamma: the discount.
    :param max_steps: the episode's step limit.
    """
    d = np.linalg.norm(points - goal, axis=1)
    gain = d[:-1] - d[1:]
    rewards = weights["r_dir_max"] * gain / weights["v_step"] + weights["r_dist_max"] * gain / d[0]
    rewards[-1] = weights["r_goal"] if ends == "arrival" else -weights["c_world"]  # 4.2, 4.6
    if len(rewards) > max_steps:
        rewards = rewards[:max_steps]
        rewards[-1] = 0.0  # eq. 4.2's timeout
    return float(np.sum(rewards * gamma ** np.arange(len(rewards))))


def straight_until_wall(
    routes: Routes, start: np.ndarray, goal: np.ndarray, step: float
) -> tuple[np.ndarray, bool]:
    """Points every ``step`` on the segment start -> goal up to the first cell not free,
    and whether the segment reaches the goal without one."""
    line = resample(np.vstack([start, goal]), step)
    blocked = ~routes.is_free(line)
    blocked[0] = False
    if not blocked.any():
        return line, True
    return line[: int(np.argmax(blocked)) + 1], False


def sees_another_room(base, live: list[int]) -> np.ndarray:
    """Whether each live robot has a beam ending in another room than its own."""
    pose = base.pose[live]
    scene = base.world.sensing_scene(base.pose)
    ranges = base.scanner.scan(pose, *scene, np.asarray(live, dtype=np.int64))
    angles = pose[:, 2:3] + base.scanner.beam_angles
    ends = pose[:, None, :2] + ranges[..., None] * np.stack([np.cos(angles), np.sin(angles)], -1)
    return (room(ends, base.map.size) != room(pose[:, :2], base.map.size)[:, None]).any(axis=1)


def measure(model, exp, n_episodes: int, seed: int = TEST_SEED) -> dict[str, list[dict]]:
    """Per relation, one record per robot of the seeded test episodes."""
    env = envs.make(exp.env_id, **exp.env_kwargs)
    env.reset(seed=seed)
    base = env.unwrapped
    v_step = base.robot.v_max * DT
    routes = Routes(base, v_step)
    p = base.params
    weights = dict(
        r_goal=p.r_goal, c_world=p.c_world, r_dir_max=p.r_dir_max, r_dist_max=p.r_dist_max,
        v_step=v_step,
    )  # fmt: skip
    gamma = float(exp.algo_kwargs.get("gamma", 0.99))
    records: dict[str, list[dict]] = {r: [] for r in RELATIONS}
    with torch_threads(1):
        for k in range(n_episodes):
            obs, _ = env.reset(seed=seed + k)
            names = list(env.possible_agents)
            starts, goals = base.pose[:, :2].copy(), base.goals.copy()
            saw: list[list[bool]] = [[] for _ in names]
            memory = PolicyMemory()
            ended: dict[int, dict] = {}
            while env.agents:
                live = [names.index(a) for a in env.agents]
                for i, s in zip(live, sees_another_room(base, live), strict=True):
                    saw[i].append(bool(s))
                batch = np.stack([obs[a] for a in env.agents])
                actions = memory.predict(model, batch, list(env.agents), True)
                obs, _, _, _, infos = env.step(dict(zip(env.agents, actions, strict=True)))
                for agent, info in infos.items():
                    if "outcome" in info:
                        i = names.index(agent)
                        ended[i] = {"outcome": info["outcome"], "end": base.pose[i, :2].copy()}
            for i in range(len(names)):
                path = resample(routes.route(starts[i], goals[i]), v_step)
                straight, clear = straight_until_wall(routes, starts[i], goals[i], v_step)
                d_route = np.linalg.norm(path - goals[i], axis=1)
                rel = relation(*room(np.array([starts[i], goals[i]]), base.map.size))
                records[rel].append({
                    **ended[i],
                    "to_goal_at_end": float(np.linalg.norm(ended[i]["end"] - goals[i])),
                    "route_steps": len(path) - 1,
                    "given_up": float(np.clip(np.diff(d_route), 0.0, None).sum()),
                    "straight_return": plan_return(
                        straight, goals[i], "arrival" if clear else "collision", weights, gamma,
                        base.max_steps,
                    ),
                    "route_return": plan_return(
                        path, goals[i], "arrival", weights, gamma, base.max_steps
                    ),
                    "saw_ever": any(saw[i]),
                    "saw_last": any(saw[i][-LOOKBACK:]),
                })  # fmt: skip
    return {"records": records, "gamma": gamma, "max_steps": base.max_steps, "weights": weights}


def summary_line(rel: str, rows: list[dict]) -> str:
    """One table line: the robots whose goal lies in ``rel``."""
    outcome = np.array([r["outcome"] for r in rows])
    walls = [r for r in rows if r["outcome"] == "collision_world"]
    steps = [r["route_steps"] for r in rows]
    route_pays = np.mean([r["route_return"] > r["straight_return"] for r in rows])
    saw = "n/a"
    if walls:
        ever, last = (
            np.mean([r["saw_ever"] for r in walls]),
            np.mean([r["saw_last"] for r in walls]),
        )
        saw = f"{ever:.0%} / {last:.0%}"
    left = np.median([r["to_goal_at_end"] for r in walls]) if walls else float("nan")
    return (
        f"| {rel} | {len(rows)} | {np.mean(outcome == 'success'):.1%} "
        f"| {np.mean(outcome == 'collision_world'):.1%} | {np.mean(outcome == 'timeout'):.1%} "
        f"| {np.median(steps):.0f} ({min(steps)}-{max(steps)}) "
        f"| {np.median([r['given_up'] for r in rows]):.2f} "
        f"| {np.median([r['straight_return'] for r in rows]):.2f} "
        f"| {np.median([r['route_return'] for r in rows]):.2f} | {route_pays:.0%} | {saw} "
        f"| {left:.2f} |"
    )


def report(result: dict, exp_name: str, agent: Path, n_episodes: int, seed: int = TEST_SEED) -> str:
    shown = agent.relative_to(ROOT) if agent.is_relative_to(ROOT) else agent
    w = result["weights"]
    lines = [
        f"# Why the robots do not go round: `{exp_name}`",
        "",
        "Written by `make passages` (`python -m experiments.analysis.passages`): agent "
        f"`{shown}`, {n_episodes} test episodes (seeds {seed}...), deterministic actions. "
        f"Returns by eqs. 4.2-4.6 with r_goal {w['r_goal']:g}, c_world {w['c_world']:g}, "
        f"r_dir_max {w['r_dir_max']:g}, r_dist_max {w['r_dist_max']:g}, gamma "
        f"{result['gamma']:g}, a step of {w['v_step']:g} m (v_max), {result['max_steps']} "
        "steps an episode; turning and eq. 4.3 left out.",
        "",
        "| goal in | robots | success | wall hit | timeout | shortest route [steps] | goal "
        "distance given up on it [m] | return: straight at the goal | return: the route | "
        "robots the route pays more | wall hits that saw another room: ever / last 5 steps "
        "| wall hits: still to the goal [m] |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    lines += [summary_line(rel, rows) for rel, rows in result["records"].items() if rows]
    lines += [
        "",
        "Medians over the robots of each line (the route's steps: median and range). A return "
        "is the discounted sum of one plan's rewards from the robot's start, the plan driven "
        "at v_max; straight at the goal ends at the first wall (eq. 4.6) unless the goal is in "
        "view, the route at the goal (eq. 4.2).",
    ]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = cli.analysis_parser(__doc__, 200)
    args = p.parse_args(argv)
    cli.check_positive(p, args, "n_episodes")
    loaded = cli.analysis_agent(args, "multi_robot_navigation_v0")
    if loaded is None:
        return 2
    exp, agent, model, _ = loaded
    result = measure(model, exp, args.n_episodes, args.seed)
    text = report(result, exp.name, agent, args.n_episodes, args.seed)
    write_text_atomic(Path(args.out) / "tables" / f"passages_{cli.output_name(args, exp)}.md", text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
