description: >-
  Seed 004 Fig. 4, as far as the text tells: one Pioneer P3-DX in a walled
  6 x 6 m room (CoppeliaSim-like) among static cylinders and boxes, with 15
  fixed start/goal pairs, most of them with an obstacle on the straight line
  from start to goal. The paper's scene is not published; ours is our choice.
unit: m
size: [6.0, 6.0]
robot: p3dx
n_robots: 1
max_steps: 400          # 20 s at 0.05 s a step
shuffle_goals: false
paired: true            # start k goes with goal k: the seed's 15 start/goal pairs
start_jitter: 0.1
heading_jitter_deg: 30
starts:                 # x, y [m], heading [deg]
  - [0.6, 0.6, 45]      # 1: diagonal, through the central cylinder
  - [5.4, 5.4, -135]    # 2
  - [0.6, 5.4, -45]     # 3: the other diagonal
  - [5.4, 0.6, 135]     # 4
  - [0.6, 2.2, 0]       # 5
  - [5.4, 2.2, 180]     # 6
  - [3.0, 0.6, 90]      # 7
  - [2.4, 5.4, -90]     # 8
  - [1.7, 0.6, 90]      # 9: past the low box and the left cylinder
  - [4.4, 5.4, -90]     # 10: past the high box and the right cylinder
  - [0.6, 1.6, 0]       # 11
  - [5.4, 4.4, 180]     # 12
  - [2.0, 3.0, 0]       # 13: just behind the central cylinder
  - [3.0, 1.8, 90]      # 14
  - [0.8, 5.2, -30]     # 15
goals:                  # x, y [m], one per start
  - [5.4, 5.4]
  - [0.6, 0.6]
  - [5.4, 0.6]
  - [0.6, 5.4]
  - [5.4, 3.8]
  - [0.6, 3.8]
  - [2.4, 5.4]
  - [3.6, 0.6]
  - [1.6, 5.4]
  - [4.4, 0.6]
  - [5.4, 1.6]
  - [0.6, 4.4]
  - [4.2, 3.0]
  - [3.0, 4.2]
  - [4.9, 2.4]
obstacles:              # convex polygons [m]
  - [[1.2, 1.4], [2.2, 1.4], [2.2, 1.9], [1.2, 1.9]]
  - [[3.8, 4.1], [4.8, 4.1], [4.8, 4.6], [3.8, 4.6]]
  - [[2.9, 4.7], [3.1, 4.7], [3.1, 6.0], [2.9, 6.0]]
circles:                # x, y, radius [m]
  - [3.0, 3.0, 0.5]
  - [1.6, 4.4, 0.35]
  - [4.4, 1.6, 0.35]
