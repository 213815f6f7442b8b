table: table_6_2
title: "Table 6.2: three circle robots on the map of Fig. 6.1"
source: "seed 001 (Bekbolinov 2024), Table 6.2: 100 episodes after 1300 epochs"
metrics: [success, collision_world, collision_agent, timeout]
rows:
  - row: 3 circle robots, Fig. 6.1 map
    experiment: nav_circle3_fig6_1
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle3_fig6_1_1/nav_circle3_fig6_1.zip
    paper: {success: 0.78, collision_world: 0.0066, collision_agent: 0.04, timeout: 0.1733}
  - row: 3 circle robots, Fig. 6.1 map, eq. 4.5 as printed (per-step distance reward)
    experiment: nav_circle3_fig6_1_printed
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle3_fig6_1_printed_1/nav_circle3_fig6_1_printed.zip
    paper: {success: 0.78, collision_world: 0.0066, collision_agent: 0.04, timeout: 0.1733}
