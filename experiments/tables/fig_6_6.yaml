table: fig_6_6
title: "Figs. 6.5-6.6: four circle robots on the difficult map"
source: >-
  seed 001 (Bekbolinov 2024), Figs. 6.5-6.6 and their text: no numbers; "instances of
  collisions were exceedingly rare" and "the robots were unable to reach the goal within
  the allocated time frame". The bounds below are our reading of those words.
metrics: [success, collision_world, collision_agent, timeout]
trajectories: 3
rows:
  - row: 4 circle robots, difficult map of Fig. 6.6 (Table 6.1 weights, 256 steps, 5M agent-steps)
    experiment: nav_circle4_difficult
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle4_difficult_2/nav_circle4_difficult.zip
    paper: {success: "< 0.5", collision_world: "< 0.05", collision_agent: "< 0.05"}
notes: >-
  Ours: four rooms joined by passages 100 px wide (a robot is 60 px across), a robot
  starting in each corner, goals near the centre in random order, 256 steps an episode
  (the thesis's 256 steps per epoch). Trained with eq. 4.5's step-to-step change and
  Table 6.1's weights, 4M agent-steps, then 1M more resumed from the 4M checkpoint (the
  first run was killed by a machine restart before it wrote its train_info.yml; its 4M
  steps took 26 min by its checkpoint times, the resumed 1M 3.2 min, about 29 min in all).
  The shipped folder holds the resumed run, so its training curve starts at 4M.
  Ours stands opposite to the thesis's: the robots seldom time out and never hit each
  other, but three in four hit a wall. Each robot drives straight at its goal, so it
  arrives when the goal lies in its own room (a chance of 1 in 4 with goals in random
  order: 25% succeed) and otherwise meets the wall beside the centre; at 5M agent-steps
  none has learnt to go round through a passage (trajectory figure). Why (make passages,
  results/tables/passages_nav_circle4_difficult.md, 200 test episodes): not the time, the
  reward or the sensing. A robot whose goal lies in another room has a route of 97-160
  steps (of 256) that never takes it farther from its goal, and by eqs. 4.2-4.6 at gamma
  0.99 that route is worth more than driving straight at the wall (median 59.2 against
  46.1 for an adjacent room, 62.4 against 53.2 for the opposite one); before every wall
  hit a beam saw into another room through a passage. What the policy lacks is a route it
  was never rewarded for: it must find one by exploring, and at 5M agent-steps it had not
  (a row that goes round is a next try: a longer budget, or a curriculum of goals one
  room away). The start curriculum tried beyond the thesis (issue 18) is in fig_6_6_beyond (make reproduce-beyond).
