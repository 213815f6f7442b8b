table: seed003_random_maps
title: 'Seed 003, beyond the paper: coverage policies trained on a new random map every episode, tested on the 9 test maps'
source: 'seed 003 (Tan and Karakose), Table 1: the paper trains on its one map (Fig. 4) only; its mean completion over
  the 9 test maps, 83.08 %, is the reference. These rows train on a new random map every episode instead'
metrics:
- reward_A
- reward_B
- reward_C
- completion
- complete
- steps_to_full
trajectories: 3
curves:
- y: completion
  window: 50
  title: 'Seed 003, random training maps: completion per training episode (mean of 50)'
rows:
- row: 'test map 1: PPO trained on a new random map every episode (beyond the paper)'
  experiment: cov_random
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_1/cov_random.zip
  env_kwargs:
    map_name: test1
  n_episodes: 100
  curve_label: PPO, random maps (shared)
  deterministic: false
  trajectories: 3
- row: 'test map 2: PPO trained on a new random map every episode (beyond the paper)'
  experiment: cov_random
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_1/cov_random.zip
  env_kwargs:
    map_name: test2
  n_episodes: 100
  curve_label: PPO, random maps (shared)
  deterministic: false
  trajectories: 0
- row: 'test map 3: PPO trained on a new random map every episode (beyond the paper)'
  experiment: cov_random
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_1/cov_random.zip
  env_kwargs:
    map_name: test3
  n_episodes: 100
  curve_label: PPO, random maps (shared)
  deterministic: false
  trajectories: 3
- row: 'test map 4: PPO trained on a new random map every episode (beyond the paper)'
  experiment: cov_random
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_1/cov_random.zip
  env_kwargs:
    map_name: test4
  n_episodes: 100
  curve_label: PPO, random maps (shared)
  deterministic: false
  trajectories: 0
- row: 'test map 5: PPO trained on a new random map every episode (beyond the paper)'
  experiment: cov_random
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_1/cov_random.zip
  env_kwargs:
    map_name: test5
  n_episodes: 100
  curve_label: PPO, random maps (shared)
  deterministic: false
  trajectories: 0
- row: 'test map 6: PPO trained on a new random map every episode (beyond the paper)'
  experiment: cov_random
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_1/cov_random.zip
  env_kwargs:
    map_name: test6
  n_episodes: 100
  curve_label: PPO, random maps (shared)
  deterministic: false
  trajectories: 3
- row: 'test map 7: PPO trained on a new random map every episode (beyond the paper)'
  experiment: cov_random
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_1/cov_random.zip
  env_kwargs:
    map_name: test7
  n_episodes: 100
  curve_label: PPO, random maps (shared)
  deterministic: false
  trajectories: 0
- row: 'test map 8: PPO trained on a new random map every episode (beyond the paper)'
  experiment: cov_random
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_1/cov_random.zip
  env_kwargs:
    map_name: test8
  n_episodes: 100
  curve_label: PPO, random maps (shared)
  deterministic: false
  trajectories: 0
- row: 'test map 9: PPO trained on a new random map every episode (beyond the paper)'
  experiment: cov_random
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_1/cov_random.zip
  env_kwargs:
    map_name: test9
  n_episodes: 100
  curve_label: PPO, random maps (shared)
  deterministic: false
  trajectories: 0
- row: 'all 9 test maps (the 100 episodes of each above): PPO trained on random maps (beyond the paper)'
  experiment: cov_random
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_1/cov_random.zip
  pool:
  - 'test map 1: PPO trained on a new random map every episode (beyond the paper)'
  - 'test map 2: PPO trained on a new random map every episode (beyond the paper)'
  - 'test map 3: PPO trained on a new random map every episode (beyond the paper)'
  - 'test map 4: PPO trained on a new random map every episode (beyond the paper)'
  - 'test map 5: PPO trained on a new random map every episode (beyond the paper)'
  - 'test map 6: PPO trained on a new random map every episode (beyond the paper)'
  - 'test map 7: PPO trained on a new random map every episode (beyond the paper)'
  - 'test map 8: PPO trained on a new random map every episode (beyond the paper)'
  - 'test map 9: PPO trained on a new random map every episode (beyond the paper)'
  trajectories: 0
- row: 'test map 1: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  experiment: cov_random_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_ego_1/cov_random_ego.zip
  env_kwargs:
    map_name: test1
  n_episodes: 100
  curve_label: 'PPO, random maps, egocentric (shared)'
  deterministic: false
  trajectories: 3
- row: 'test map 2: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  experiment: cov_random_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_ego_1/cov_random_ego.zip
  env_kwargs:
    map_name: test2
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 3: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  experiment: cov_random_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_ego_1/cov_random_ego.zip
  env_kwargs:
    map_name: test3
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 4: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  experiment: cov_random_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_ego_1/cov_random_ego.zip
  env_kwargs:
    map_name: test4
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 5: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  experiment: cov_random_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_ego_1/cov_random_ego.zip
  env_kwargs:
    map_name: test5
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 6: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  experiment: cov_random_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_ego_1/cov_random_ego.zip
  env_kwargs:
    map_name: test6
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 7: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  experiment: cov_random_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_ego_1/cov_random_ego.zip
  env_kwargs:
    map_name: test7
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 8: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  experiment: cov_random_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_ego_1/cov_random_ego.zip
  env_kwargs:
    map_name: test8
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'test map 9: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  experiment: cov_random_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_ego_1/cov_random_ego.zip
  env_kwargs:
    map_name: test9
  n_episodes: 100
  deterministic: false
  trajectories: 0
- row: 'all 9 test maps (the 100 episodes of each above): PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  experiment: cov_random_ego
  algo: ppo
  agent: results/trained_agents/ppo/cov_random_ego_1/cov_random_ego.zip
  pool:
  - 'test map 1: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  - 'test map 2: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  - 'test map 3: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  - 'test map 4: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  - 'test map 5: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  - 'test map 6: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  - 'test map 7: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  - 'test map 8: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  - 'test map 9: PPO, egocentric view, trained on a new random map every episode, 6M agent-steps (beyond the paper)'
  trajectories: 0
- row: 'all 9 test maps (100 episodes each): frontier greedy, scripted, no learning'
  experiment: cov_frontier
  algo: frontier_greedy
  agent: results/trained_agents/frontier_greedy/cov_frontier_1/cov_frontier.zip
  env_kwargs:
    map_name: test
  n_episodes: 900
notes: 'Beyond the paper: the agents of these rows train on a new random map every episode (the
  env''s map_name random: blocks on about 10 % of the cells, like the test maps, drawn from the
  episode''s seed), so no single map can be memorised. The absolute-view row is seed 003''s recipe
  otherwise (zoo_configs/ppo.yml cov_random: 2.25M agent-steps, the whole 20 x 20 grid observed
  through GridCNN). The egocentric row (cov_random_ego, issue 17) observes the 25 x 25 window
  centred on the robot through EgoGridCNN, as seed003_coverage''s egocentric rows, and trains
  6M agent-steps (8047 s beside other work, session 20). One training seed each, so no claim compares them. The 9 test maps are those of
  seed003_coverage (envs/core/grids/), tested with 100 episodes each (sampled actions, test seeds
  1000000...); the frontier greedy (scripted) is the reference a learner should approach.'
part: beyond
