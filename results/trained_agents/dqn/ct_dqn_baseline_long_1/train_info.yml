algo: dqn
completed: true
cpu: x86_64
env: collective_transport_v0
experiment: ct_dqn_baseline_long
n_timesteps: 1500000
renamed_from: ct_dqn_baseline (trained when that experiment's budget was 1.5M agent-steps;
  the same config is now ct_dqn_baseline_long)
resumed_from: null
seed: 0
torch_threads: 1
wall_time_s: 588.6
