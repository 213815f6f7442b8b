description: >-
  Seed 001 Fig. 6.7 / Table 6.3: one car-like robot drives straight along a
  corridor with obstacles jutting out from both sides.
size_px: [1400, 500]
robot: car
n_robots: 1
max_steps: 126
shuffle_goals: false
start_jitter_px: 30
heading_jitter_deg: 30
starts:
  - [200, 250, 0]
goals:
  - [1200, 250]
obstacles:
  - [[420, 0], [520, 0], [520, 110], [420, 110]]
  - [[700, 390], [800, 390], [800, 500], [700, 500]]
  - [[980, 0], [1060, 0], [1060, 100], [980, 100]]
