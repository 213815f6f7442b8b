best: &id001
  checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -1622.0088910716356
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_obstacles_dueling_progress_cos
  --run logs/ddqn/ct_ddqn_obstacles_dueling_progress_cos_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -2235.2991645847083
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -2237.5802645322865
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -2345.6170533077243
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -2329.0546241737175
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -1813.9502732186393
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -2271.1897328334335
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -2384.2704219534407
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -2182.232035301869
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -2205.0811970905525
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -1736.428932420149
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -2174.297729732828
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -2237.9073409911803
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -2174.8614941589885
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -1712.4286790413025
- *id001
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -2195.428561559805
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -2376.436726299314
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -2222.8236921309617
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -2185.269741614582
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2125.8975305380504
seeds: training seed + 10000, 10 episodes
