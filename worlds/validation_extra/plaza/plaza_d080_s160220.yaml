format: hybridnav-world/1
name: plaza_d080_s160220
arena:
  size:
  - 9.59
  - 9.59
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: p0
  type: box
  center:
  - -0.345
  - 1.042
  size:
  - 0.958
  - 0.958
  yaw: 0.554
- id: p1
  type: cylinder
  center:
  - -0.11
  - -2.474
  radius: 0.308
- id: p2
  type: box
  center:
  - -2.646
  - -2.047
  size:
  - 0.429
  - 0.429
  yaw: 0.061
- id: p3
  type: cylinder
  center:
  - -0.026
  - 3.297
  radius: 0.34
- id: p4
  type: cylinder
  center:
  - 1.843
  - -2.381
  radius: 0.411
- id: p5
  type: box
  center:
  - 2.446
  - 0.965
  size:
  - 0.805
  - 0.805
  yaw: 1.122
- id: p6
  type: cylinder
  center:
  - -3.362
  - 1.372
  radius: 0.274
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -1.985
      - 3.282
    - - 1.985
      - -3.282
    speed: 0.359
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: keyframes
    points:
    - - 0.0
      - -2.377
      - 3.011
    - - 14.881
      - 0.0
      - 0.0
    - - 18.363
      - 0.0
      - 0.0
    - - 33.244
      - 2.377
      - -3.011
    loop: reverse
- id: walker2
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -0.738
      - 3.764
    - - 0.738
      - -3.764
    speed: 0.172
    loop: false
- id: walker3
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: keyframes
    points:
    - - 0.0
      - -3.83
      - -0.216
    - - 35.949
      - 0.0
      - 0.0
    - - 39.095
      - 0.0
      - 0.0
    - - 75.044
      - 3.83
      - 0.216
    loop: reverse
random_obstacles:
- id: appearing
  shape:
    type: box
    size:
    - 0.3
    - 0.3
  count:
  - 0
  - 3
  regions:
  - type: rect
    x:
    - -3.795
    - 3.795
    y:
    - -3.795
    - 3.795
  clearance: 0.6
  appear:
    mode: during_episode
    window:
    - 3.0
    - 20.0
spawn:
  robot:
    regions: &id001
    - type: rect
      x:
      - -4.395
      - 4.395
      y:
      - -4.395
      - 4.395
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.795
