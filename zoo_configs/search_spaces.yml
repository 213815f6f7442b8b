# Optuna search spaces. `rewards`: the env's reward weights (constructor
# arguments), keyed by env id; `hyperparams`: algorithm arguments, keyed by
# algorithm, after the RL Zoo's samplers (rl_zoo3/hyperparams_opt.py).
# An entry is {low, high, log?, step?} for a number or {choices: [...]}.

rewards:
  multi_robot_navigation_v0:      # seed 001, Table 6.1 (defaults 2, 1.2, 1.5, 1, 0.75, 0.2)
    r_goal: {low: 0.5, high: 20.0, log: true}
    c_world: {low: 0.1, high: 20.0, log: true}
    c_agent: {low: 0.1, high: 20.0, log: true}
    r_dir_max: {low: 0.1, high: 3.0, log: true}
    r_dist_max: {low: 0.0, high: 2.0}
    l_neg: {low: 0.0, high: 2.0}
  idrl_navigation_v0:             # seed 000, the slides' r_t (defaults 100, 5, 5, 1 m)
    c1: {low: 1.0, high: 1000.0, log: true}
    c2: {low: 0.1, high: 50.0, log: true}
    c3: {low: 0.1, high: 50.0, log: true}
    d_r: {low: 0.5, high: 3.0}
  swarmzoo/ObstacleAvoidance-v0:  # seed 004, eq. 8 (defaults 1, 1, 0.1, 0.1 m)
    r_goal: {low: 0.1, high: 100.0, log: true}
    c_collision: {low: 0.1, high: 100.0, log: true}
    c_prox: {low: 0.01, high: 10.0, log: true}
    d_prox: {low: 0.02, high: 0.5}
  swarm_coverage_v0:              # seed 003 (defaults 1, 0.05, 0.1, 0.5, 200)
    r_new: {low: 0.1, high: 10.0, log: true}
    c_move: {low: 0.0, high: 0.5}
    c_stay: {low: 0.0, high: 1.0}
    c_illegal: {low: 0.0, high: 5.0}
    r_complete: {low: 1.0, high: 1000.0, log: true}
  collective_transport_v0:        # seed 002 (defaults -2, 1)
    r_tick: {low: -5.0, high: -0.1}
    w_align: {low: 0.1, high: 5.0, log: true}

hyperparams:
  ppo:
    learning_rate: {low: 1.0e-5, high: 1.0e-3, log: true}
    ent_coef: {low: 1.0e-8, high: 0.1, log: true}
    clip_range: {choices: [0.1, 0.2, 0.3, 0.4]}
    n_epochs: {choices: [1, 5, 10, 20]}
    gae_lambda: {choices: [0.8, 0.9, 0.92, 0.95, 0.98, 0.99, 1.0]}
    gamma: {choices: [0.9, 0.95, 0.98, 0.99, 0.995, 0.999]}
    max_grad_norm: {choices: [0.3, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 2, 5]}
