format: hybridnav-world/1
name: plaza_d080_s160240
arena:
  size:
  - 8.029
  - 8.029
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: p0
  type: box
  center:
  - -1.26
  - 2.075
  size:
  - 0.671
  - 0.671
  yaw: 1.333
- id: p1
  type: box
  center:
  - -2.181
  - -0.955
  size:
  - 0.905
  - 0.905
  yaw: 1.243
- id: p2
  type: cylinder
  center:
  - 2.329
  - 0.826
  radius: 0.266
- id: p3
  type: box
  center:
  - 1.679
  - -2.314
  size:
  - 0.717
  - 0.717
  yaw: 1.233
- id: p4
  type: box
  center:
  - 2.111
  - 2.485
  size:
  - 0.434
  - 0.434
  yaw: 1.241
- id: p5
  type: box
  center:
  - -0.147
  - -0.357
  size:
  - 0.645
  - 0.645
  yaw: 1.452
- id: p6
  type: cylinder
  center:
  - 0.699
  - 1.411
  radius: 0.261
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -0.748
      - 3.123
    - - 0.748
      - -3.123
    speed: 0.144
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: keyframes
    points:
    - - 0.0
      - 2.059
      - 2.465
    - - 13.084
      - 0.0
      - 0.0
    - - 16.685
      - 0.0
      - 0.0
    - - 29.77
      - -2.059
      - -2.465
    loop: reverse
- id: walker2
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -0.322
      - -3.195
    - - 0.322
      - 3.195
    speed: 0.171
    loop: false
- id: walker3
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: keyframes
    points:
    - - 0.0
      - -1.438
      - 2.872
    - - 10.076
      - 0.0
      - 0.0
    - - 11.503
      - 0.0
      - 0.0
    - - 21.579
      - 1.438
      - -2.872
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
    - -3.014
    - 3.014
    y:
    - -3.014
    - 3.014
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
      - -3.615
      - 3.615
      y:
      - -3.615
      - 3.615
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.014
