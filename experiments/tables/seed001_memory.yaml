table: seed001_memory
title: 'Seed 001 beyond the thesis: policies with memory (RecurrentPPO) beside the feed-forward PPO'
source: 'seed 001 (Bekbolinov 2024), Tables 6.2 and 6.4: 100 episodes after training (the thesis stacks 4 laser frames; it has no recurrent policy)'
metrics: [success, collision_world, collision_agent, timeout]
rows:
  - row: '3 circle robots, Fig. 6.1 map: PPO without memory, Optuna-tuned weights (their l_neg 1.93), 3M agent-steps'
    experiment: nav_circle3_fig6_1_tuned
    config: results/optuna/nav_circle3_fig6_1_rewards_best.yml
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_1/nav_circle3_fig6_1_tuned.zip
    trajectories: 0
    paper: &table_6_2 {success: 0.78, collision_world: 0.0066, collision_agent: 0.04, timeout: 0.1733}
  - row: '3 circle robots, Fig. 6.1 map: PPO without memory, Optuna-tuned weights with l_neg 0.2, 12.8M agent-steps (the best feed-forward row of Table 6.2)'
    experiment: nav_circle3_fig6_1_tuned_near
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_near_1/nav_circle3_fig6_1_tuned_near.zip
    trajectories: 0
    paper: *table_6_2
  - row: '3 circle robots, Fig. 6.1 map: RecurrentPPO (LSTM of 128 cells), Optuna-tuned weights with l_neg 0.2, 4 epochs, 3M agent-steps from scratch'
    experiment: nav_circle3_fig6_1_tuned_near_short
    algo: ppo_lstm
    agent: results/trained_agents/ppo_lstm/nav_circle3_fig6_1_tuned_near_short_1/nav_circle3_fig6_1_tuned_near_short.zip
    paper: *table_6_2
  - row: '3 circle robots, Fig. 6.1 map: RecurrentPPO (LSTM of 128 cells), Optuna-tuned weights with l_neg 0.2, 4 epochs, 6M agent-steps (the 3M row continued)'
    experiment: nav_circle3_fig6_1_tuned_near_6m
    algo: ppo_lstm
    agent: results/trained_agents/ppo_lstm/nav_circle3_fig6_1_tuned_near_6m_1/nav_circle3_fig6_1_tuned_near_6m.zip
    paper: *table_6_2
  - row: '3 circle robots, Fig. 6.1 map: RecurrentPPO (LSTM of 128 cells), Optuna-tuned weights with l_neg 0.2, 4 epochs, 8M agent-steps (the 6M row continued)'
    experiment: nav_circle3_fig6_1_tuned_near_8m
    algo: ppo_lstm
    agent: results/trained_agents/ppo_lstm/nav_circle3_fig6_1_tuned_near_8m_1/nav_circle3_fig6_1_tuned_near_8m.zip
    paper: *table_6_2
  - row: 'beyond: 3 circle robots, Fig. 6.1 map: RecurrentPPO as the 8M row, the step limit a termination (timeout terminate; the 6M row continued)'
    experiment: nav_circle3_fig6_1_tuned_near_8m_timeout
    algo: ppo_lstm
    agent: results/trained_agents/ppo_lstm/nav_circle3_fig6_1_tuned_near_8m_timeout_1/nav_circle3_fig6_1_tuned_near_8m_timeout.zip
    paper: *table_6_2
  - row: 'beyond: 3 circle robots, Fig. 6.1 map: RecurrentPPO with the step limit a termination, 10M agent-steps (the 8M row continued)'
    experiment: nav_circle3_fig6_1_tuned_near_10m_timeout
    algo: ppo_lstm
    agent: results/trained_agents/ppo_lstm/nav_circle3_fig6_1_tuned_near_10m_timeout_1/nav_circle3_fig6_1_tuned_near_10m_timeout.zip
    paper: *table_6_2
  - row: 'beyond: 3 circle robots, Fig. 6.1 map: RecurrentPPO with the step limit a termination, 10M agent-steps, the last 2M at a learning rate of 1e-4 (the 8M row continued)'
    experiment: nav_circle3_fig6_1_tuned_near_10m_timeout_lr1e4
    algo: ppo_lstm
    agent: results/trained_agents/ppo_lstm/nav_circle3_fig6_1_tuned_near_10m_timeout_lr1e4_1/nav_circle3_fig6_1_tuned_near_10m_timeout_lr1e4.zip
    paper: *table_6_2
  - row: 'beyond: 3 circle robots, Fig. 6.1 map: RecurrentPPO with the step limit a termination, 10M agent-steps, the last 2M at a learning rate of 1e-4 (the 8M row continued): training seed 1 of the last 2M'
    experiment: nav_circle3_fig6_1_tuned_near_10m_timeout_lr1e4
    algo: ppo_lstm
    agent: results/trained_agents/ppo_lstm/nav_circle3_fig6_1_tuned_near_10m_timeout_lr1e4_2/nav_circle3_fig6_1_tuned_near_10m_timeout_lr1e4.zip
    paper: *table_6_2
  - row: 'beyond: 3 circle robots, Fig. 6.1 map: PPO without memory, time-aware (the step limit a termination, the share of steps left observed), Optuna-tuned weights with l_neg 0.2, 9.8M agent-steps from scratch'
    experiment: nav_circle3_fig6_1_tuned_near_clock
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_near_clock_1/nav_circle3_fig6_1_tuned_near_clock.zip
    paper: *table_6_2
  - row: 'beyond: 3 circle robots, Fig. 6.1 map: PPO without memory, time-aware (the step limit a termination, the share of steps left observed), Optuna-tuned weights with l_neg 0.2, 9.8M agent-steps from scratch: training seed 1'
    experiment: nav_circle3_fig6_1_tuned_near_clock
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_near_clock_2/nav_circle3_fig6_1_tuned_near_clock.zip
    trajectories: 0
    paper: *table_6_2
  - row: 'beyond: 3 circle robots, Fig. 6.1 map: PPO without memory, time-aware (the step limit a termination, the share of steps left observed), Optuna-tuned weights with l_neg 0.2, 9.8M agent-steps from scratch: training seed 2'
    experiment: nav_circle3_fig6_1_tuned_near_clock
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_near_clock_3/nav_circle3_fig6_1_tuned_near_clock.zip
    trajectories: 0
    paper: *table_6_2
  - row: 'beyond: 3 circle robots, Fig. 6.1 map: PPO without memory, time-aware (the step limit a termination, the share of steps left observed), Optuna-tuned weights with l_neg 0.2, 9.8M agent-steps from scratch: 3 training seeds'
    experiment: nav_circle3_fig6_1_tuned_near_clock
    algo: ppo
    agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_near_clock_1/nav_circle3_fig6_1_tuned_near_clock.zip
    pool:
    - 'beyond: 3 circle robots, Fig. 6.1 map: PPO without memory, time-aware (the step limit a termination, the share of steps left observed), Optuna-tuned weights with l_neg 0.2, 9.8M agent-steps from scratch'
    - 'beyond: 3 circle robots, Fig. 6.1 map: PPO without memory, time-aware (the step limit a termination, the share of steps left observed), Optuna-tuned weights with l_neg 0.2, 9.8M agent-steps from scratch: training seed 1'
    - 'beyond: 3 circle robots, Fig. 6.1 map: PPO without memory, time-aware (the step limit a termination, the share of steps left observed), Optuna-tuned weights with l_neg 0.2, 9.8M agent-steps from scratch: training seed 2'
    paper: *table_6_2
  - row: '2 cars, random maps of Fig. 6.9: PPO without memory, Table 6.1 weights, 3M agent-steps'
    experiment: nav_car2_random
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_1/nav_car2_random.zip
    trajectories: 0
    paper: &table_6_4 {success: 0.345, collision_world: 0.07, collision_agent: 0.05, timeout: 0.535}
  - row: '2 cars, random maps of Fig. 6.9: PPO without memory, Table 6.1 weights, 6M agent-steps (the first row of Table 6.4)'
    experiment: nav_car2_random
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_2/nav_car2_random.zip
    trajectories: 0
    paper: *table_6_4
  - row: '2 cars, random maps of Fig. 6.9: RecurrentPPO (LSTM of 128 cells), Table 6.1 weights, 4 epochs, 2M agent-steps from scratch'
    experiment: nav_car2_random_short
    algo: ppo_lstm
    agent: results/trained_agents/ppo_lstm/nav_car2_random_short_1/nav_car2_random_short.zip
    paper: *table_6_4
  - row: '2 cars, random maps of Fig. 6.9: RecurrentPPO (LSTM of 128 cells), Table 6.1 weights, 4 epochs, 5M agent-steps (the 2M row continued)'
    experiment: nav_car2_random_5m
    algo: ppo_lstm
    agent: results/trained_agents/ppo_lstm/nav_car2_random_5m_1/nav_car2_random_5m.zip
    paper: *table_6_4
  - row: '2 cars, random maps of Fig. 6.9: RecurrentPPO (LSTM of 128 cells), robot-robot penalty 10, 4 epochs, 7M agent-steps (the 5M row continued with the penalty)'
    experiment: nav_car2_random_5m_penalty
    algo: ppo_lstm
    agent: results/trained_agents/ppo_lstm/nav_car2_random_5m_penalty_1/nav_car2_random_5m_penalty.zip
    paper: *table_6_4
  - row: '2 cars, random maps of Fig. 6.9: RecurrentPPO, robot-robot penalty 10, wall penalty 3, 9M agent-steps (the 7M penalty row continued with the wall penalty)'
    experiment: nav_car2_random_9m_penalty_wall3
    algo: ppo_lstm
    agent: results/trained_agents/ppo_lstm/nav_car2_random_9m_penalty_wall3_1/nav_car2_random_9m_penalty_wall3.zip
    paper: *table_6_4
  - row: 'beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, time-aware (the step limit a termination, the share of steps left observed), robot-robot penalty 10, 6M agent-steps from scratch'
    experiment: nav_car2_random_penalty_clock
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_penalty_clock_1/nav_car2_random_penalty_clock.zip
    paper: *table_6_4
  - row: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, Table 6.1 weights, 6M agent-steps from scratch"
    experiment: nav_car2_random_index
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_index_1/nav_car2_random_index.zip
    paper: *table_6_4
  - row: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, Table 6.1 weights, 6M agent-steps from scratch: training seed 1"
    experiment: nav_car2_random_index
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_index_2/nav_car2_random_index.zip
    paper: *table_6_4
  - row: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, Table 6.1 weights, 6M agent-steps from scratch: 2 training seeds"
    experiment: nav_car2_random_index
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_index_1/nav_car2_random_index.zip
    paper: *table_6_4
    pool:
    - "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, Table 6.1 weights, 6M agent-steps from scratch"
    - "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, Table 6.1 weights, 6M agent-steps from scratch: training seed 1"
  - row: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, 6M agent-steps from scratch"
    experiment: nav_car2_random_index_penalty
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_index_penalty_1/nav_car2_random_index_penalty.zip
    paper: *table_6_4
  - row: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, 6M agent-steps from scratch: training seed 1"
    experiment: nav_car2_random_index_penalty
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_index_penalty_2/nav_car2_random_index_penalty.zip
    paper: *table_6_4
  - row: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, 6M agent-steps from scratch: training seed 2"
    experiment: nav_car2_random_index_penalty
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_index_penalty_3/nav_car2_random_index_penalty.zip
    paper: *table_6_4
  - row: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, 6M agent-steps from scratch: 3 training seeds"
    experiment: nav_car2_random_index_penalty
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_index_penalty_1/nav_car2_random_index_penalty.zip
    paper: *table_6_4
    pool:
    - "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, 6M agent-steps from scratch"
    - "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, 6M agent-steps from scratch: training seed 1"
    - "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, 6M agent-steps from scratch: training seed 2"
  - row: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, the 6M row continued to 9M agent-steps, its best checkpoint on validation episodes (7M)"
    experiment: nav_car2_random_index_penalty
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_index_penalty_continued_1/best_model.zip
    paper: *table_6_4
  - row: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, the 6M row continued to 9M agent-steps, its best checkpoint on validation episodes (7M): training seed 1"
    experiment: nav_car2_random_index_penalty
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_index_penalty_continued_2/best_model.zip
    paper: *table_6_4
  - row: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, the 6M row continued to 9M agent-steps, its best checkpoint on validation episodes (8M): training seed 2"
    experiment: nav_car2_random_index_penalty
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_index_penalty_continued_3/best_model.zip
    paper: *table_6_4
  - row: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, the 6M row continued to 9M agent-steps, its best checkpoint on validation episodes: 3 training seeds"
    experiment: nav_car2_random_index_penalty
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_index_penalty_continued_1/best_model.zip
    paper: *table_6_4
    pool:
    - "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, the 6M row continued to 9M agent-steps, its best checkpoint on validation episodes (7M)"
    - "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, the 6M row continued to 9M agent-steps, its best checkpoint on validation episodes (7M): training seed 1"
    - "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, the 6M row continued to 9M agent-steps, its best checkpoint on validation episodes (8M): training seed 2"
  - row: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, the best car agent of Table 6.4 (12M) given each car's one-hot index by surgery, 3M agent-steps more"
    experiment: nav_car2_random_index_best
    algo: ppo
    agent: results/trained_agents/ppo/nav_car2_random_index_best_1/nav_car2_random_index_best.zip
    paper: *table_6_4
claims:
- claim: "issue 18's target: the time-aware 3 circle robots succeed in at least 90% (3 training seeds pooled)"
  metric: success
  a: 'beyond: 3 circle robots, Fig. 6.1 map: PPO without memory, time-aware (the step limit a termination, the share of steps left observed), Optuna-tuned weights with l_neg 0.2, 9.8M agent-steps from scratch: 3 training seeds'
  holds_if: a >= 0.9
- claim: "beyond: the cars' index raises their success over the same PPO without it at 6M agent-steps (the index from 2 training seeds, without it from 1)"
  metric: success
  a: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, Table 6.1 weights, 6M agent-steps from scratch: 2 training seeds"
  b: '2 cars, random maps of Fig. 6.9: PPO without memory, Table 6.1 weights, 6M agent-steps (the first row of Table 6.4)'
  holds_if: a better than b
- claim: "issue 18's target: the 2 cars with their index succeed in at least 60% (2 training seeds pooled)"
  metric: success
  a: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, Table 6.1 weights, 6M agent-steps from scratch: 2 training seeds"
  holds_if: a >= 0.6
- claim: "beyond: with their index, a robot-robot penalty of 10 raises the cars' success over Table 6.1's 1.5 at 6M agent-steps (3 training seeds against 2)"
  metric: success
  a: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, 6M agent-steps from scratch: 3 training seeds"
  b: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, Table 6.1 weights, 6M agent-steps from scratch: 2 training seeds"
  holds_if: a better than b
- claim: "issue 18's target: the 2 cars with their index and the penalty of 10 succeed in at least 60% (3 training seeds pooled)"
  metric: success
  a: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, 6M agent-steps from scratch: 3 training seeds"
  holds_if: a >= 0.6
- claim: "issue 18's target: the 2 cars with their index and the penalty of 10, continued to 9M and tested at their best checkpoint on validation episodes, succeed in at least 60% (one training seed)"
  metric: success
  a: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, the 6M row continued to 9M agent-steps, its best checkpoint on validation episodes (7M)"
  holds_if: a >= 0.6
- claim: "issue 18's target: the 2 cars with their index and the penalty of 10, continued to 9M and tested at their best checkpoint on validation episodes, succeed in at least 60% (3 training seeds pooled)"
  metric: success
  a: "beyond: 2 cars, random maps of Fig. 6.9: PPO without memory, each car's one-hot index observed, robot-robot penalty 10, the 6M row continued to 9M agent-steps, its best checkpoint on validation episodes: 3 training seeds"
  holds_if: a >= 0.6
notes: >-
  Issue 18: every failure of the best feed-forward row is a timeout, and the robots that time out
  are those whose straight path crosses the others' (make time-loss); a robot senses the others
  only by its lasers, 4 frames at a time, so a policy with memory of their motion is the standard
  next step. RecurrentPPO (sb3-contrib, the RL Zoo's ppo_lstm) with the thesis's PPO settings,
  LaserCNN in front of an LSTM of 128 cells for the actor and one for the critic, and every
  evaluation path keeping each robot's LSTM state (experiments/policy_memory.py). Its time is the
  LSTM's backward pass, so the row trains 4 epochs a rollout instead of 10 and 3M agent-steps
  (zoo_configs/ppo_lstm.yml's nav_circle3_fig6_1_tuned_near_short, 3394 s beside one other
  training), where the feed-forward row with the same weights had 12.8M (resumed from the 9.8M
  tuned agent); the first row, the feed-forward PPO at 3M agent-steps, has the Optuna weights with
  their own laser penalty (l_neg 1.93), the nearest peer at that budget. One training seed per
  row: no claim compares them. Timeouts by crossings on the same 200 test episodes
  (results/tables/time_loss_nav_circle3_fig6_1_tuned_near.md and
  time_loss_nav_circle3_fig6_1_tuned_near_short.md): the feed-forward row 0.0% / 12.0% / 39.4% of
  the robots with 0 / 1 / 2 crossings, the recurrent one 0.0% / 8.9% / 53.3% (intervals
  [32.3%, 47.0%] and [45.7%, 60.8%] for 2 crossings): at a quarter of the budget, memory has not
  yet taught the robots that cross both others to get through, and the 3-circle target of 90% is
  not met. The 2 cars (nav_car2_random_short: the same recurrent policy with Table 6.1's weights,
  4 epochs, 2M agent-steps, 2402 s) succeed in 37.2%, between the feed-forward rows at 3M (24.9%)
  and 6M (43.9%), and almost never time out (0.3%, against 30.9% and 10.0%): where the
  feed-forward cars that time out stand still in 41% of their steps near the other car, yielding
  and never restarting (results/tables/time_loss_nav_car2_random_penalty.md), the recurrent cars
  stand in none (results/tables/time_loss_nav_car2_random_short.md), and their failures are
  collisions instead, with the walls 33.9% and with each other 28.7%. Session 22 continued both
  recurrent rows with -i, the same settings (zoo_configs/ppo_lstm.yml's nav_circle3_fig6_1_tuned_near_6m
  and nav_car2_random_5m; 3M more each, 3920 and 4137 s beside one other training, so 7314 and 6539 s
  in all). The 3 circles at 6M succeed in 84.8%, beside the feed-forward 83.6% at 12.8M, their
  timeouts 10.4% against 16.3%, and 4.8% now end in a robot-robot collision (0.1%): by crossings
  (results/tables/time_loss_nav_circle3_fig6_1_tuned_near_6m.md) 0.0% / 1.2% [0.4%, 3.4%] / 33.3%
  [26.6%, 40.8%] time out, so with memory the robots that cross one other almost always get
  through (the feed-forward row 12.0% [8.6%, 16.6%]), and those that cross both still time out a
  third of the time; 90% is not met. The 2 cars at 5M succeed in 45.8%, beside the feed-forward
  43.9% at 6M; collisions end 53.7% (walls 24.9%, each other 28.8%), and the cars that hit each
  other are the ones whose straight paths cross (0.96 crossings against 0.18 for those that arrive,
  results/tables/time_loss_nav_car2_random_5m.md); 60% is not met. With the robot-robot penalty of
  the best feed-forward car rows (nav_car2_random_5m_penalty: c_agent 10, resumed from the 5M row
  for 2M more, 2491 s, 9030 s in all) the cars succeed in 50.0%: they hit each other in 6.1% instead
  of 28.8%, and the walls in 43.9% instead of 24.9%, the crossing cars now being the ones that hit a
  wall (0.83 crossings against 0.16 for those that arrive; time_loss_nav_car2_random_5m_penalty.md),
  as the feed-forward penalty row traded its robot-robot collisions for wall hits (Table 6.4). One
  training seed each, so these comparisons are not claims. Session 23 continued the 3-circle row from 6M to
  8M twice (2M more each, 4408 and 4393 s beside three trainings): as it was (nav_circle3_fig6_1_tuned_near_8m,
  85.6%) and with one change, the step limit a termination (the env's timeout='terminate';
  nav_circle3_fig6_1_tuned_near_8m_timeout, 88.4%), then the second 2M more (nav_circle3_fig6_1_tuned_near_10m_timeout,
  2093 s, 86.2%). Why the change: at 6M the robots that time out drive at v_max for all 126
  steps, their path 1.22 times their straight line, which is the whole 12.6 m for their 10.36 m
  (time_loss_nav_circle3_fig6_1_tuned_near_6m.md), and a timeout is a truncation that PPO
  bootstraps from, so the step limit is not in the return it maximises; as a termination,
  arriving late is worth nothing, and the LSTM, reset at each robot's episode start, can count
  the steps. It changed little: the robots that cross both others time out in 37.0% [30.0%, 44.6%]
  at 8M without it, 30.9% [24.4%, 38.3%] with it and 38.8% [31.7%, 46.4%] at 10M with it, and the
  robots that time out still drive the whole budget (the time-loss tables of the three rows); the
  2.8 points between the two 8M rows are as large as the drop from 8M to 10M of the same run, so
  they are within what one run's checkpoints vary by. One training seed each: no claim. 90% is
  not met. Session 24 tried one change on each of the best recurrent rows, 2M more from its shipped agent
  (a continuing config's hyperparameters now apply on resume; 4084 and 4292 s beside each other). The
  3 circles at a third of the learning rate, 1e-4, from the 8M timeout row
  (nav_circle3_fig6_1_tuned_near_10m_timeout_lr1e4): 88.6%, beside 88.4% at 8M and 86.2% for the same
  2M at 3e-4; the robots that cross both others time out in 29.7% [23.3%, 37.1%]
  (time_loss_nav_circle3_fig6_1_tuned_near_10m_timeout_lr1e4.md). The same 2M from training seed 1
  (4063 s, beside the test suite) give 88.1% [86.9%, 89.2%], so the continuation's own seed moves it
  by half a point. The lower rate kept what the 8M
  agent had instead of losing 2 points, and added nothing: 90% is not met. The 2 cars with a wall
  penalty of 3 instead of Table 6.1's 1.2, from the 7M penalty row (nav_car2_random_9m_penalty_wall3;
  10 froze the feed-forward cars): 48.4%, beside 50.0%, the walls still ending 44.1% (43.9% before),
  and the cars that hit a wall are still those whose straight path crosses the other's, at full speed
  after 0.72 of their straight line (time_loss_nav_car2_random_9m_penalty_wall3.md): a larger price on
  the walls does not teach the crossing cars a way round at this budget. 60% is not met. One training
  seed each: no claim. Session 27 tried a time-aware policy without memory (Pardo et al. 2018): the step limit a
  termination (the env's timeout='terminate', so that arriving within the 126 steps is part of the
  return PPO maximises) and the share of the episode's steps left appended to eq. 3.4's observation
  (observe_time, so that the feed-forward policy's state stays Markov), with the l_neg 0.2 weights and
  the thesis's PPO settings from scratch for the thesis's budget of 9.8M agent-steps
  (zoo_configs/ppo.yml's nav_circle3_fig6_1_tuned_near_clock, training seed 0, three chunks resumed
  with -i: 0.64M in 7196 s beside three trainings, 6.66M in 6307 s beside the test suite and 2.53M in
  1978 s; the agent's folder keeps the first two chunks' records in train_chain.yml, so the time
  above sums the three, 258 min, in any clone). It succeeds in 98.6% of the 1000 test episodes' robots, with timeouts 0.9% and robot-robot
  collisions 0.5%: on this training seed issue 18's 90% is met, where the feed-forward l_neg 0.2 row at 12.8M has 83.6% and
  the best recurrent row 88.6%. Its checkpoints on the same 1000 test episodes (python -m
  experiments.evaluate --algo ppo --env nav_circle3_fig6_1_tuned_near_clock --model <run>/<checkpoint>.zip
  --n-episodes 1000): 86.9% at 3.6M agent-steps and 97.2% at 7.3M. By crossings
  (results/tables/time_loss_nav_circle3_fig6_1_tuned_near_clock.md, 200 test episodes) the robots that
  cross both others time out in 4.2% [2.0%, 8.6%], against 39.4% for the feed-forward row and 29.7%
  for the best recurrent one. Both changes came at once, as they go together (a clock without the
  limit in the return is noise, the limit without the clock is not Markov), so the row does not say
  which of them does the work. Training seeds 1 and 2 (sessions 28-29, the same config from scratch,
  each in one run: 4181 and 4209 s beside one other training) succeed in 87.7% [86.4%, 88.8%] and
  89.6% [88.5%, 90.7%]: seed 0's 98.6% is the best of three, the three pooled give 92.0% (range
  87.7%-98.6%), and the claim that the pooled row meets issue 18's 90% holds, on the mean of three
  seeds of which two fall short of it. Seed 1 at 7.5M and 9.0M agent-steps has 86.9% and 88.2%,
  seed 2 at 6.0M and 7.5M 87.0% and 88.1% (the same 1000 test episodes): they level off near 88%
  where seed 0 rose to 97.2% by 7.3M. By crossings (python -m experiments.analysis.time_loss --env
  nav_circle3_fig6_1_tuned_near_clock --model <seed 1's shipped agent> --out <folder>, 200 test
  episodes) seed 1's robots that cross both others time out in 36.4%, as the
  feed-forward row's (39.4%), against seed 0's 4.2%: what seed 0 learnt for the robots that cross
  both others, seeds 1 and 2 did not, at this budget. Sessions 28-29 tried the same
  time-aware recipe on the 2 cars, with the robot-robot penalty of 10 of the best feed-forward car
  rows (zoo_configs/ppo.yml's nav_car2_random_penalty_clock: from scratch, 6M agent-steps, training
  seed 0, 3267 s beside one other training; the last row). Why: by crossings (make time-loss) the
  feed-forward penalty row's cars that do not cross the other's path succeed in 80.2%, those that
  cross in 20.2%, failing by walls (43.4%) and timeouts (30.8%), and the timeouts stand still. It
  succeeds in 39.7% of the 1000 test episodes' cars (timeouts 32.2%), below the feed-forward row
  with Table 6.1's weights at the same 6M (43.9%): the clock did not take the cars' timeouts away.
  By crossings (time_loss_nav_car2_random_penalty_clock.md) the cars that do not cross succeed in
  65.3% and time out in 25.2%, and the cars that time out come within about 4.3 m of their goal in 80
  steps and then stand (34.3% of their steps), the other car a median 8.0 m away. In the first episodes with a
  timeout (results/figures/time_loss_nav_car2_random_penalty_clock.png) most of them pass 1-2.5 m
  beside their goal, outside its tolerance of 1 m, and stop beyond it: with a turning radius of 5.5 m
  (Table 3.3's wheelbase and steering limit) a second try is a loop longer than the steps left, and
  the time-aware policy stands instead. 60% is not met; one
  training seed, so no claim. The feed-forward cars that time out freeze under the deterministic
  (argmax) action; sampled actions break the freeze but not the failure (python -m
  experiments.evaluate ... --stochastic, 1000 test episodes): the penalty row of Table 6.4 48.5%
  with its argmax actions (timeouts 21.4%) and 50.3% sampled (timeouts 3.8%, walls 36.7%), the
  recurrent 7M penalty row 50.0% and 49.4% sampled, the time-aware car row 39.7% and 48.2%
  sampled: a car that no longer stands hits a wall or the other car instead. The tables keep the
  deterministic actions. Session 30 gave each car its one-hot index (observe_index; the
  last three rows): the two cars run one shared policy and see each other alike, so a car whose path
  crosses the other's has no way to know which of them should yield; with its index a car can learn
  a rule such as "car_1 yields" (what SuperSuit's agent_indicator_v0 adds; Terry et al. 2020). One
  change against the Table 6.1 row at 6M agent-steps: the index (zoo_configs/ppo.yml's
  nav_car2_random_index, from scratch, training seeds 0 and 1, 2988 s and 2831 s beside one other
  training). It learns sooner: on the first 200 test episodes seed 0 succeeds in 37.0% at 3M
  agent-steps and seed 1 in 42.3%, the row without the index (nav_car2_random_1, 3M) in 26.0%. At 6M
  it is where the row without it is: 45.0% and 39.8% on the 1000 test episodes, pooled 42.4%, against
  43.9%; the claim that the index raises success does not hold. The policy does read its index:
  with the two cars' indices swapped, 124 of the 400 cars of the first 200 test episodes end
  otherwise and success falls from 183 to 136 cars (make index-swap,
  results/tables/index_swap_nav_car2_random_index.md).
  But it did not learn to yield. By crossings (make time-loss:
  results/tables/time_loss_nav_car2_random_index.md against time_loss_nav_car2_random.md, 200 test
  episodes) the cars that cross the other's path succeed in 12.1% with the index and 10.1% without,
  and hit the other car in 67.7% and 58.6%: Table 6.1's robot-robot penalty of 1.5 is small beside
  the progress reward, so neither car has reason to give way; the index with the penalty of 10 is the
  next try. 60% is not met.
  Session 31 gave the index the robot-robot penalty of 10 of the best car rows
  (zoo_configs/ppo.yml's nav_car2_random_index_penalty; one change against the index rows, c_agent
  10 instead of 1.5; from scratch, 6M agent-steps, training seeds 0 and 1 in 3876 s and 4521 s beside
  two other trainings). Seed 0 succeeds in 54.2% of the 1000 test episodes' cars and seed 1 in 45.75%,
  pooled 50.0%, against 42.4% for the index with 1.5 (its two seeds pooled). A third training seed
  (session 33, seed 2, 3045 s beside other work on the second core) succeeds in 46.55% of the test
  episodes' cars, failing mostly by wall hits (41.6%; the other car 9.15%, timeouts 2.7%): pooled over
  the three seeds the row misses 60% by about 11 points, and the claim that the penalty raises the index
  rows' success is checked below on its three seeds against the 1.5 rows' two. By crossings
  (make time-loss: results/tables/time_loss_nav_car2_random_index_penalty.md, seed 0, 200 test
  episodes) the cars that cross the other's path succeed in 36.9%, three times the index row's
  12.1%, and hit the other car in 10.1% instead of 67.7%; what they lose now is time: 28.8% of the
  cars time out, standing 43% of their steps, and so do 18.3% of those that cross nothing. The
  policy acts on its index: with the indices shifted (make index-swap,
  results/tables/index_swap_nav_car2_random_index_penalty.md) its 220 successes of 400 cars fall
  to 87 (the index with 1.5: 183 to 136). Seed 0 continued 3M agent-steps more with the same
  settings (2880 s) stands more as it goes: its checkpoints score 66.25%, 52.0% and 40.25% at 7M,
  8M and 9M on 200 validation episodes (training seed + 10000, make select-checkpoint, as seed
  002's rows), and the final 9M model succeeds in 36.65% of the test episodes' cars with 47.2%
  timeouts (python -m experiments.evaluate). Its best checkpoint so chosen, 7M (the row 'continued
  to 9M agent-steps, its best checkpoint on validation episodes'), succeeds in 63.0% [60.7%,
  65.2%] of the 1000 test episodes' cars, timeouts 22.9%: issue 18's 60% for the 2 cars is met on
  this one training seed at its validation-chosen checkpoint, the first car row to meet it; it
  rests on one seed and on a checkpoint between two worse ones, so no claim compares it with
  another row. Training seed 1 continued the same way (session 32; nav_car2_random_index_penalty
  resumed from its 6M row, 1601 s alone on one core) scores its 7M, 8M and 9M checkpoints at
  48.75%, 46.25% and 48.25% of 200 validation episodes (make select-checkpoint), and its 7M one
  succeeds in 47.35% [44.6%, 50.1%] of the test episodes' cars, failing by wall hits (45.1%)
  rather than timeouts (4.65%). Training seed 2 continued the same way (session 33, 1449 s beside
  other work) scores 34.0%, 46.25% and 42.0% at 7M, 8M and 9M, and its 8M checkpoint succeeds in
  44.85% [42.2%, 47.5%] of the test episodes' cars (wall hits 40.8%, timeouts 9.55%): pooled over the
  3 seeds the continued row misses 60%, so the 2-car target is met by one training seed only. By crossings (make time-loss and make
  index-swap on the two chosen checkpoints, time_loss_ and
  index_swap_nav_car2_random_index_penalty_continued_1 and _2.md, 200 test episodes): the cars
  with no crossing succeed in 80.7% (seed 0) and 85.6% (seed 1), those whose straight paths
  cross in 48.0% and 11.6%; seed 0's crossing cars time out (31.8%), seed 1's swerve into a
  wall (74.2%). With the indices shifted, success falls from 258 to 93 cars (seed 0) and from
  196 to 115 (seed 1): both use their index. The last row gives the best car agent of Table 6.4 (nav_car2_random_progress_1,
  12M agent-steps, 51.2%) each car's index by surgery (train --surgery, experiments/surgery.py:
  the weights that read the new entries start at zero, so the agent starts as it was; OpenAI
  Five's surgery, Berner et al. 2019) and trains 3M more with its own weights
  (nav_car2_random_index_best, 2000 s): 38.3%, below the same 3M without the index (46.65%, that
  run's 15M checkpoint on the same 1000 test episodes, zoo_configs/ppo.yml). Its cars stop
  hitting each other (1.5% against 11.55%) and car_0 becomes the one that yields: where it stands
  it does not restart (car_0 times out in 35.5% of the first 200 test episodes, car_1 in 13.5%:
  results/tables/index_swap_nav_car2_random_index_best.md).
part: beyond
