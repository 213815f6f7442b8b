table: table_6_4
title: "Table 6.4: two car-like robots on the random maps of Fig. 6.9"
source: "seed 001 (Bekbolinov 2024), Table 6.4: 100 episodes"
metrics: [success, collision_world, collision_agent, timeout]
rows:
  - row: 2 cars, random maps of Fig. 6.9 (Table 6.1 weights, 6M agent-steps)
    experiment: nav_car2_random
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_2/nav_car2_random.zip
    paper: &table_6_4 {success: 0.345, collision_world: 0.07, collision_agent: 0.05, timeout: 0.535}
  - row: 2 cars, robot-robot penalty 10 (resumed from the 6M agent, 3M more)
    experiment: nav_car2_random_penalty
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_penalty_1/nav_car2_random_penalty.zip
    paper: *table_6_4
notes: >-
  The thesis's random maps (Fig. 6.9) are not described beyond "selected randomly";
  ours draw one to three boxes (60-140 px) between the cars' starts and goals every
  episode, and goals in random order, so the cars' paths cross in half of the
  episodes. Cars cannot reverse, as in the thesis. Trained 3M agent-steps with
  eq. 4.5's step-to-step change and Table 6.1's weights, then 3M more resumed from
  it. Most failures are the two cars colliding where their paths cross: Table 6.1's
  collision penalty (-1.5) is small beside the progress reward. They do see each
  other (make visibility: the other car is hit by a beam in every step within 6 m,
  and was seen before every car-car collision), so the second row changes the penalty,
  not the sensing (the task stays fixed; only a reward weight and the budget change):
  the robot-robot penalty at 10, resumed for 3M agent-steps. It helped (fewer car-car
  collisions, more arrivals). The reward weights were not tuned for the cars (the Optuna
  study tuned the circle robots' task). The tries that followed from the penalty-10 row
  (the wall penalty at 10 too, a laser penalty, a larger distance reward) are rows of
  table_6_4_beyond, and the cars that see their index and the continued runs are in
  seed001_memory (both made by make reproduce-beyond): the issue's 60% is not reached
  pooled over training seeds.
