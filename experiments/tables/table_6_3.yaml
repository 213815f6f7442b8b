table: table_6_3
title: "Table 6.3: one car-like robot in the corridor of Fig. 6.7"
source: "seed 001 (Bekbolinov 2024), Table 6.3: 100 episodes"
metrics: [success, collision_world, collision_agent, timeout]
rows:
  - row: 1 car, corridor of Fig. 6.7
    experiment: nav_car1_corridor
    algo: ppo
    agent: results/trained_agents/ppo/nav_car1_corridor_1/nav_car1_corridor.zip
    paper: {success: 0.97, collision_world: 0.02, timeout: 0.01}
notes: >-
  Ours: a corridor 500 px wide with three blocks jutting out from alternate sides;
  the car starts jittered by 30 px and 30 degrees. Trained 600k agent-steps with
  eq. 4.5's step-to-step change and Table 6.1's weights.
