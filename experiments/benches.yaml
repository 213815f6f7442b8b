# What `make bench` measures: per env, its step beside its raw scene cost and a peer,
# and the training throughput of these configs (`ceiling`: also on a zero-cost env
# with the same spaces, the most SB3 could do; `against`: the ratio to another config's; `sampling`: env-steps/s of sampling alone,
# SB3's and, with the rllib extra, RLlib's; `params`: -params overrides, named by `label`).
- env: multi_robot_navigation_v0
  env_kwargs: {map_name: fig6_1}
  peer: mpe2 simple_spread_v3 (N=3)
  train:
    - {algo: ppo, exp: nav_circle3_fig6_1, ceiling: true, sampling: true}
    - {algo: ppo_lstm, exp: nav_circle3_fig6_1_tuned_near, params: ["policy:MlpLstmPolicy"], label: upstream_loop}
    - {algo: ppo_lstm, exp: nav_circle3_fig6_1_tuned_near, against: ppo_lstm upstream_loop}  # SequenceLstmPolicy
- env: swarmzoo/ObstacleAvoidance-v0
  env_kwargs: {pairs: fixed}
  peer: gymnasium LunarLanderContinuous-v3
  train:
    - {algo: ddpg, exp: oa_ddpg_fixed}
    - {algo: td3, exp: oa_td3_fixed}
- env: swarmzoo/ObstacleAvoidanceGoal-v0
  env_kwargs: {pairs: random}
  peer: gymnasium LunarLanderContinuous-v3
  train:
    - {algo: tqc, exp: oa_tqc_her_random_recipe_300k, params: ["upstream_loss:True"], label: upstream_loss}
    - {algo: tqc, exp: oa_tqc_her_random_recipe_300k, against: tqc upstream_loss}  # our loss
- env: collective_transport_v0
  env_kwargs: {layout: nonconvex}
  peer: mpe2 simple_spread_v3 (N=3)
  train:
    - {algo: dqn, exp: ct_dqn_baseline_1env}   # the first config: 1 env copy, batch 100
    - {algo: dqn, exp: ct_dqn_baseline, against: dqn ct_dqn_baseline_1env}  # 8 copies, batch 256
    - {algo: ddqn, exp: ct_ddqn_baseline}
    - {algo: ddqn, exp: ct_ddqn_horizon_baseline}
    - {algo: message_ddqn, exp: ct_msg_undirected_nonconvex}
    - {algo: qrdqn, exp: ct_qrdqn_baseline_progress_cos, params: ["upstream_loss:True"], label: upstream_loss}
    - {algo: qrdqn, exp: ct_qrdqn_baseline_progress_cos, against: qrdqn upstream_loss}  # our loss
- env: idrl_navigation_v0
  env_kwargs: {obstacle_size: "1-2"}
  peer: mpe2 simple_spread_v3 (N=3)
  train:
    - {algo: idrl, exp: idrl_small}
    - {algo: idrl, exp: idrl_small_switch_dist_16env, against: idrl idrl_small}  # 16 copies, batch 512
- env: swarm_coverage_v0
  env_kwargs: {map_name: fig4, view: absolute}
  peer: mpe2 simple_spread_v3 (N=3)
  train:
    - {algo: ppo, exp: cov_fig4, ceiling: true}
    - {algo: ppo, exp: cov_fig4_ego, against: ppo}
    - {algo: ppo_mask, exp: cov_fig4_ego, against: ppo}
