format: hybridnav-world/1
name: corridors_d050_s160080
arena:
  size:
  - 10.323
  - 5.103
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - -5.162
  - -0.725
  to:
  - -1.503
  - -0.725
  thickness: 0.15
- from:
  - -0.353
  - -0.725
  to:
  - 0.013
  - -0.725
  thickness: 0.15
- from:
  - 1.163
  - -0.725
  to:
  - 5.162
  - -0.725
  thickness: 0.15
- from:
  - -0.17
  - -0.725
  to:
  - -0.17
  - -2.551
  thickness: 0.15
- from:
  - -5.162
  - 0.725
  to:
  - -2.604
  - 0.725
  thickness: 0.15
- from:
  - -1.454
  - 0.725
  to:
  - 1.11
  - 0.725
  thickness: 0.15
- from:
  - 2.26
  - 0.725
  to:
  - 5.162
  - 0.725
  thickness: 0.15
- from:
  - -0.172
  - 0.725
  to:
  - -0.172
  - 2.551
  thickness: 0.15
static_obstacles: []
moving_obstacles:
- id: walker0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -3.962
      - 0.297
    - - 3.962
      - 0.322
    speed: 0.247
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -4.862
      - -4.162
      y:
      - -0.475
      - 0.475
    - type: rect
      x:
      - 4.162
      - 4.862
      y:
      - -0.475
      - 0.475
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - -4.862
      - 4.862
      y:
      - -2.251
      - 2.251
    clearance: 0.3
    min_start_distance: 5.162
