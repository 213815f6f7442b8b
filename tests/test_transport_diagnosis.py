"""Seed 002's diagnosis (experiments.analysis.transport): what it measures can fail."""

import numpy as np

import envs
from experiments.analysis import transport


def test_role_action_steers_each_wheel_towards_v_max_cos_goal_angle():
    # columns: goal distance, goal angle / pi, left and right wheel / v_max
    obs = np.array(
        [[0.5, 0.0, 0.0, 0.0], [0.5, 1.0, 0.0, 0.0], [0.5, 0.5, 0.0, 0.0], [0.5, 0.0, 1.0, 0.5]]
    )
    # rear: both up (8); front: both down (0); side: no change (4); at speed: right up (5)
    assert transport.role_action(obs).tolist() == [8, 0, 4, 5]


def test_shared_held_actions_cancel_and_the_role_actions_carry_the_object_home():
    env = envs.make("collective_transport_v0")
    rows = transport.held_rows(env, seed=0)
    moved = [float(line.split("|")[2]) for line in rows[2:]]
    assert max(moved[:9]) == 0.0  # every robot holding the same action: the forces cancel
    towards = float(rows[-1].split("|")[3])
    assert towards > 0.3  # the role's action moves it towards the goal within 100 ticks


def test_discount_rows_say_what_arriving_earlier_is_worth():
    rows = transport.discount_rows(1200)
    worth = [float(line.split("|")[4]) for line in rows[2:]]
    assert worth == sorted(worth) and worth[0] < 1.0 < 90.0 < worth[-1]


def test_a_non_transport_experiment_is_refused_by_name(capsys):
    code = transport.main(
        [
            "--algo",
            "ppo",
            "--env",
            "nav_circle1_empty",
            "--model",
            "results/trained_agents/ppo/nav_circle1_empty_1/nav_circle1_empty.zip",
        ]
    )
    assert code == 2 and "nav_circle1_empty" in capsys.readouterr().err


def test_a_run_without_checkpoints_is_refused(capsys, tmp_path):
    model = "results/trained_agents/dqn/ct_dqn_obstacles_1/ct_dqn_obstacles.zip"
    code = transport.main(
        [
            "--algo",
            "dqn",
            "--env",
            "ct_dqn_obstacles",
            "--model",
            model,
            "--run",
            str(tmp_path / "no_run"),
            "--out",
            str(tmp_path),
        ]
    )
    assert code == 2 and "rl_model_" in capsys.readouterr().err


def test_gap_rows_measure_the_top_two_gap_and_how_often_the_greedy_action_changes():
    import torch as th

    class Alternating:  # best Q -100, second -100.5; the best action alternates 8, 0, 8, ...
        calls = 0

        def q_net(self, obs):
            q = th.full((len(obs), 9), -110.0)
            q[:, [8, 0][self.calls % 2]], q[:, 4] = -100.0, -100.5
            self.calls += 1
            return q

    env = envs.make("collective_transport_v0", max_steps=21)
    ticks, best, median, p90, ratio, changes = transport.gap_rows(env, Alternating(), 0)[2].split(
        "|"
    )[1:-1]
    assert int(ticks) == 21 and float(best) == -100.0
    assert float(median) == float(p90) == 0.5 and float(ratio) == 0.005
    assert changes.strip() == "100%"


def test_diagnoses_of_other_agents_of_one_experiment_get_their_own_file():
    from pathlib import Path

    first = Path("results/trained_agents/ddqn/ct_ddqn_baseline_1/ct_ddqn_baseline.zip")
    assert transport.file_stem("ct_ddqn_baseline", first) == "ct_ddqn_baseline"
    best = Path("results/trained_agents/ddqn/ct_ddqn_baseline_3/best_model.zip")
    assert transport.file_stem("ct_ddqn_baseline", best) == "ct_ddqn_baseline_3_best_model"


def test_tenth_rows_read_arrivals_and_the_timeouts_reward_a_tick(tmp_path):
    # ten team episodes of 4 robots in one env copy: 5 arrivals in 2000 ticks, then 5
    # timeouts still carrying the object towards the goal at -1.1 a tick
    rows = ['#{"t_start": 0.0, "env_id": "None"}', "r,l,t,outcome,team_reward,agent,copy"]
    for ep in range(10):
        ticks, outcome = (2000, "success") if ep < 5 else (4500, "timeout")
        for robot in range(4):
            rows.append(f"0,{ticks},{ep + robot / 10},{outcome},{-1.1 * ticks},robot_{robot},0")
    (tmp_path / "monitor.csv").write_text("\n".join(rows) + "\n")
    table = transport.tenth_rows(tmp_path, parts=2)
    first, second = (line.split("|")[1:-1] for line in table[2:])
    assert [c.strip() for c in first] == ["1", "5", "100%", "2000", "-1.10", "none"]
    assert [c.strip() for c in second] == ["2", "5", "0%", "4500", "-1.10", "-1.10"]
