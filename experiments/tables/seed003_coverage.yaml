table: seed003_coverage
title: 'Seed 003 Table 1: three robots covering a 20 x 20 grid, tested on 9 random maps'
source: 'seed 003 (Tan and Karakose), Table 1: each agent''s total reward and the completion on test maps
  1-7 (of 9) after training 1500 episodes; mean completion over the 9 maps 83.08 %'
metrics:
- reward_A
- reward_B
- reward_C
- completion
- complete
- steps_to_full
trajectories: 3
curves:
- y: reward
  by_agent: true
  window: 50
  name: reward_by_agent
  title: 'Seed 003 Figs. 6-8: each robot''s episode reward during training (mean of 50)'
- y: completion
  window: 50
  title: 'Seed 003 Fig. 9: completion per training episode (mean of 50)'
rows:
- row: 'test map 1: PPO + CNN, shared policy, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  env_kwargs:
    map_name: test1
  n_episodes: 100
  curve_label: PPO, fig4 (shared)
  paper:
    reward_A: 6.1
    reward_B: -1.25
    reward_C: 16.8
    completion: 0.915
  deterministic: false
- row: 'test map 2: PPO + CNN, shared policy, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  env_kwargs:
    map_name: test2
  n_episodes: 100
  curve_label: PPO, fig4 (shared)
  paper:
    reward_A: 8.9
    reward_B: 16.1
    reward_C: 8.95
    completion: 0.906
  deterministic: false
- row: 'test map 3: PPO + CNN, shared policy, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  env_kwargs:
    map_name: test3
  n_episodes: 100
  curve_label: PPO, fig4 (shared)
  paper:
    reward_A: 1.25
    reward_B: 5.35
    reward_C: 8.35
    completion: 0.84
  deterministic: false
- row: 'test map 4: PPO + CNN, shared policy, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  env_kwargs:
    map_name: test4
  n_episodes: 100
  curve_label: PPO, fig4 (shared)
  paper:
    reward_A: 8.05
    reward_B: -7.2
    reward_C: 12.8
    completion: 0.773
  deterministic: false
- row: 'test map 5: PPO + CNN, shared policy, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  env_kwargs:
    map_name: test5
  n_episodes: 100
  curve_label: PPO, fig4 (shared)
  paper:
    reward_A: 12.7
    reward_B: -38
    reward_C: 0.35
    completion: 0.754
  deterministic: false
- row: 'test map 6: PPO + CNN, shared policy, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  env_kwargs:
    map_name: test6
  n_episodes: 100
  curve_label: PPO, fig4 (shared)
  paper:
    reward_A: 14.7
    reward_B: -4.8
    reward_C: 10.1
    completion: 0.847
  deterministic: false
- row: 'test map 7: PPO + CNN, shared policy, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  env_kwargs:
    map_name: test7
  n_episodes: 100
  curve_label: PPO, fig4 (shared)
  paper:
    reward_A: 7.15
    reward_B: 6.35
    reward_C: 9.05
    completion: 0.832
  deterministic: false
- row: 'test map 8: PPO + CNN, shared policy, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  env_kwargs:
    map_name: test8
  n_episodes: 100
  curve_label: PPO, fig4 (shared)
  deterministic: false
- row: 'test map 9: PPO + CNN, shared policy, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  env_kwargs:
    map_name: test9
  n_episodes: 100
  curve_label: PPO, fig4 (shared)
  deterministic: false
- row: 'all 9 test maps (the 100 episodes of each above): PPO, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  pool:
  - 'test map 1: PPO + CNN, shared policy, trained on fig4'
  - 'test map 2: PPO + CNN, shared policy, trained on fig4'
  - 'test map 3: PPO + CNN, shared policy, trained on fig4'
  - 'test map 4: PPO + CNN, shared policy, trained on fig4'
  - 'test map 5: PPO + CNN, shared policy, trained on fig4'
  - 'test map 6: PPO + CNN, shared policy, trained on fig4'
  - 'test map 7: PPO + CNN, shared policy, trained on fig4'
  - 'test map 8: PPO + CNN, shared policy, trained on fig4'
  - 'test map 9: PPO + CNN, shared policy, trained on fig4'
  paper:
    completion: 0.8308
  trajectories: 0
notes: 'The paper trains one shared policy (parameter sharing, its section II.B) and plots

  each robot''s reward (agents A, B and C); we read its Figs. 6-8 as three robots of one policy,

  not three policies, so there is no independent-policies row. Our maps: fig4 is our reading of

  the illegible Fig. 4 (obstacle blocks on about 12 % of the cells); the 9 test maps are random

  blocks on about 10 % of the cells, drawn once from seeds 3001-3009 and stored in

  envs/core/grids/. Robots start on random free cells each episode. Training: 2.25M agent-steps

  = the seed''s 1500 episodes x 500 steps x 3 robots; PPO with the seed''s horizon 128, minibatch 64,

  clip 0.2, gamma 0.99, and 4 epochs (a CPU budget). The reward per robot is the seed''s list;

  completing the grid pays each robot +200, so a completing episode''s reward is far above the

  paper''s (its Table 1 rewards, -38 to 17, are those of episodes that did not complete).

  The PPO rows act by sampling from the policy, as Unity ML-Agents (whose parameter names the seed uses:
  time horizon, batch size) does at inference; the argmax policy, which gets stuck in loops on maps it
  has not seen, and the training map fig4 itself are rows of seed003_coverage_beyond.

  The rows beyond the paper (the egocentric view, MaskablePPO, the scripted frontier greedy) and their
  claims are in seed003_coverage_beyond, those trained on a new random map every episode in seed003_random_maps
  (make reproduce-beyond).'
