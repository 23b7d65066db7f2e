format: hybridnav-world/1
name: cluttered_d080_s160220
arena:
  size:
  - 7.969
  - 7.969
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: c0
  type: box
  center:
  - 1.631
  - -1.79
  size:
  - 0.504
  - 0.504
  yaw: 0.141
- id: c1
  type: cylinder
  center:
  - 2.091
  - 1.074
  radius: 0.134
- id: c2
  type: cylinder
  center:
  - -0.962
  - 0.167
  radius: 0.103
- id: c3
  type: box
  center:
  - -1.059
  - -1.93
  size:
  - 0.212
  - 0.212
  yaw: 0.336
- id: c4
  type: box
  center:
  - -1.024
  - 3.389
  size:
  - 0.46
  - 0.46
  yaw: 0.091
- id: c5
  type: cylinder
  center:
  - -0.11
  - -0.99
  radius: 0.167
- id: c6
  type: cylinder
  center:
  - -2.15
  - -3.148
  radius: 0.199
- id: c7
  type: cylinder
  center:
  - -1.795
  - -1.156
  radius: 0.187
- id: c8
  type: cylinder
  center:
  - 1.649
  - 2.798
  radius: 0.29
- id: c9
  type: box
  center:
  - 2.042
  - -3.318
  size:
  - 0.527
  - 0.527
  yaw: 0.208
- id: c10
  type: cylinder
  center:
  - 0.795
  - -3.27
  radius: 0.223
- id: c11
  type: box
  center:
  - -0.536
  - -2.843
  size:
  - 0.253
  - 0.253
  yaw: 1.482
- id: c12
  type: box
  center:
  - 0.997
  - 1.402
  size:
  - 0.477
  - 0.477
  yaw: 0.517
- id: c13
  type: box
  center:
  - -1.571
  - 1.718
  size:
  - 0.305
  - 0.305
  yaw: 1.128
- id: c14
  type: cylinder
  center:
  - -0.342
  - 1.831
  radius: 0.111
- id: c15
  type: cylinder
  center:
  - 0.322
  - 3.244
  radius: 0.254
- id: c16
  type: cylinder
  center:
  - 0.232
  - -0.037
  radius: 0.163
- id: c17
  type: cylinder
  center:
  - 1.28
  - -0.343
  radius: 0.103
- id: c18
  type: box
  center:
  - -2.036
  - 0.091
  size:
  - 0.457
  - 0.457
  yaw: 0.444
- id: c19
  type: box
  center:
  - -2.132
  - 2.848
  size:
  - 0.331
  - 0.331
  yaw: 1.265
- id: c20
  type: cylinder
  center:
  - 0.016
  - -2.023
  radius: 0.101
- id: c21
  type: cylinder
  center:
  - -0.144
  - 0.87
  radius: 0.178
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -0.909
      - -3.485
    - - 1.385
      - 3.485
    speed: 0.383
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -0.933
      - -3.485
    - - 0.141
      - 3.485
    speed: 0.172
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -3.685
      - -2.785
      y:
      - -3.585
      - 3.585
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - 2.785
      - 3.685
      y:
      - -3.585
      - 3.585
    clearance: 0.3
    min_start_distance: 5.569
