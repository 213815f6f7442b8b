table: seed003_coverage_beyond
title: 'Seed 003 beyond the paper: the egocentric view, MaskablePPO and the scripted frontier greedy on
  the 9 test maps'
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
claims:
- claim: 'the paper''s recipe (one training map) reaches the paper''s 83.08% mean completion on the 9 test maps (ours with the egocentric view)'
  metric: completion
  a: 'all 9 test maps: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  holds_if: a >= 0.8308
- claim: 'trained on fig4, the egocentric view completes more of the unseen maps than the absolute view'
  metric: completion
  a: 'all 9 test maps: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  b: 'all 9 test maps (the 100 episodes of each above): PPO, trained on fig4'
  holds_if: a better than b
- claim: 'the best learned row reaches 90% mean completion on the 9 test maps (MaskablePPO, 3 training seeds pooled; issue 17''s target, beyond the paper)'
  metric: completion
  a: 'all 9 test maps: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  holds_if: a >= 0.90
- claim: 'masking the refused moves completes more of the test maps than the unmasked egocentric PPO (3 training seeds each, beyond the paper)'
  metric: completion
  a: 'all 9 test maps: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  b: 'all 9 test maps: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  holds_if: a better than b
- claim: 'the best learned row completes some test episodes in full: at least 1% of them (MaskablePPO, 3 training seeds pooled; issue 17''s target)'
  metric: complete
  a: 'all 9 test maps: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  holds_if: a >= 0.01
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
  trajectories: 0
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
  trajectories: 0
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
  trajectories: 0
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
  trajectories: 0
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
  trajectories: 0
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
  trajectories: 0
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
  trajectories: 0
- row: 'test map 8: PPO + CNN, shared policy, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  env_kwargs:
    map_name: test8
  n_episodes: 100
  curve_label: PPO, fig4 (shared)
  deterministic: false
  trajectories: 0
- row: 'test map 9: PPO + CNN, shared policy, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  env_kwargs:
    map_name: test9
  n_episodes: 100
  curve_label: PPO, fig4 (shared)
  deterministic: false
  trajectories: 0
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
- row: 'all 9 test maps (20 episodes each): PPO, trained on fig4, deterministic actions (argmax)'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  env_kwargs:
    map_name: test
  n_episodes: 180
  deterministic: true
  trajectories: 0
- row: 'the training map fig4: PPO, trained on fig4'
  experiment: cov_fig4
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip
  n_episodes: 100
  deterministic: false
- row: 'test map 1: PPO, egocentric view, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test1
  n_episodes: 100
  paper:
    completion: 0.915
  curve_label: PPO, fig4, egocentric (shared)
  deterministic: false
  trajectories: 3
- row: 'test map 2: PPO, egocentric view, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test2
  n_episodes: 100
  paper:
    completion: 0.906
  deterministic: false
  trajectories: 0
- row: 'test map 3: PPO, egocentric view, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test3
  n_episodes: 100
  paper:
    completion: 0.84
  deterministic: false
  trajectories: 0
- row: 'test map 4: PPO, egocentric view, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test4
  n_episodes: 100
  paper:
    completion: 0.773
  deterministic: false
  trajectories: 0
- row: 'test map 5: PPO, egocentric view, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test5
  n_episodes: 100
  paper:
    completion: 0.754
  deterministic: false
  trajectories: 0
- row: 'test map 6: PPO, egocentric view, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test6
  n_episodes: 100
  paper:
    completion: 0.847
  deterministic: false
  trajectories: 0
- row: 'test map 7: PPO, egocentric view, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test7
  n_episodes: 100
  paper:
    completion: 0.832
  deterministic: false
  trajectories: 0
- row: 'test map 8: PPO, egocentric view, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test8
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 9: PPO, egocentric view, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test9
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'all 9 test maps (the 100 episodes of each above): PPO, egocentric view, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 1: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 2: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 3: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 4: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 5: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 6: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 7: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 8: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 9: PPO, egocentric view, trained on fig4 (beyond the paper)'
  paper:
    completion: 0.8308
  trajectories: 0
- row: 'the training map fig4: PPO, egocentric view, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 1: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test1
  n_episodes: 100
  curve_label: 'PPO, fig4, egocentric (shared), seed 1'
  deterministic: false
  trajectories: 0
- row: 'test map 2: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test2
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 3: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test3
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 4: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test4
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 5: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test5
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 6: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test6
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 7: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test7
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 8: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test8
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 9: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test9
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'all 9 test maps (the 100 episodes of each above): PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_2/cov_fig4_ego.zip
  pool:
  - 'test map 1: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 2: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 3: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 4: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 5: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 6: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 7: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 8: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 9: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  trajectories: 0
- row: 'test map 1: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test1
  n_episodes: 100
  curve_label: 'PPO, fig4, egocentric (shared), seed 2'
  deterministic: false
  trajectories: 0
- row: 'test map 2: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test2
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 3: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test3
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 4: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test4
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 5: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test5
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 6: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test6
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 7: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test7
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 8: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test8
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 9: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test9
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'all 9 test maps (the 100 episodes of each above): PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_3/cov_fig4_ego.zip
  pool:
  - 'test map 1: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 2: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 3: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 4: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 5: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 6: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 7: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 8: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 9: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  trajectories: 0
- row: 'test map 1: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 1: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 1: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 1: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.915
  trajectories: 0
- row: 'test map 2: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 2: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 2: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 2: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.906
  trajectories: 0
- row: 'test map 3: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 3: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 3: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 3: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.84
  trajectories: 0
- row: 'test map 4: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 4: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 4: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 4: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.773
  trajectories: 0
- row: 'test map 5: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 5: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 5: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 5: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.754
  trajectories: 0
- row: 'test map 6: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 6: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 6: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 6: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.847
  trajectories: 0
- row: 'test map 7: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 7: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 7: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 7: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.832
  trajectories: 0
- row: 'test map 8: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 8: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 8: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 8: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  trajectories: 0
- row: 'test map 9: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 9: PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'test map 9: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 9: PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  trajectories: 0
- row: 'all 9 test maps: PPO, egocentric view, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'all 9 test maps (the 100 episodes of each above): PPO, egocentric view, trained on fig4 (beyond the paper)'
  - 'all 9 test maps (the 100 episodes of each above): PPO, egocentric view, trained on fig4 (beyond the paper): training seed 1'
  - 'all 9 test maps (the 100 episodes of each above): PPO, egocentric view, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.8308
  trajectories: 0
- row: 'test map 1: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test1
  n_episodes: 100
  paper:
    completion: 0.915
  curve_label: 'MaskablePPO, fig4, egocentric (shared)'
  deterministic: false
  trajectories: 0
- row: 'test map 2: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test2
  n_episodes: 100
  paper:
    completion: 0.906
  deterministic: false
  trajectories: 0
- row: 'test map 3: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test3
  n_episodes: 100
  paper:
    completion: 0.84
  deterministic: false
  trajectories: 0
- row: 'test map 4: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test4
  n_episodes: 100
  paper:
    completion: 0.773
  deterministic: false
  trajectories: 0
- row: 'test map 5: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test5
  n_episodes: 100
  paper:
    completion: 0.754
  deterministic: false
  trajectories: 0
- row: 'test map 6: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test6
  n_episodes: 100
  paper:
    completion: 0.847
  deterministic: false
  trajectories: 0
- row: 'test map 7: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test7
  n_episodes: 100
  paper:
    completion: 0.832
  deterministic: false
  trajectories: 0
- row: 'test map 8: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test8
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 9: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  env_kwargs:
    map_name: test9
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'all 9 test maps (the 100 episodes of each above): MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 1: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 2: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 3: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 4: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 5: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 6: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 7: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 8: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 9: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  paper:
    completion: 0.8308
  trajectories: 0
- row: 'the training map fig4: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 1: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test1
  n_episodes: 100
  curve_label: 'MaskablePPO, fig4, egocentric (shared), seed 1'
  deterministic: false
  trajectories: 0
- row: 'test map 2: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test2
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 3: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test3
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 4: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test4
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 5: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test5
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 6: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test6
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 7: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test7
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 8: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test8
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 9: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_2/cov_fig4_ego.zip
  env_kwargs:
    map_name: test9
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'all 9 test maps (the 100 episodes of each above): MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_2/cov_fig4_ego.zip
  pool:
  - 'test map 1: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 2: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 3: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 4: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 5: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 6: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 7: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 8: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 9: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  paper:
    completion: 0.8308
  trajectories: 0
- row: 'test map 1: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test1
  n_episodes: 100
  curve_label: 'MaskablePPO, fig4, egocentric (shared), seed 2'
  deterministic: false
  trajectories: 0
- row: 'test map 2: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test2
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 3: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test3
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 4: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test4
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 5: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test5
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 6: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test6
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 7: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test7
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 8: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test8
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 9: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_3/cov_fig4_ego.zip
  env_kwargs:
    map_name: test9
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'all 9 test maps (the 100 episodes of each above): MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_3/cov_fig4_ego.zip
  pool:
  - 'test map 1: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 2: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 3: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 4: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 5: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 6: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 7: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 8: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  - 'test map 9: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.8308
  trajectories: 0
- row: 'test map 1: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 1: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 1: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 1: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.915
  trajectories: 0
- row: 'test map 2: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 2: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 2: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 2: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.906
  trajectories: 0
- row: 'test map 3: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 3: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 3: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 3: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.84
  trajectories: 0
- row: 'test map 4: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 4: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 4: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 4: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.773
  trajectories: 0
- row: 'test map 5: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 5: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 5: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 5: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.754
  trajectories: 0
- row: 'test map 6: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 6: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 6: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 6: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.847
  trajectories: 0
- row: 'test map 7: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 7: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 7: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 7: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.832
  trajectories: 0
- row: 'test map 8: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 8: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 8: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 8: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  trajectories: 0
- row: 'test map 9: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'test map 9: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'test map 9: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'test map 9: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  trajectories: 0
- row: 'all 9 test maps: MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seeds 0, 1 and 2 pooled'
  experiment: cov_fig4_ego
  algo: ppo_mask
  agent: results/trained_agents/ppo_mask/cov_fig4_ego_1/cov_fig4_ego.zip
  pool:
  - 'all 9 test maps (the 100 episodes of each above): MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper)'
  - 'all 9 test maps (the 100 episodes of each above): MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 1'
  - 'all 9 test maps (the 100 episodes of each above): MaskablePPO, egocentric view, refused moves masked, trained on fig4 (beyond the paper): training seed 2'
  paper:
    completion: 0.8308
  trajectories: 0
- row: 'all 9 test maps (100 episodes each): frontier greedy, scripted, no learning'
  experiment: cov_frontier
  algo: frontier_greedy
  agent: results/trained_agents/frontier_greedy/cov_frontier_1/cov_frontier.zip
  env_kwargs:
    map_name: test
  n_episodes: 900
notes: 'Rows beyond the paper. The paper''s setup (the maps, the training budget, sampled actions) is
  in seed003_coverage (make reproduce-table); its PPO + CNN rows on the 9 test maps are repeated here
  because the claims below compare against them.

  The egocentric rows (beyond the paper, issue 17): the absolute-view agent memorises fig4 (its obstacle
  channel never changes there, so it carries nothing) and pushes into walls on maps it has not seen. These
  rows observe the same 4 channels in a 25 x 25 window centred on the robot, cells beyond the grid marked
  as obstacle (envs/swarm_coverage.py, view and view_size: +-12 cells, the whole grid from its centre),
  through EgoGridCNN (experiments/policies/grid_cnn.py: the three convolutions, then the last feature
  map''s global max and mean, its centre 3 x 3 cells and the raw 3 x 3 cells round the robot; no weight
  tied to a place of the map). The paper''s recipe otherwise: fig4 alone, 2.25M agent-steps, the PPO settings
  above; training seeds 0, 1 and 2 (seed 0 in 137.3 minutes on one core beside other trainings; seeds
  1 and 2 in 2764 and 2756 s, two at a time, session 19). Each test map''s three seeds, and all 9 maps'',
  are pooled in rows of their own, which give each seed''s value, the mean and the range; the absolute
  view has one training seed, so the claim comparing the two views rests on three seeds against one. Seed
  0 covers 93.6% of the test maps and completes none. Where seed 0 stalls (make coverage-diagnosis COV_EXP=cov_fig4_ego,
  results/tables/coverage_diagnosis_cov_fig4_ego.md, 5 episodes a map): the last 121-221 of its 500 steps
  cover no new cell, 25-43% of its moves then undo the one before (pacing to and fro), and the nearest
  uncovered cell lies a median 2-9 cells away, inside its +-12 window but beyond what its centre read-out
  reaches (about +-6 cells), where global pooling keeps that an uncovered cell exists and not which way.
  The next try, not trained yet: zoo_configs/ppo.yml cov_fig4_ego_dir, the same with EgoGridCNN''s directions
  (the last feature map pooled over the four half-windows beyond the robot''s row and column).

  The MaskablePPO rows (beyond the paper, issue 17): zoo_configs/ppo_mask.yml''s cov_fig4_ego, sb3-contrib''s
  MaskablePPO with one change on the egocentric PPO rows: the robots choose only among the moves the env''s
  action_masks() allows (on the grid, out of obstacles), in training and at test, so no move is refused.
  Training seeds 0, 1 and 2 (2807, 3107 and 2893 s, each beside another training), pooled per map and
  over all 9 maps like the egocentric rows.

  The rows trained on a new random map every episode (beyond the paper) are in seed003_random_maps.'
part: beyond
