"""Continue a saved agent on a longer observation: the weights of new entries start at zero.

OpenAI Five trained one policy for ten months while its observations grew, by "surgery"
(Berner et al. 2019, Dota 2 with Large Scale Deep RL, sec. 3.3): a weight that reads a new
input starts at zero, so the widened network computes exactly what the saved one did and
learns to use the new input from there. Here the new entries are appended after the saved
ones (an env argument such as ``observe_index`` or ``observe_time``), so in every weight
matrix whose input grew the saved columns come first and the new columns are zero. SB3's
``set_parameters(exact_match=False)`` does not do this: torch's ``load_state_dict`` refuses
a tensor of another shape even when not strict.

    python -m experiments.train --algo ppo --env nav_car2_random_index_best --surgery \
        -i results/trained_agents/ppo/nav_car2_random_progress_1/nav_car2_random_progress.zip
"""

from pathlib import Path

import numpy as np
import torch
from gymnasium import spaces
from stable_baselines3.common.save_util import load_from_zip_file

from experiments.agents import saved_spaces


def check_appended(old: spaces.Space, new: spaces.Space) -> None:
    """Raise ``ValueError`` unless ``new`` is ``old`` with entries appended (1-D Boxes whose
    first entries have ``old``'s bounds)."""
    if not (isinstance(old, spaces.Box) and isinstance(new, spaces.Box)):
        raise ValueError(f"surgery needs Box observations, not {old} -> {new}")
    if len(old.shape) != 1 or len(new.shape) != 1 or new.shape[0] <= old.shape[0]:
        raise ValueError(f"surgery appends entries: {old.shape} -> {new.shape} does not")
    n = old.shape[0]
    if not (np.array_equal(old.low, new.low[:n]) and np.array_equal(old.high, new.high[:n])):
        raise ValueError(
            f"the first {n} entries of the new observation have other bounds than the saved "
            "one's: the new entries are not appended after the saved ones"
        )


def widened_state(saved: dict[str, torch.Tensor], target: dict[str, torch.Tensor]) -> dict:
    """``target``'s state dict filled from ``saved``: tensors of equal shape copied, a weight
    matrix whose input dimension grew copied into its first columns, the rest zero.

    :param saved: the saved policy's ``state_dict``.
    :param target: the new policy's ``state_dict`` (its shapes are kept).
    """
    if saved.keys() != target.keys():
        missing, extra = target.keys() - saved.keys(), saved.keys() - target.keys()
        raise ValueError(f"the networks differ: new {sorted(missing)}, gone {sorted(extra)}")
    out = {}
    for name, t in target.items():
        s = saved[name]
        if s.shape == t.shape:
            out[name] = s.clone()
        elif s.dim() == 2 and s.shape[0] == t.shape[0] and s.shape[1] < t.shape[1]:
            out[name] = torch.zeros_like(t)
            out[name][:, : s.shape[1]] = s
        else:
            raise ValueError(f"{name}: a saved {tuple(s.shape)} does not widen to {tuple(t.shape)}")
    return out


def transplant(model, path: Path) -> None:
    """Give ``model`` (built for the longer observation) the policy weights of the agent
    saved at ``path`` and its step count; its optimizer starts afresh.

    :param model: an SB3 model whose observation is the saved one's with entries appended.
    :param path: the saved agent's ``.zip``.
    """
    saved = saved_spaces(path)
    if saved["action_space"] != model.action_space:
        raise ValueError(f"{path} acts in {saved['action_space']}, not {model.action_space}")
    check_appended(saved["observation_space"], model.observation_space)
    data, params, _ = load_from_zip_file(path, device="cpu")
    model.policy.load_state_dict(widened_state(params["policy"], model.policy.state_dict()))
    model.num_timesteps = int(data.get("num_timesteps", 0))
