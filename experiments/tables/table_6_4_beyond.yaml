table: table_6_4_beyond
part: beyond
title: "Table 6.4 beyond the thesis: the reward tries for two car-like robots on the random maps of Fig. 6.9"
source: "seed 001 (Bekbolinov 2024), Table 6.4: 100 episodes"
metrics: [success, collision_world, collision_agent, timeout]
rows:
  - row: 2 cars, robot-robot penalty 10 (resumed from the 6M agent, 3M more)
    experiment: nav_car2_random_penalty
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_penalty_1/nav_car2_random_penalty.zip
    paper: &table_6_4 {success: 0.345, collision_world: 0.07, collision_agent: 0.05, timeout: 0.535}
    trajectories: 0
  - row: 2 cars, robot-robot and wall penalties 10 (resumed from the row above, 3M more)
    experiment: nav_car2_random_penalties
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_penalties_1/nav_car2_random_penalties.zip
    paper: *table_6_4
  - row: 2 cars, robot-robot penalty 10, laser penalty 1 (resumed from the penalty-10 row, 3M more)
    experiment: nav_car2_random_clearance
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_clearance_1/nav_car2_random_clearance.zip
    paper: *table_6_4
  - row: 2 cars, robot-robot penalty 10, distance reward 2 (resumed from the penalty-10 row, 3M more)
    experiment: nav_car2_random_progress
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_progress_1/nav_car2_random_progress.zip
    paper: *table_6_4
notes: >-
  The map, the first rows and why the penalty changed are in table_6_4 (make
  reproduce-table); its penalty-10 row is repeated here, since every try below resumes
  from it, for 3M agent-steps each. The wall penalty at 10 too is a dead end: with both
  penalties at 10 the cars hang back and time out. With the robot-robot penalty at 10
  the cars that time out stand still 41% of their steps, and a quarter of the cars hit
  walls (make time-loss, results/tables/time_loss_nav_car2_random_penalty.md). A laser
  penalty l_neg of 1 (eq. 4.3; Table 6.1: 0.2), to keep them off walls, made them hit
  walls more and time out less; a distance reward r_dist_max of 2 (eq. 4.5; Table 6.1:
  0.75), so that standing forgoes more, changed success within its interval. 60% is not
  reached: the cars' collisions with walls remain the main failure.
