table: table_6_4
title: "Table 6.4: two car-like robots on the random maps of Fig. 6.9"
source: "seed 001 (Bekbolinov 2024), Table 6.4: 100 episodes"
metrics: [success, collision_world, collision_agent, timeout]
rows:
  - row: 2 cars, random maps of Fig. 6.9 (Table 6.1 weights, 6M agent-steps)
    experiment: nav_car2_random
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_2/nav_car2_random.zip
    paper: {success: 0.345, collision_world: 0.07, collision_agent: 0.05, timeout: 0.535}
  - row: 2 cars, robot-robot penalty 10 (resumed from the 6M agent, 3M more)
    experiment: nav_car2_random_penalty
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_penalty_1/nav_car2_random_penalty.zip
    paper: {success: 0.345, collision_world: 0.07, collision_agent: 0.05, timeout: 0.535}
  - row: 2 cars, robot-robot and wall penalties 10 (resumed from the row above, 3M more)
    experiment: nav_car2_random_penalties
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_penalties_1/nav_car2_random_penalties.zip
    paper: {success: 0.345, collision_world: 0.07, collision_agent: 0.05, timeout: 0.535}
  - row: 2 cars, robot-robot penalty 10, laser penalty 1 (resumed from the penalty-10 row, 3M more)
    experiment: nav_car2_random_clearance
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_clearance_1/nav_car2_random_clearance.zip
    paper: {success: 0.345, collision_world: 0.07, collision_agent: 0.05, timeout: 0.535}
  - row: 2 cars, robot-robot penalty 10, distance reward 2 (resumed from the penalty-10 row, 3M more)
    experiment: nav_car2_random_progress
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_progress_1/nav_car2_random_progress.zip
    paper: {success: 0.345, collision_world: 0.07, collision_agent: 0.05, timeout: 0.535}
notes: >-
  The thesis's random maps (Fig. 6.9) are not described beyond "selected randomly";
  ours draw one to three boxes (60-140 px) between the cars' starts and goals every
  episode, and goals in random order, so the cars' paths cross in half of the
  episodes. Cars cannot reverse, as in the thesis. Trained 3M agent-steps with
  eq. 4.5's step-to-step change and Table 6.1's weights, then 3M more resumed from
  it. Most failures are the two cars colliding where their paths cross: Table 6.1's
  collision penalty (-1.5) is small beside the progress reward. They do see each
  other (make visibility: the other car is hit by a beam in every step within 6 m,
  and was seen before every car-car collision), so the next rows change the penalty,
  not the sensing (the task stays fixed; only reward weights and budget change): the
  robot-robot penalty at 10, then the wall penalty at 10 too, each resumed for 3M
  agent-steps. The first helped (fewer car-car collisions, more arrivals); the second
  is a dead end: with both penalties at 10 the cars hang back and time out. The reward weights were not tuned for the cars (the Optuna study tuned
  the circle robots' task). Two more tries from the penalty-10 row, 3M agent-steps each:
  with the penalty at 10 the cars that time out stand still 41% of their steps, and a
  quarter of the cars hit walls (make time-loss, results/tables/time_loss_nav_car2_random_penalty.md).
  A laser penalty l_neg of 1 (eq. 4.3; Table 6.1: 0.2), to keep them off walls, made them
  hit walls more and time out less; a distance reward r_dist_max of 2 (eq. 4.5; Table 6.1:
  0.75), so that standing forgoes more, changed success within its interval. 60% is not
  reached: the cars' collisions with walls remain the main failure.
