format: hybridnav-world/1
name: cluttered_d080_s160240
arena:
  size:
  - 7.639
  - 7.639
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: c0
  type: box
  center:
  - -0.991
  - 2.688
  size:
  - 0.453
  - 0.453
  yaw: 0.211
- id: c1
  type: cylinder
  center:
  - 0.907
  - 1.087
  radius: 0.239
- id: c2
  type: box
  center:
  - -0.376
  - -2.476
  size:
  - 0.276
  - 0.276
  yaw: 1.12
- id: c3
  type: cylinder
  center:
  - -0.592
  - -0.037
  radius: 0.166
- id: c4
  type: box
  center:
  - -0.216
  - 1.047
  size:
  - 0.212
  - 0.212
  yaw: 0.14
- id: c5
  type: box
  center:
  - -1.616
  - 1.352
  size:
  - 0.417
  - 0.417
  yaw: 0.661
- id: c6
  type: box
  center:
  - 1.208
  - -0.199
  size:
  - 0.568
  - 0.568
  yaw: 0.795
- id: c7
  type: cylinder
  center:
  - -0.594
  - -1.136
  radius: 0.282
- id: c8
  type: cylinder
  center:
  - -1.684
  - -1.408
  radius: 0.179
- id: c9
  type: cylinder
  center:
  - 1.657
  - 2.779
  radius: 0.119
- id: c10
  type: cylinder
  center:
  - 1.123
  - -1.93
  radius: 0.225
- id: c11
  type: cylinder
  center:
  - 1.472
  - -3.029
  radius: 0.183
- id: c12
  type: cylinder
  center:
  - -1.862
  - -2.716
  radius: 0.298
- id: c13
  type: cylinder
  center:
  - 0.198
  - 3.073
  radius: 0.235
- id: c14
  type: cylinder
  center:
  - 0.557
  - 2.116
  radius: 0.107
- id: c15
  type: box
  center:
  - -1.956
  - 0.233
  size:
  - 0.282
  - 0.282
  yaw: 0.991
- id: c16
  type: cylinder
  center:
  - 1.969
  - 1.71
  radius: 0.189
- id: c17
  type: cylinder
  center:
  - -0.892
  - -3.421
  radius: 0.183
- id: c18
  type: cylinder
  center:
  - 2.039
  - -1.312
  radius: 0.142
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 1.008
      - -3.32
    - - -0.905
      - 3.32
    speed: 0.312
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 2.258
      - -3.32
    - - 0.093
      - 3.32
    speed: 0.375
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -3.52
      - -2.62
      y:
      - -3.42
      - 3.42
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - 2.62
      - 3.52
      y:
      - -3.42
      - 3.42
    clearance: 0.3
    min_start_distance: 5.239
