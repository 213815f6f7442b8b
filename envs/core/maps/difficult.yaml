description: >-
  Seed 001 Fig. 6.6: four circle robots in four rooms joined by passages
  100 px wide (a robot is 60 px across); goals in random order, 256 steps.
size_px: [800, 800]
robot: circle
n_robots: 4
max_steps: 256
shuffle_goals: true
start_jitter_px: 20
heading_jitter_deg: 30
starts:
  - [90, 90, 45]
  - [710, 90, 135]
  - [710, 710, -135]
  - [90, 710, -45]
goals:
  - [300, 300]
  - [500, 300]
  - [500, 500]
  - [300, 500]
obstacles:
  # vertical wall x 390-410 with gaps at y 150-250 and 550-650
  - [[390, 0], [410, 0], [410, 150], [390, 150]]
  - [[390, 250], [410, 250], [410, 550], [390, 550]]
  - [[390, 650], [410, 650], [410, 800], [390, 800]]
  # horizontal wall y 390-410 with gaps at x 150-250 and 550-650
  - [[0, 390], [150, 390], [150, 410], [0, 410]]
  - [[250, 390], [390, 390], [390, 410], [250, 410]]
  - [[410, 390], [550, 390], [550, 410], [410, 410]]
  - [[650, 390], [800, 390], [800, 410], [650, 410]]
