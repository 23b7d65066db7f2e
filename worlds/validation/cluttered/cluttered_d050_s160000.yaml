format: hybridnav-world/1
name: cluttered_d050_s160000
arena:
  size:
  - 7.779
  - 7.779
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: c0
  type: cylinder
  center:
  - -1.253
  - -2.082
  radius: 0.107
- id: c1
  type: cylinder
  center:
  - 1.163
  - 2.461
  radius: 0.26
- id: c2
  type: cylinder
  center:
  - 1.074
  - -3.205
  radius: 0.13
- id: c3
  type: box
  center:
  - -0.334
  - 1.438
  size:
  - 0.474
  - 0.474
  yaw: 1.406
- id: c4
  type: box
  center:
  - -2.109
  - -0.224
  size:
  - 0.363
  - 0.363
  yaw: 1.424
- id: c5
  type: cylinder
  center:
  - -2.218
  - 2.337
  radius: 0.121
- id: c6
  type: cylinder
  center:
  - 1.176
  - 0.224
  radius: 0.223
- id: c7
  type: box
  center:
  - 0.344
  - -1.017
  size:
  - 0.404
  - 0.404
  yaw: 0.736
- id: c8
  type: cylinder
  center:
  - -0.011
  - -2.541
  radius: 0.26
- id: c9
  type: cylinder
  center:
  - -0.952
  - 3.277
  radius: 0.221
- id: c10
  type: cylinder
  center:
  - 2.177
  - 1.055
  radius: 0.129
- id: c11
  type: cylinder
  center:
  - -1.48
  - -3.3
  radius: 0.217
- id: c12
  type: box
  center:
  - 2.174
  - -1.653
  size:
  - 0.223
  - 0.223
  yaw: 0.518
- id: c13
  type: cylinder
  center:
  - -2.016
  - 1.125
  radius: 0.116
- id: c14
  type: cylinder
  center:
  - 2.173
  - 3.245
  radius: 0.1
- id: c15
  type: box
  center:
  - -0.674
  - -0.059
  size:
  - 0.347
  - 0.347
  yaw: 0.905
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -2.044
      - -3.389
    - - 0.117
      - 3.389
    speed: 0.267
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -1.036
      - -3.389
    - - 1.995
      - 3.389
    speed: 0.267
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -3.59
      - -2.689
      y:
      - -3.49
      - 3.49
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - 2.689
      - 3.59
      y:
      - -3.49
      - 3.49
    clearance: 0.3
    min_start_distance: 5.379
