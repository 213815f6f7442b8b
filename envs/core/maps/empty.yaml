description: >-
  Seed 001 Fig. 6.4: one circle robot, no obstacles, starting from one of
  eight positions around the goal with any heading.
size_px: [800, 800]
robot: circle
n_robots: 1
max_steps: 126
shuffle_goals: false
start_jitter_px: 50
heading_jitter_deg: 180
starts:
  - [700, 400, 0]
  - [612, 612, 0]
  - [400, 700, 0]
  - [188, 612, 0]
  - [100, 400, 0]
  - [188, 188, 0]
  - [400, 100, 0]
  - [612, 188, 0]
goals:
  - [400, 400]
obstacles: []
