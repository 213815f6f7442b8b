table: fig_6_4
title: "Fig. 6.4 / chapter 7: one circle robot, no obstacles"
source: "seed 001 (Bekbolinov 2024), chapter 7: 'a success rate of 100% for the Circle agent'"
metrics: [success, collision_world, collision_agent, timeout]
rows:
  - row: 1 circle robot, empty map
    experiment: nav_circle1_empty
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle1_empty_1/nav_circle1_empty.zip
    paper: {success: 1.0}
  - row: 1 circle robot, empty map, eq. 4.5 as printed (per-step distance reward)
    experiment: nav_circle1_empty_printed
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle1_empty_printed_1/nav_circle1_empty_printed.zip
    paper: {success: 1.0}
notes: >-
  With eq. 4.5 as printed the robot learns to circle just outside the goal, which
  pays about 0.7 a step, instead of arriving (+2 once): every episode times out.
