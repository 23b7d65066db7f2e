format: hybridnav-world/1
name: plaza_d080_s160200
arena:
  size:
  - 9.29
  - 9.29
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: p0
  type: cylinder
  center:
  - -1.202
  - -2.636
  radius: 0.36
- id: p1
  type: box
  center:
  - -0.988
  - 0.255
  size:
  - 0.859
  - 0.859
  yaw: 0.938
- id: p2
  type: cylinder
  center:
  - 2.855
  - 0.86
  radius: 0.389
- id: p3
  type: cylinder
  center:
  - 1.685
  - -2.68
  radius: 0.232
- id: p4
  type: cylinder
  center:
  - 0.899
  - 2.224
  radius: 0.283
- id: p5
  type: box
  center:
  - -2.983
  - 1.404
  size:
  - 0.623
  - 0.623
  yaw: 0.593
- id: p6
  type: box
  center:
  - 1.972
  - -0.934
  size:
  - 0.538
  - 0.538
  yaw: 0.598
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 1.859
      - -3.218
    - - -1.859
      - 3.218
    speed: 0.266
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: keyframes
    points:
    - - 0.0
      - -2.144
      - 3.035
    - - 16.124
      - 0.0
      - 0.0
    - - 18.498
      - 0.0
      - 0.0
    - - 34.622
      - 2.144
      - -3.035
    loop: reverse
- id: walker2
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 0.854
      - 3.617
    - - -0.854
      - -3.617
    speed: 0.113
    loop: false
- id: walker3
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: keyframes
    points:
    - - 0.0
      - -3.674
      - -0.558
    - - 34.682
      - 0.0
      - 0.0
    - - 38.275
      - 0.0
      - 0.0
    - - 72.957
      - 3.674
      - 0.558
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
    - -3.645
    - 3.645
    y:
    - -3.645
    - 3.645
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
      - -4.245
      - 4.245
      y:
      - -4.245
      - 4.245
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.645
