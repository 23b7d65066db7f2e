format: hybridnav-world/1
name: cluttered_d050_s160020
arena:
  size:
  - 8.102
  - 8.102
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: c0
  type: cylinder
  center:
  - 0.138
  - -1.874
  radius: 0.186
- id: c1
  type: cylinder
  center:
  - -0.113
  - 1.544
  radius: 0.271
- id: c2
  type: cylinder
  center:
  - -1.156
  - -1.272
  radius: 0.153
- id: c3
  type: box
  center:
  - 0.363
  - -0.573
  size:
  - 0.384
  - 0.384
  yaw: 1.017
- id: c4
  type: cylinder
  center:
  - -1.99
  - 2.617
  radius: 0.11
- id: c5
  type: box
  center:
  - -2.121
  - -0.58
  size:
  - 0.243
  - 0.243
  yaw: 1.013
- id: c6
  type: cylinder
  center:
  - -1.295
  - -3.498
  radius: 0.148
- id: c7
  type: box
  center:
  - 0.463
  - 3.083
  size:
  - 0.257
  - 0.257
  yaw: 1.272
- id: c8
  type: cylinder
  center:
  - -0.806
  - 3.592
  radius: 0.189
- id: c9
  type: box
  center:
  - -1.304
  - 0.963
  size:
  - 0.207
  - 0.207
  yaw: 0.998
- id: c10
  type: cylinder
  center:
  - 1.973
  - 0.05
  radius: 0.14
- id: c11
  type: box
  center:
  - 1.737
  - -1.624
  size:
  - 0.521
  - 0.521
  yaw: 1.36
- id: c12
  type: box
  center:
  - 1.317
  - -3.254
  size:
  - 0.308
  - 0.308
  yaw: 0.848
- id: c13
  type: cylinder
  center:
  - 1.853
  - 3.698
  radius: 0.132
- id: c14
  type: box
  center:
  - 2.201
  - 2.043
  size:
  - 0.216
  - 0.216
  yaw: 1.354
- id: c15
  type: box
  center:
  - -2.306
  - -2.319
  size:
  - 0.34
  - 0.34
  yaw: 1.535
- id: c16
  type: cylinder
  center:
  - 1.206
  - 1.45
  radius: 0.126
- id: c17
  type: cylinder
  center:
  - 0.013
  - -3.397
  radius: 0.195
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -1.593
      - -3.551
    - - 2.264
      - 3.551
    speed: 0.175
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 0.71
      - -3.551
    - - -2.055
      - 3.551
    speed: 0.225
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -3.751
      - -2.851
      y:
      - -3.651
      - 3.651
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - 2.851
      - 3.751
      y:
      - -3.651
      - 3.651
    clearance: 0.3
    min_start_distance: 5.702
