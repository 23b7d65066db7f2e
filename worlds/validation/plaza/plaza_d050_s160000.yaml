format: hybridnav-world/1
name: plaza_d050_s160000
arena:
  size:
  - 9.415
  - 9.415
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: p0
  type: box
  center:
  - 2.687
  - 1.912
  size:
  - 0.994
  - 0.994
  yaw: 1.431
- id: p1
  type: box
  center:
  - -2.675
  - -2.848
  size:
  - 0.693
  - 0.693
  yaw: 0.755
- id: p2
  type: cylinder
  center:
  - 0.788
  - -0.635
  radius: 0.375
- id: p3
  type: box
  center:
  - 0.279
  - -3.037
  size:
  - 0.693
  - 0.693
  yaw: 0.598
- id: p4
  type: box
  center:
  - -0.441
  - 1.781
  size:
  - 0.521
  - 0.521
  yaw: 0.064
- id: p5
  type: cylinder
  center:
  - -3.187
  - 0.941
  radius: 0.222
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 0.781
      - -3.684
    - - -0.781
      - 3.684
    speed: 0.135
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: keyframes
    points:
    - - 0.0
      - 2.437
      - 2.871
    - - 18.47
      - 0.0
      - 0.0
    - - 21.46
      - 0.0
      - 0.0
    - - 39.93
      - -2.437
      - -2.871
    loop: reverse
- id: walker2
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 1.364
      - -3.51
    - - -1.364
      - 3.51
    speed: 0.131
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
    - -3.707
    - 3.707
    y:
    - -3.707
    - 3.707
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
      - -4.307
      - 4.307
      y:
      - -4.307
      - 4.307
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.707
