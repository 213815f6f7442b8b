"""Optuna tuning: a tiny study, shared workers, a killed worker, bad input, PostgreSQL."""

import multiprocessing
import os
import signal
import subprocess
import sys
import time

import optuna
import pytest
import yaml
from optuna.trial import TrialState

from experiments import tune

FAST = [
    "--exp",
    "nav_circle1_empty",
    "--n-timesteps",
    "256",
    "--n-evaluations",
    "2",
    "--eval-episodes",
    "3",
    "-params",
    "n_envs:2",
    "n_steps:64",
    "batch_size:64",
]


def trials(url: str, name: str):
    return optuna.load_study(study_name=name, storage=url).get_trials(deepcopy=False)


def test_tiny_study_writes_best_config_and_figures(tmp_path):
    assert tune.main([*FAST, "--n-trials", "2", "--out", str(tmp_path)]) == 0
    name = "nav_circle1_empty_rewards"
    best = yaml.safe_load((tmp_path / f"{name}_best.yml").read_text())
    entry = best["nav_circle1_empty_tuned"]
    assert entry["env"] == "multi_robot_navigation_v0" and entry["n_timesteps"] == 300_000
    assert set(entry["env_kwargs"]) >= {"map_name", "r_goal", "c_world", "l_neg"}
    for fig in ("history_success", "importances_success", "parallel_success"):
        assert (tmp_path / f"{name}_{fig}.png").stat().st_size > 0
    done = trials(f"sqlite:///{tmp_path / name}.db", name)
    assert [t.state for t in done] == [TrialState.COMPLETE] * 2
    assert all(0.0 <= t.value <= 1.0 for t in done)
    reference = done[0]  # Table 6.1's weights are queued first, once
    assert reference.user_attrs["reference"] and reference.params["env:r_goal"] == 2.0
    assert reference.params["env:c_agent"] == 1.5 and reference.params["env:l_neg"] == 0.2


def test_two_objectives_give_a_pareto_front(tmp_path):
    args = [
        *FAST,
        "--n-trials",
        "2",
        "--out",
        str(tmp_path),
        "--objective",
        "success",
        "collision",
        "--sampler",
        "nsga2",
    ]
    assert tune.main(args) == 0
    assert (tmp_path / "nav_circle1_empty_rewards_pareto_front.png").is_file()


def test_two_workers_share_one_study(tmp_path):
    url = f"sqlite:///{tmp_path}/shared.db"
    args = [*FAST, "--n-trials", "4", "--n-jobs", "2", "--storage", url, "--out", str(tmp_path)]
    assert tune.main(args) == 0
    done = trials(url, "nav_circle1_empty_rewards")
    assert len(done) == 4 and all(t.state == TrialState.COMPLETE for t in done)
    assert sorted(t.number for t in done) == [0, 1, 2, 3]
    assert len({t.user_attrs["worker"] for t in done}) == 2  # both processes worked
    assert len({tuple(sorted(t.params.items())) for t in done}) == 4  # no trial ran twice


def claim_waiting_trials(url: str, barrier, claimed) -> None:
    """A worker claiming enqueued trials the way ``study.optimize`` does, as fast as it can."""
    study = optuna.load_study(study_name="queue", storage=tune.make_storage(url, 60, 120))
    barrier.wait()
    ids = []
    while (trial_id := study._pop_waiting_trial_id()) is not None:
        ids.append(trial_id)
    claimed.put(ids)


def test_an_enqueued_trial_is_claimed_by_one_worker_only_on_sqlite(tmp_path):
    # Without tune.lock_sqlite_transactions, 3 workers claimed 30 enqueued trials 35-40
    # times (optuna issue #4002): that is how a reference trial ran twice in CI.
    url = f"sqlite:///{tmp_path}/queue.db"
    study = optuna.create_study(study_name="queue", storage=tune.make_storage(url, 60, 120))
    for x in range(30):
        study.enqueue_trial({"x": x})
    ctx = multiprocessing.get_context("fork")
    barrier, claimed = ctx.Barrier(3), ctx.Queue()
    workers = [
        ctx.Process(target=claim_waiting_trials, args=(url, barrier, claimed)) for _ in range(3)
    ]
    for w in workers:
        w.start()
    ids = [trial_id for _ in workers for trial_id in claimed.get(timeout=120)]
    for w in workers:
        w.join(timeout=60)
    assert sorted(ids) == sorted(t._trial_id for t in study.get_trials())


def test_killed_worker_loses_nothing_and_its_trial_is_requeued(tmp_path):
    url = f"sqlite:///{tmp_path}/kill.db"
    name = "nav_circle1_empty_rewards"
    cmd = [
        sys.executable,
        "-m",
        "experiments.tune",
        *FAST,
        "--n-trials",
        "3",
        "--max-total-trials",
        "3",
        "--storage",
        url,
        "--out",
        str(tmp_path),
        "--heartbeat-interval",
        "1",
        "--grace-period",
        "2",
        "--pruner",
        "none",
        # a trial must outlast the 1.5 s wait below: with FAST's 256 steps one took 1.0 s on
        # an idle 2-core machine and the test never caught one running; 4096 take about 5 s
        "--n-timesteps",
        "4096",
    ]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 240
    killed_at = None
    while time.time() < deadline:
        time.sleep(0.1)
        try:
            states = [t.state for t in trials(url, name)]
        except (KeyError, Exception):
            continue
        if TrialState.COMPLETE in states and states[-1] == TrialState.RUNNING:
            # a trial killed before its heartbeat thread wrote once is never stale (optuna
            # finds stale trials by their last heartbeat): give it one interval to write
            running = len(states) - 1
            time.sleep(1.5)
            if trials(url, name)[running].state != TrialState.RUNNING:
                continue
            os.kill(proc.pid, signal.SIGKILL)
            proc.wait()
            killed_at = trials(url, name)
            break
    assert killed_at is not None, "the worker never had a finished and a running trial"
    complete_before = {t.number: t.params for t in killed_at if t.state == TrialState.COMPLETE}
    time.sleep(3)  # past the grace period: the dead worker's heartbeat is stale
    assert subprocess.run(cmd, capture_output=True).returncode == 0
    after = trials(url, name)
    for number, params in complete_before.items():
        assert after[number].state == TrialState.COMPLETE and after[number].params == params
    assert len([t for t in after if t.state == TrialState.COMPLETE]) == 3
    stale = killed_at[-1].number
    assert after[stale].state == TrialState.FAIL
    retried = [t for t in after if t.system_attrs.get("failed_trial") == stale]
    assert retried and retried[0].state == TrialState.COMPLETE


def test_bad_search_space_fails_before_any_trial(tmp_path, capsys):
    space = tmp_path / "space.yml"
    space.write_text(
        yaml.safe_dump(
            {
                "rewards": {
                    "multi_robot_navigation_v0": {"c_world": {"low": 0.0, "high": 2.0, "log": True}}
                }
            }
        )
    )
    url = f"sqlite:///{tmp_path}/bad.db"
    code = tune.main(
        [*FAST, "--search-space", str(space), "--storage", url, "--out", str(tmp_path)]
    )
    assert code == 2 and "log-scaled" in capsys.readouterr().err
    assert not (tmp_path / "bad.db").exists()
    space.write_text(
        yaml.safe_dump(
            {"rewards": {"multi_robot_navigation_v0": {"c_wrld": {"low": 0.1, "high": 2.0}}}}
        )
    )
    assert tune.main([*FAST, "--search-space", str(space), "--storage", url]) == 2
    assert "c_wrld" in capsys.readouterr().err


def test_unknown_experiment_fails_before_any_trial(tmp_path, capsys):
    assert tune.main(["--exp", "nav_nowhere", "--out", str(tmp_path)]) == 2
    assert "nav_nowhere" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())


def postgres_url() -> tuple[str | None, str]:
    url = os.environ.get("SWARM_ZOO_PG_URL")
    if not url:
        return None, "SWARM_ZOO_PG_URL is not set (.ci/run starts a server and sets it)"
    try:
        import sqlalchemy

        sqlalchemy.create_engine(url).connect().close()
    except Exception as exc:
        return None, f"no PostgreSQL server at {url}: {exc}"
    return url, ""


def test_workers_on_postgresql(tmp_path):
    url, why = postgres_url()
    if url is None:
        if os.environ.get("CI"):
            pytest.fail(f"CI must provide PostgreSQL: {why}")
        pytest.skip(why)
    name = f"pg_{os.getpid()}_{int(time.time())}"
    args = [
        *FAST,
        "--n-trials",
        "4",
        "--n-jobs",
        "2",
        "--storage",
        url,
        "--study-name",
        name,
        "--out",
        str(tmp_path),
    ]
    assert tune.main(args) == 0
    done = trials(url, name)
    assert len(done) == 4 and all(t.state == TrialState.COMPLETE for t in done)
    assert len({t.user_attrs["worker"] for t in done}) == 2
    optuna.delete_study(study_name=name, storage=url)


def test_a_crashing_trial_fails_and_the_study_goes_on(tmp_path):
    space = tmp_path / "space.yml"
    space.write_text(yaml.safe_dump({"hyperparams": {"ppo": {"batch_size": {"choices": [1]}}}}))
    url = f"sqlite:///{tmp_path}/crash.db"
    args = [
        *FAST,
        "--n-trials",
        "2",
        "--tune",
        "hyperparams",
        "--search-space",
        str(space),
        "--storage",
        url,
        "--out",
        str(tmp_path),
    ]
    assert tune.main(args) == 0  # SB3 rejects batch_size 1 in every trial
    done = trials(url, "nav_circle1_empty_hyperparams")
    assert [t.state for t in done] == [TrialState.FAIL, TrialState.FAIL]


def test_every_env_has_a_checked_reward_search_space():
    from experiments.config import get_experiment
    from experiments.search_space import load_search_space

    for algo, exp in (("ppo", "nav_circle1_empty"), ("idrl", "idrl_small"), ("td3", "oa_td3_fixed"),
                      ("ppo", "cov_fig4"), ("ddqn", "ct_ddqn_baseline")):  # fmt: skip
        space = load_search_space(get_experiment(algo, exp), "rewards")
        assert space and all(k.startswith("env:") for k in space)


def test_objective_direction_comes_from_the_env(tmp_path, capsys):
    args = ["--exp", "idrl_small", "--algo", "idrl", "--objective", "max_time", "--report",
            "--out", str(tmp_path)]  # fmt: skip
    assert tune.main(args) == 0
    study = optuna.load_study(study_name="idrl_small_rewards",
                              storage=f"sqlite:///{tmp_path}/idrl_small_rewards.db")  # fmt: skip
    assert study.direction == optuna.study.StudyDirection.MINIMIZE
    assert tune.main(["--exp", "idrl_small", "--algo", "idrl", "--objective", "speed",
                      "--out", str(tmp_path)]) == 2  # fmt: skip
    assert "declares no metric 'speed'" in capsys.readouterr().err


def test_both_study_names_its_best_entry_and_sets_algorithm_arguments(tmp_path):
    args = [*FAST, "--n-trials", "2", "--out", str(tmp_path), "--tune", "both"]
    assert tune.main(args) == 0
    best = yaml.safe_load((tmp_path / "nav_circle1_empty_both_best.yml").read_text())
    assert list(best) == ["nav_circle1_empty_both_tuned"]  # not the reward study's name
    entry = best["nav_circle1_empty_both_tuned"]
    assert {"learning_rate", "gamma", "clip_range"} <= set(entry)
    assert {"r_goal", "c_world"} <= set(entry["env_kwargs"])
