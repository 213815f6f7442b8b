description: >-
  Seed 001 Fig. 6.1 / Table 6.2: three circle robots start in the thin part (a
  corridor 300 px wide, robots 60 px across and 90 px apart) and drive into the
  thick part (an open room) to goals assigned in random order.
size_px: [700, 600]
robot: circle
n_robots: 3
max_steps: 126
shuffle_goals: true
start_jitter_px: 15
heading_jitter_deg: 30
starts:            # x, y [px], heading [deg]
  - [110, 210, 0]
  - [110, 300, 0]
  - [110, 390, 0]
goals:             # x, y [px]
  - [560, 130]
  - [560, 300]
  - [560, 470]
obstacles:         # convex polygons [px]
  - [[0, 0], [300, 0], [300, 150], [0, 150]]
  - [[0, 450], [300, 450], [300, 600], [0, 600]]
