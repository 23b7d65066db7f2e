format: hybridnav-world/1
name: plaza_d050_s180000
arena:
  size:
  - 8.867
  - 8.867
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: p0
  type: cylinder
  center:
  - -2.511
  - -0.964
  radius: 0.35
- id: p1
  type: box
  center:
  - 1.082
  - 1.125
  size:
  - 0.582
  - 0.582
  yaw: 0.46
- id: p2
  type: cylinder
  center:
  - 1.719
  - -0.838
  radius: 0.218
- id: p3
  type: cylinder
  center:
  - -0.343
  - -1.373
  radius: 0.334
- id: p4
  type: cylinder
  center:
  - -2.87
  - 1.771
  radius: 0.427
- id: p5
  type: cylinder
  center:
  - -1.705
  - -2.82
  radius: 0.262
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 1.28
      - 3.308
    - - -1.28
      - -3.308
    speed: 0.113
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: keyframes
    points:
    - - 0.0
      - 3.333
      - -1.212
    - - 21.59
      - 0.0
      - 0.0
    - - 23.733
      - 0.0
      - 0.0
    - - 45.323
      - -3.333
      - 1.212
    loop: reverse
- id: walker2
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -1.52
      - -3.204
    - - 1.52
      - 3.204
    speed: 0.17
    loop: false
random_obstacles:
- id: appearing
  shape:
    type: box
    size:
    - 0.3
    - 0.3
  count:
  - 0
  - 2
  regions:
  - type: rect
    x:
    - -3.434
    - 3.434
    y:
    - -3.434
    - 3.434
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
      - -4.034
      - 4.034
      y:
      - -4.034
      - 4.034
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.434
