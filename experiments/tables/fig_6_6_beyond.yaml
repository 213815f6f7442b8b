table: fig_6_6_beyond
title: "Fig. 6.6 beyond the thesis: a start curriculum on the difficult map"
source: >-
  seed 001 (Bekbolinov 2024), Figs. 6.5-6.6 and their text: no numbers; "instances of
  collisions were exceedingly rare" and "the robots were unable to reach the goal within
  the allocated time frame". The bounds below are our reading of those words.
metrics: [success, collision_world, collision_agent, timeout]
trajectories: 3
part: beyond
rows:
  - row: 4 circle robots, difficult map of Fig. 6.6 (Table 6.1 weights, 256 steps, 5M agent-steps)
    experiment: nav_circle4_difficult
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle4_difficult_2/nav_circle4_difficult.zip
    paper: {success: "< 0.5", collision_world: "< 0.05", collision_agent: "< 0.05"}
    trajectories: 0
  - row: "beyond: the curriculum's first stage, 3M agent-steps from random starts (random_starts), tested from the thesis's corners"
    experiment: nav_circle4_difficult_random_starts
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle4_difficult_random_starts_1/nav_circle4_difficult_random_starts.zip
    env_kwargs: {random_starts: false}
notes: >-
  Fig. 6.6's map, setup and why its row hits the walls (make passages) are in fig_6_6 (make
  reproduce-table).
  The second row (issue 18, session 23; the first is Fig. 6.6's row of fig_6_6, repeated here to compare) is a start curriculum's first stage:
  the same PPO and weights trained 3M agent-steps with every robot starting anywhere free in
  the arena (the env's random_starts; zoo_configs/ppo.yml's nav_circle4_difficult_random_starts,
  2591 s beside three trainings), so that routes through a passage begin next to one, and
  tested from the thesis's corners. It learnt no passage either: its training success stayed
  near the share of robots that start in their goal's room (its training curve), and from the
  corners it succeeds about as often as the first row, every failure a wall hit. A second
  stage resumed from the corners was therefore not run: starting next to a passage is not
  enough for a policy that turns to its goal's bearing wherever it stands, as the direction
  and distance rewards (eqs. 4.4-4.5) pay for closing the goal distance at every step.
