format: hybridnav-world/1
name: cluttered_d050_s180020
arena:
  size:
  - 7.957
  - 7.957
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: c0
  type: cylinder
  center:
  - -1.143
  - -1.36
  radius: 0.273
- id: c1
  type: box
  center:
  - 1.561
  - 1.45
  size:
  - 0.246
  - 0.246
  yaw: 0.784
- id: c2
  type: box
  center:
  - 0.301
  - -1.083
  size:
  - 0.417
  - 0.417
  yaw: 1.451
- id: c3
  type: cylinder
  center:
  - -2.159
  - 0.691
  radius: 0.182
- id: c4
  type: box
  center:
  - -1.185
  - 2.57
  size:
  - 0.44
  - 0.44
  yaw: 0.714
- id: c5
  type: cylinder
  center:
  - 0.06
  - 0.889
  radius: 0.173
- id: c6
  type: cylinder
  center:
  - -1.082
  - -3.281
  radius: 0.117
- id: c7
  type: box
  center:
  - 0.235
  - 2.432
  size:
  - 0.353
  - 0.353
  yaw: 1.478
- id: c8
  type: cylinder
  center:
  - 1.514
  - -0.175
  radius: 0.161
- id: c9
  type: box
  center:
  - -0.752
  - -0.098
  size:
  - 0.22
  - 0.22
  yaw: 1.122
- id: c10
  type: box
  center:
  - 1.288
  - -2.958
  size:
  - 0.409
  - 0.409
  yaw: 0.65
- id: c11
  type: box
  center:
  - 1.684
  - -1.412
  size:
  - 0.3
  - 0.3
  yaw: 0.144
- id: c12
  type: cylinder
  center:
  - 2.11
  - 3.277
  radius: 0.245
- id: c13
  type: cylinder
  center:
  - -2.292
  - 3.322
  radius: 0.101
- id: c14
  type: cylinder
  center:
  - -2.319
  - -2.042
  radius: 0.156
- id: c15
  type: cylinder
  center:
  - 0.795
  - 3.549
  radius: 0.143
- id: c16
  type: box
  center:
  - -0.165
  - -2.481
  size:
  - 0.254
  - 0.254
  yaw: 0.154
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -1.302
      - -3.478
    - - -1.131
      - 3.478
    speed: 0.176
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 1.441
      - -3.478
    - - -0.518
      - 3.478
    speed: 0.162
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -3.679
      - -2.779
      y:
      - -3.579
      - 3.579
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - 2.779
      - 3.679
      y:
      - -3.579
      - 3.579
    clearance: 0.3
    min_start_distance: 5.557
