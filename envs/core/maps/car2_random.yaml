description: >-
  Seed 001 Fig. 6.9 / Table 6.4: two car-like robots cross an arena whose
  middle holds one to three rectangles drawn anew every episode; goals in
  random order, so the cars' paths sometimes cross.
size_px: [1200, 900]
robot: car
n_robots: 2
max_steps: 126
shuffle_goals: true
start_jitter_px: 30
heading_jitter_deg: 30
starts:
  - [200, 250, 0]
  - [200, 650, 0]
goals:
  - [1000, 250]
  - [1000, 650]
obstacles: []
random_obstacles:
  count: [1, 3]
  width_px: [60, 140]
  height_px: [60, 140]
  region_px: [[450, 150], [750, 750]]
  clearance_px: 160
