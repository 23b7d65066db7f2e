format: hybridnav-world/1
name: cluttered_d050_s180000
arena:
  size:
  - 7.623
  - 7.623
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: c0
  type: box
  center:
  - -1.063
  - 0.635
  size:
  - 0.529
  - 0.529
  yaw: 0.697
- id: c1
  type: box
  center:
  - 1.753
  - 1.256
  size:
  - 0.511
  - 0.511
  yaw: 1.474
- id: c2
  type: cylinder
  center:
  - -2.107
  - -2.12
  radius: 0.121
- id: c3
  type: box
  center:
  - -0.851
  - -3.255
  size:
  - 0.322
  - 0.322
  yaw: 1.158
- id: c4
  type: cylinder
  center:
  - -0.457
  - 3.033
  radius: 0.235
- id: c5
  type: cylinder
  center:
  - 1.58
  - -3.065
  radius: 0.166
- id: c6
  type: box
  center:
  - 1.17
  - -0.67
  size:
  - 0.349
  - 0.349
  yaw: 1.126
- id: c7
  type: cylinder
  center:
  - 0.896
  - 3.241
  radius: 0.251
- id: c8
  type: cylinder
  center:
  - -0.313
  - -0.794
  radius: 0.226
- id: c9
  type: cylinder
  center:
  - 0.161
  - -2.165
  radius: 0.102
- id: c10
  type: cylinder
  center:
  - -2.099
  - 1.903
  radius: 0.133
- id: c11
  type: box
  center:
  - -2.039
  - -0.535
  size:
  - 0.235
  - 0.235
  yaw: 1.316
- id: c12
  type: cylinder
  center:
  - 0.101
  - 1.503
  radius: 0.227
- id: c13
  type: cylinder
  center:
  - 0.392
  - 0.304
  radius: 0.114
- id: c14
  type: cylinder
  center:
  - -2.062
  - 3.253
  radius: 0.174
- id: c15
  type: cylinder
  center:
  - 1.956
  - -1.789
  radius: 0.209
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 0.22
      - -3.312
    - - 0.318
      - 3.312
    speed: 0.254
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 2.024
      - -3.312
    - - 0.258
      - 3.312
    speed: 0.116
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -3.512
      - -2.612
      y:
      - -3.412
      - 3.412
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - 2.612
      - 3.512
      y:
      - -3.412
      - 3.412
    clearance: 0.3
    min_start_distance: 5.223
