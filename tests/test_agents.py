import numpy as np
import pytest
import yaml

import envs
from experiments import agents, train
from experiments.agents import load_model, make_run_dir, next_run_dir
from experiments.paths import ROOT

EXP = ["--env", "nav_circle1_empty", "--no-progress", "-v", "0", "--eval-freq", "-1"]


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    folder = tmp_path_factory.mktemp("logs")
    assert train.main([*EXP, "-n", "200", "-f", str(folder), "--save-freq", "-1"]) == 0
    return folder / "ppo" / "nav_circle1_empty_1"


def test_rl_zoo_layout(run_dir):
    for name in (
        "nav_circle1_empty.zip",
        "nav_circle1_empty/config.yml",
        "nav_circle1_empty/args.yml",
        "monitor.csv",
        "progress.csv",
        "train_info.yml",
    ):
        assert (run_dir / name).is_file(), name
    config = yaml.safe_load((run_dir / "nav_circle1_empty" / "config.yml").read_text())
    assert config["env_kwargs"]["map_name"] == "empty" and config["n_timesteps"] == 200


def test_save_load_gives_the_same_actions(run_dir):
    from stable_baselines3 import PPO

    model = PPO.load(run_dir / "nav_circle1_empty.zip", device="cpu")
    again = load_model("ppo", run_dir / "nav_circle1_empty.zip")
    env = envs.make("multi_robot_navigation_v0", map_name="empty")
    obs = np.stack([env.reset(seed=s)[0]["circle_0"] for s in range(32)])
    a, _ = model.predict(obs, deterministic=True)
    b, _ = again.predict(obs, deterministic=True)
    np.testing.assert_array_equal(a, b)


def test_a_finished_run_says_so(run_dir):
    info = yaml.safe_load((run_dir / "train_info.yml").read_text())
    assert info["completed"] is True and "stopped_by" not in info


def test_a_run_that_fails_is_saved_and_marked_unfinished(tmp_path, monkeypatch):
    from stable_baselines3 import PPO

    def broken_learn(self, *args, **kwargs):
        raise RuntimeError("the env broke")

    monkeypatch.setattr(PPO, "learn", broken_learn)
    with pytest.raises(RuntimeError, match="the env broke"):
        train.main([*EXP, "-n", "200", "-f", str(tmp_path), "--save-freq", "-1"])
    run = tmp_path / "ppo" / "nav_circle1_empty_1"
    info = yaml.safe_load((run / "train_info.yml").read_text())
    assert info["completed"] is False and info["stopped_by"] == "RuntimeError: the env broke"
    assert (run / "nav_circle1_empty.zip").is_file()  # kept, so that -i can resume it


def test_resume_continues_the_step_count(run_dir, tmp_path):
    code = train.main(
        [*EXP, "-n", "100", "-f", str(tmp_path), "-i", str(run_dir / "nav_circle1_empty.zip")]
    )
    assert code == 0
    info = yaml.safe_load((tmp_path / "ppo" / "nav_circle1_empty_1" / "train_info.yml").read_text())
    assert info["n_timesteps"] > 2560  # the first run's rollout plus at least one more
    assert next_run_dir(tmp_path, "ppo", "nav_circle1_empty").name == "nav_circle1_empty_2"


def test_resume_takes_the_configs_hyperparameters_and_the_saved_network(run_dir, tmp_path):
    """As the RL Zoo's _load_pretrained_agent: a continuation may change the learning rate."""
    saved = load_model("ppo", run_dir / "nav_circle1_empty.zip")
    assert saved.learning_rate == 3e-4 and saved.n_epochs == 10
    resumed_from = ["-i", str(run_dir / "nav_circle1_empty.zip")]
    changed = ["-params", "learning_rate:0.00001", "n_epochs:2"]
    assert train.main([*EXP, "-n", "100", "-f", str(tmp_path), *resumed_from, *changed]) == 0
    resumed = load_model("ppo", tmp_path / "ppo" / "nav_circle1_empty_1" / "nav_circle1_empty.zip")
    assert resumed.learning_rate == 1e-05 and resumed.n_epochs == 2
    assert resumed.lr_schedule(1.0) == 1e-05
    assert resumed.policy_kwargs == saved.policy_kwargs


def test_a_run_folder_taken_meanwhile_by_another_run_moves_the_new_one_up(tmp_path, monkeypatch):
    """Two trainings started at once both see _1 free; the one that loses the race takes _2."""
    free = next_run_dir(tmp_path, "dqn", "ct_dqn")
    calls = []

    def racing(folder, algo, exp):
        calls.append(1)
        if len(calls) == 1:
            free.mkdir(parents=True)  # the other run, between the look and the mkdir
            return free
        return next_run_dir(folder, algo, exp)

    monkeypatch.setattr(agents, "next_run_dir", racing)
    assert make_run_dir(tmp_path, "dqn", "ct_dqn").name == "ct_dqn_2"
    assert len(calls) == 2


def test_corrupt_model_gives_a_clear_error(tmp_path):
    bad = tmp_path / "broken.zip"
    bad.write_bytes(b"not a zip at all")
    with pytest.raises(ValueError, match="broken.zip is not a loadable ppo model"):
        load_model("ppo", bad)
    with pytest.raises(FileNotFoundError, match="no trained agent"):
        load_model("ppo", tmp_path / "missing.zip")


@pytest.fixture(scope="module")
def normalized_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("norm")
    args = ["--env", "oa_ppo_fixed", "--no-progress", "-v", "0", "--eval-freq", "-1",
            "--save-freq", "-1", "-n", "512", "-f", str(folder),
            "-params", "n_envs:2", "n_steps:128", "batch_size:64", "normalize:true"]  # fmt: skip
    assert train.main(args) == 0
    return folder / "ppo" / "oa_ppo_fixed_1"


def test_vecnormalize_round_trip(normalized_run, tmp_path):
    from experiments.agents import load_agent
    from experiments.evaluate import run_episodes

    stats = normalized_run / "oa_ppo_fixed" / "vecnormalize.pkl"
    assert stats.is_file()
    model, normalizer = load_agent("ppo", normalized_run / "oa_ppo_fixed.zip", normalized=True)
    assert normalizer is not None and not normalizer.training
    assert normalizer.obs_rms.count > 500  # the statistics of the training run
    obs = np.ones((1, 20), dtype=np.float32)
    assert not np.allclose(normalizer.normalize_obs(obs), obs)
    with_stats = run_episodes(model, "swarmzoo/ObstacleAvoidance-v0", {}, 3, normalizer=normalizer)
    assert len(with_stats) == 3
    stats.rename(tmp_path / "elsewhere.pkl")
    try:
        with pytest.raises(FileNotFoundError, match="trained with VecNormalize"):
            load_agent("ppo", normalized_run / "oa_ppo_fixed.zip", normalized=True)
    finally:
        (tmp_path / "elsewhere.pkl").rename(stats)


def test_evaluate_and_enjoy_read_the_normalizer(normalized_run, tmp_path, capsys):
    from experiments import enjoy, evaluate

    config = normalized_run / "oa_ppo_fixed" / "config.yml"
    conf = tmp_path / "ppo.yml"
    conf.write_text(yaml.safe_dump({"oa_ppo_fixed": yaml.safe_load(config.read_text())}))
    common = ["--env", "oa_ppo_fixed", "-conf", str(conf), "--model",
              str(normalized_run / "oa_ppo_fixed.zip")]  # fmt: skip
    assert evaluate.main([*common, "--n-episodes", "2"]) == 0
    assert "success" in capsys.readouterr().out
    gif = tmp_path / "episode.gif"
    assert enjoy.main([*common, "-o", str(gif)]) == 0 and gif.stat().st_size > 0
    total = int(capsys.readouterr().out.split(" of ")[1].split()[0])  # "(n of N frames)"
    assert enjoy.main([*common, "-o", str(gif), "--every", "4"]) == 0
    kept = int(capsys.readouterr().out.split("(")[1].split()[0])
    assert kept == len(range(0, total, 4)) + ((total - 1) % 4 != 0)


def test_scripted_controller_saves_and_loads(tmp_path):
    from experiments.algos.scripted import PotentialField

    env = envs.make("swarmzoo/ObstacleAvoidance-v0")
    pf = PotentialField(None, env, k_turn=3.0)
    pf.save(tmp_path / "pf.zip")
    again = load_model("potential_field", tmp_path / "pf.zip")
    obs = np.stack([env.reset(seed=s)[0] for s in range(8)])
    np.testing.assert_array_equal(pf.predict(obs)[0], again.predict(obs)[0])
    assert again.settings["k_turn"] == 3.0
    with pytest.raises(ValueError, match="unknown gain"):
        PotentialField(None, env, k_push=1.0)


def test_sampled_actions_are_reproducible_for_a_seed():
    from stable_baselines3 import PPO

    from experiments.evaluate import run_episodes

    model = PPO.load("results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip", device="cpu")
    kwargs = {"max_steps": 30, "view": "absolute"}
    run = lambda seed: run_episodes(model, "swarm_coverage_v0", kwargs, 4, seed,  # noqa: E731
                                    deterministic=False)  # fmt: skip
    a, b, c = run(7), run(7), run(8)
    key = lambda eps: [ep["robots"]["robot_0"]["episode_reward"] for ep in eps]  # noqa: E731
    assert key(a) == key(b) and key(a) != key(c)


def test_recording_the_first_episodes_keeps_their_paths_and_changes_no_episode():
    """A trajectory figure reads the test episodes themselves: the first ``recorded`` keep
    their paths, the copies that played them record no later episode, and the sampled
    actions (their draws depend on the batches) are those of an unrecorded run."""
    from stable_baselines3 import PPO

    from experiments.evaluate import run_episodes

    model = PPO.load("results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip", device="cpu")
    kwargs = {"max_steps": 30, "view": "absolute"}

    def run(recorded: int) -> list[dict]:
        return run_episodes(model, "swarm_coverage_v0", kwargs, 6, 7, n_parallel=3,
                            recorded=recorded, deterministic=False)  # fmt: skip

    plain, recorded = run(0), run(2)
    assert [e["robots"] for e in recorded][2:] == [e["robots"] for e in plain][2:]
    rewards = [[r["episode_reward"] for r in e["robots"].values()] for e in recorded]
    assert rewards == [[r["episode_reward"] for r in e["robots"].values()] for e in plain]
    kept = [all("trajectory" in r for r in e["robots"].values()) for e in recorded]
    assert kept == [True, True, False, False, False, False]
    assert not any("trajectory" in r for e in plain for r in e["robots"].values())


def test_evaluate_samples_the_actions_with_stochastic_and_repeats_for_a_seed(capsys):
    from experiments import evaluate

    common = ["--algo", "ppo", "--env", "cov_fig4", "--n-episodes", "4",
              "--env-kwargs", "max_steps:30"]  # fmt: skip

    def printed(*extra: str) -> str:
        assert evaluate.main([*common, *extra]) == 0
        return capsys.readouterr().out

    greedy, sampled = printed(), printed("--stochastic")
    assert sampled == printed("--stochastic") and sampled != greedy


def test_masked_ppo_writes_its_padding_share_to_progress_csv(tmp_path):
    import csv

    args = ["--algo", "masked_ppo", "--env", "nav_circle3_fig6_1_masked", "--no-progress",
            "-v", "0", "--eval-freq", "-1", "--save-freq", "-1", "-n", "2000", "-f", str(tmp_path),
            "-params", "n_envs:2", "n_steps:200", "batch_size:200", "n_epochs:1"]  # fmt: skip
    assert train.main(args) == 0
    run = tmp_path / "masked_ppo" / "nav_circle3_fig6_1_masked_1"
    rows = list(csv.DictReader((run / "progress.csv").open()))
    shares = [float(r["rollout/padding_share"]) for r in rows if r.get("rollout/padding_share")]
    assert shares and all(0.0 < s < 1.0 for s in shares)  # 200 steps outlast some robots


def test_a_stochastic_gif_episode_is_reproducible(run_dir):
    from experiments.enjoy import record_episode

    model = load_model("ppo", run_dir / "nav_circle1_empty.zip")
    runs = [
        record_episode(model, "multi_robot_navigation_v0", {"map_name": "empty"}, 5, None, False)
        for _ in range(2)
    ]
    (frames_a, finals_a, _), (frames_b, finals_b, _) = runs
    assert len(frames_a) == len(frames_b) and finals_a == finals_b
    np.testing.assert_array_equal(frames_a[-1], frames_b[-1])


def test_resumed_from_is_recorded_relative_to_the_checkout(tmp_path):
    inside = ROOT / "results" / "trained_agents" / "ppo" / "x_1" / "x.zip"
    assert train.repo_relative(str(inside)) == "results/trained_agents/ppo/x_1/x.zip"
    assert train.repo_relative(str(tmp_path / "x.zip")) == str(tmp_path / "x.zip")
    assert train.repo_relative(None) is None


def test_an_interrupted_off_policy_run_keeps_its_replay_buffer_for_resuming(
    tmp_path, monkeypatch, capsys
):
    from stable_baselines3 import DQN

    learn = DQN.learn

    def interrupted(self, *args, **kwargs):
        learn(self, *args, **kwargs)
        raise KeyboardInterrupt

    dqn = ["--algo", "dqn", "--env", "ct_dqn_baseline", "--no-progress", "-v", "0",
           "--eval-freq", "-1", "--save-freq", "-1", "-f", str(tmp_path)]  # fmt: skip
    monkeypatch.setattr(DQN, "learn", interrupted)
    with pytest.raises(KeyboardInterrupt):
        train.main([*dqn, "-n", "64"])
    run = tmp_path / "dqn" / "ct_dqn_baseline_1"
    assert (run / agents.REPLAY_BUFFER).is_file()
    monkeypatch.setattr(DQN, "learn", learn)
    assert train.main([*dqn, "-n", "64", "-i", str(run / "ct_dqn_baseline.zip")]) == 0
    assert "(2 steps of 32 slots)" in capsys.readouterr().out  # 64 agent-steps, 8 copies x 4
    resumed = load_model("dqn", tmp_path / "dqn" / "ct_dqn_baseline_2" / "ct_dqn_baseline.zip")
    assert resumed.num_timesteps >= 128  # the first run's steps and the second's
    assert not (tmp_path / "dqn" / "ct_dqn_baseline_2" / agents.REPLAY_BUFFER).exists()


def test_a_run_past_its_wall_clock_limit_stops_and_keeps_its_replay_buffer(tmp_path):
    dqn = ["--algo", "dqn", "--env", "ct_dqn_baseline", "--no-progress", "-v", "0",
           "--eval-freq", "-1", "--save-freq", "-1", "-f", str(tmp_path)]  # fmt: skip
    assert train.main([*dqn, "-n", "100000", "--max-wall-time", "1e-9"]) == 0
    run = tmp_path / "dqn" / "ct_dqn_baseline_1"
    info = yaml.safe_load((run / "train_info.yml").read_text())
    assert info["completed"] is False
    assert info["stopped_by"] == "the wall-clock limit of 1e-09 s"
    assert info["n_timesteps"] < 100000
    assert (run / agents.REPLAY_BUFFER).is_file()
    assert (run / "ct_dqn_baseline.zip").is_file()


def test_sigterm_stops_a_run_as_ctrl_c_does_and_it_is_saved_for_resuming(tmp_path, monkeypatch):
    import os
    import signal
    import time

    from stable_baselines3 import DQN

    learn = DQN.learn

    def learn_then_killed(self, *args, **kwargs):
        learn(self, 64, reset_num_timesteps=True)  # a replay buffer worth keeping
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(5)  # the handler raises before this ends
        raise AssertionError("SIGTERM did not interrupt the run")

    monkeypatch.setattr(DQN, "learn", learn_then_killed)
    before = signal.getsignal(signal.SIGTERM)
    dqn = ["--algo", "dqn", "--env", "ct_dqn_baseline", "--no-progress", "-v", "0", "-n", "9999",
           "--eval-freq", "-1", "--save-freq", "-1", "-f", str(tmp_path)]  # fmt: skip
    with pytest.raises(KeyboardInterrupt, match="SIGTERM"):
        train.main(dqn)
    assert signal.getsignal(signal.SIGTERM) is before
    run = tmp_path / "dqn" / "ct_dqn_baseline_1"
    info = yaml.safe_load((run / "train_info.yml").read_text())
    assert info["completed"] is False and info["stopped_by"] == "KeyboardInterrupt: SIGTERM"
    assert info["n_timesteps"] >= 64
    assert (run / agents.REPLAY_BUFFER).is_file()
    assert (run / "ct_dqn_baseline.zip").is_file()


def test_a_completed_run_keeps_its_replay_buffer_only_when_asked(tmp_path):
    dqn = ["--algo", "dqn", "--env", "ct_dqn_baseline", "--no-progress", "-v", "0",
           "--eval-freq", "-1", "--save-freq", "-1", "-f", str(tmp_path), "-n", "64"]  # fmt: skip
    assert train.main(dqn) == 0
    assert train.main([*dqn, "--save-replay-buffer"]) == 0
    assert not (tmp_path / "dqn" / "ct_dqn_baseline_1" / agents.REPLAY_BUFFER).exists()
    assert (tmp_path / "dqn" / "ct_dqn_baseline_2" / agents.REPLAY_BUFFER).is_file()


def test_a_negative_wall_clock_limit_is_refused(capsys):
    with pytest.raises(SystemExit):
        train.parse_args([*EXP, "--max-wall-time", "-5"])
    assert "--max-wall-time must be 0" in capsys.readouterr().err
    from experiments.callbacks import StopTrainingOnWallTime

    with pytest.raises(ValueError, match="max_seconds"):
        StopTrainingOnWallTime(0)


def test_a_her_run_resumes_with_its_replay_buffer(tmp_path, capsys):
    # SB3's load of a HerReplayBuffer model asserts an env; -i must still read its spaces
    sac = ["--algo", "sac", "--env", "oa_sac_her_fixed", "--no-progress", "-v", "0",
           "--eval-freq", "-1", "--save-freq", "-1", "-f", str(tmp_path)]  # fmt: skip
    assert train.main([*sac, "-n", "200", "--save-replay-buffer"]) == 0
    run = tmp_path / "sac" / "oa_sac_her_fixed_1"
    assert train.main([*sac, "-n", "100", "-i", str(run / "oa_sac_her_fixed.zip")]) == 0
    assert "resumed with the replay buffer" in capsys.readouterr().out
    info = yaml.safe_load((tmp_path / "sac" / "oa_sac_her_fixed_2" / "train_info.yml").read_text())
    assert info["completed"] is True and info["n_timesteps"] >= 300


def test_the_spaces_of_a_corrupt_model_are_a_clear_error(tmp_path):
    bad = tmp_path / "bad.zip"
    bad.write_bytes(b"not a zip")
    with pytest.raises(ValueError, match="bad.zip is not a loadable model"):
        agents.saved_spaces(bad)
