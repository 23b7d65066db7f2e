format: hybridnav-world/1
name: cluttered_d080_s160200
arena:
  size:
  - 7.439
  - 7.439
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: c0
  type: box
  center:
  - -0.319
  - 1.368
  size:
  - 0.551
  - 0.551
  yaw: 0.734
- id: c1
  type: box
  center:
  - -0.323
  - -0.508
  size:
  - 0.3
  - 0.3
  yaw: 0.117
- id: c2
  type: cylinder
  center:
  - 0.007
  - -2.637
  radius: 0.188
- id: c3
  type: box
  center:
  - 1.472
  - 2.698
  size:
  - 0.313
  - 0.313
  yaw: 1.529
- id: c4
  type: box
  center:
  - 0.953
  - -0.498
  size:
  - 0.452
  - 0.452
  yaw: 0.004
- id: c5
  type: box
  center:
  - 1.209
  - -2.76
  size:
  - 0.36
  - 0.36
  yaw: 0.312
- id: c6
  type: box
  center:
  - -1.542
  - -1.134
  size:
  - 0.267
  - 0.267
  yaw: 0.592
- id: c7
  type: box
  center:
  - -1.612
  - 1.965
  size:
  - 0.541
  - 0.541
  yaw: 1.149
- id: c8
  type: box
  center:
  - 0.15
  - 2.721
  size:
  - 0.479
  - 0.479
  yaw: 0.068
- id: c9
  type: cylinder
  center:
  - -1.544
  - 0.081
  radius: 0.227
- id: c10
  type: box
  center:
  - 1.659
  - 0.552
  size:
  - 0.345
  - 0.345
  yaw: 1.119
- id: c11
  type: box
  center:
  - -1.343
  - -3.205
  size:
  - 0.252
  - 0.252
  yaw: 0.001
- id: c12
  type: box
  center:
  - -1.941
  - -2.07
  size:
  - 0.236
  - 0.236
  yaw: 0.961
- id: c13
  type: cylinder
  center:
  - -0.518
  - -1.611
  radius: 0.166
- id: c14
  type: cylinder
  center:
  - 1.795
  - -1.896
  radius: 0.134
- id: c15
  type: box
  center:
  - 1.15
  - 1.702
  size:
  - 0.26
  - 0.26
  yaw: 1.134
- id: c16
  type: cylinder
  center:
  - -1.759
  - 3.302
  radius: 0.189
- id: c17
  type: box
  center:
  - 2.017
  - -0.954
  size:
  - 0.204
  - 0.204
  yaw: 1.223
- id: c18
  type: box
  center:
  - 0.756
  - -1.683
  size:
  - 0.332
  - 0.332
  yaw: 0.097
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -1.654
      - -3.22
    - - 1.612
      - 3.22
    speed: 0.116
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -1.084
      - -3.22
    - - -1.195
      - 3.22
    speed: 0.133
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -3.42
      - -2.519
      y:
      - -3.32
      - 3.32
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - 2.519
      - 3.42
      y:
      - -3.32
      - 3.32
    clearance: 0.3
    min_start_distance: 5.039
