format: hybridnav-world/1
name: plaza_d050_s160020
arena:
  size:
  - 9.48
  - 9.48
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: p0
  type: cylinder
  center:
  - 1.38
  - -1.843
  radius: 0.477
- id: p1
  type: box
  center:
  - 2.803
  - 0.083
  size:
  - 0.644
  - 0.644
  yaw: 1.494
- id: p2
  type: cylinder
  center:
  - -3.004
  - 2.104
  radius: 0.44
- id: p3
  type: cylinder
  center:
  - -1.627
  - -2.34
  radius: 0.42
- id: p4
  type: cylinder
  center:
  - -0.739
  - -0.478
  radius: 0.482
- id: p5
  type: cylinder
  center:
  - 1.922
  - 1.828
  radius: 0.496
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 3.48
      - 1.507
    - - -3.48
      - -1.507
    speed: 0.124
    loop: false
- id: walker1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: keyframes
    points:
    - - 0.0
      - 2.996
      - -2.324
    - - 33.017
      - 0.0
      - 0.0
    - - 35.194
      - 0.0
      - 0.0
    - - 68.211
      - -2.996
      - 2.324
    loop: reverse
- id: walker2
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -1.644
      - -3.417
    - - 1.644
      - 3.417
    speed: 0.142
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
    - -3.74
    - 3.74
    y:
    - -3.74
    - 3.74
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
      - -4.34
      - 4.34
      y:
      - -4.34
      - 4.34
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.74
