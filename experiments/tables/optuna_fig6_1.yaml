table: optuna_fig6_1
part: beyond
folder: optuna
title: "Optuna: tuned reward weights against Table 6.1's, three circle robots on the Fig. 6.1 map"
source: "seed 001 (Bekbolinov 2024), Table 6.2 for the paper column; both agents: PPO, same seed, same budget"
metrics: [success, collision_world, collision_agent, timeout]
rows:
  - row: Table 6.1 weights (the shipped agent)
    experiment: nav_circle3_fig6_1
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle3_fig6_1_1/nav_circle3_fig6_1.zip
    paper: {success: 0.78, collision_world: 0.0066, collision_agent: 0.04, timeout: 0.1733}
  - row: weights of the best Optuna trial
    experiment: nav_circle3_fig6_1_tuned
    config: results/optuna/nav_circle3_fig6_1_rewards_best.yml
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_1/nav_circle3_fig6_1_tuned.zip
    paper: {success: 0.78, collision_world: 0.0066, collision_agent: 0.04, timeout: 0.1733}
