"""Policies with memory on the evaluation paths: each robot slot keeps its own state,
reset at its episode start (experiments/policy_memory.py), so sb3-contrib's RecurrentPPO
is evaluated as it acted in training."""

import numpy as np
from sb3_contrib import RecurrentPPO

import envs
from experiments.evaluate import run_episodes
from experiments.policy_memory import PolicyMemory
from experiments.vectorize import make_vec_env


class StepCounter:
    """A stand-in recurrent policy: its action is the steps since its episode started."""

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        n = len(observation)
        count = np.zeros((1, n, 1)) if state is None else state[0].copy()
        count[0, np.asarray(episode_start, dtype=bool), 0] = 0.0
        return count[0, :, 0].astype(int), (count + 1, count + 1)


def test_each_key_keeps_its_own_state_across_reordered_and_shrinking_batches():
    memory, model = PolicyMemory(), StepCounter()
    obs = np.zeros((3, 2))
    assert memory.predict(model, obs, ["a", "b", "c"], True).tolist() == [0, 0, 0]
    assert memory.predict(model, obs, ["c", "a", "b"], True).tolist() == [1, 1, 1]
    memory.forget("b")  # b's episode ended; a new robot "d" joins
    assert memory.predict(model, obs, ["a", "d", "c"], True).tolist() == [2, 0, 2]
    assert memory.predict(model, obs[:1], ["d"], True).tolist() == [1]


def test_feed_forward_policies_pass_through():
    class FeedForward:
        def predict(self, observation, state=None, episode_start=None, deterministic=True):
            assert state is None
            return np.arange(len(observation)), None

    memory = PolicyMemory()
    for _ in range(2):
        assert memory.predict(FeedForward(), np.zeros((2, 1)), [0, 1], True).tolist() == [0, 1]


def test_recurrent_ppo_is_evaluated_with_each_robots_own_lstm_state():
    """run_episodes (one env copy) plays exactly what a hand-written loop plays that keeps
    the three robots' LSTM states in its own arrays and resets none mid-episode."""
    env_id, kwargs = "multi_robot_navigation_v0", {"map_name": "fig6_1", "max_steps": 40}
    venv = make_vec_env(env_id, kwargs, 1, seed=0)
    model = RecurrentPPO("MlpLstmPolicy", venv, n_steps=16, batch_size=48, seed=0,
                         policy_kwargs={"lstm_hidden_size": 8}, device="cpu")  # fmt: skip
    model.learn(96)
    venv.close()
    episodes = run_episodes(model, env_id, kwargs, 2, seed=7, n_parallel=1)
    for k, episode in enumerate(episodes):
        env = envs.make(env_id, **kwargs)
        obs, _ = env.reset(seed=7 + k)
        names, state, start, finals = list(env.possible_agents), None, None, {}
        while env.agents:
            live = [names.index(a) for a in env.agents]
            batch = np.stack([obs[a] for a in env.agents])
            full = np.zeros((len(names), *batch.shape[1:]), batch.dtype)
            full[live] = batch
            start = np.ones(len(names), bool) if start is None else np.zeros(len(names), bool)
            actions, state = model.predict(full, state=state, episode_start=start,
                                           deterministic=True)  # fmt: skip
            obs, _, terms, truncs, infos = env.step({names[i]: actions[i] for i in live})
            finals.update({a: i for a, i in infos.items() if terms[a] or truncs[a]})
        assert {a: (i["outcome"], i["steps"]) for a, i in finals.items()} == {
            a: (i["outcome"], i["steps"]) for a, i in episode["robots"].items()
        }
