format: hybridnav-world/1
name: plaza_d050_s180020
arena:
  size:
  - 8.445
  - 8.445
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: p0
  type: cylinder
  center:
  - -0.28
  - -1.602
  radius: 0.442
- id: p1
  type: cylinder
  center:
  - -2.702
  - 2.153
  radius: 0.254
- id: p2
  type: box
  center:
  - -0.623
  - 0.775
  size:
  - 0.637
  - 0.637
  yaw: 0.387
- id: p3
  type: cylinder
  center:
  - 1.682
  - 2.309
  radius: 0.333
- id: p4
  type: box
  center:
  - -2.405
  - -0.708
  size:
  - 0.84
  - 0.84
  yaw: 0.266
- id: p5
  type: cylinder
  center:
  - 2.634
  - -1.157
  radius: 0.303
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -2.201
      - 2.562
    - - 2.201
      - -2.562
    speed: 0.286
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: keyframes
    points:
    - - 0.0
      - -1.578
      - -2.987
    - - 12.644
      - 0.0
      - 0.0
    - - 15.632
      - 0.0
      - 0.0
    - - 28.276
      - 1.578
      - 2.987
    loop: reverse
- id: walker2
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -1.461
      - 3.046
    - - 1.461
      - -3.046
    speed: 0.134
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
    - -3.223
    - 3.223
    y:
    - -3.223
    - 3.223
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
      - -3.823
      - 3.823
      y:
      - -3.823
      - 3.823
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.223
