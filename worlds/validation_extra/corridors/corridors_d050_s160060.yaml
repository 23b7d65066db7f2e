format: hybridnav-world/1
name: corridors_d050_s160060
arena:
  size:
  - 9.031
  - 4.681
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - -4.516
  - -0.725
  to:
  - -1.832
  - -0.725
  thickness: 0.15
- from:
  - 0.142
  - -0.725
  to:
  - 0.333
  - -0.725
  thickness: 0.15
- from:
  - 1.483
  - -0.725
  to:
  - 4.516
  - -0.725
  thickness: 0.15
- from:
  - -0.845
  - -0.725
  to:
  - -0.845
  - -2.341
  thickness: 0.15
- from:
  - 0.237
  - -0.725
  to:
  - 0.237
  - -2.341
  thickness: 0.15
- from:
  - -4.516
  - 0.725
  to:
  - 0.243
  - 0.725
  thickness: 0.15
- from:
  - 2.357
  - 0.725
  to:
  - 4.516
  - 0.725
  thickness: 0.15
- from:
  - 1.3
  - 0.725
  to:
  - 1.3
  - 2.341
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
    - - -3.316
      - -0.219
    - - 3.316
      - -0.089
    speed: 0.124
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -4.216
      - -3.516
      y:
      - -0.475
      - 0.475
    - type: rect
      x:
      - 3.516
      - 4.216
      y:
      - -0.475
      - 0.475
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - -4.216
      - 4.216
      y:
      - -2.041
      - 2.041
    clearance: 0.3
    min_start_distance: 4.516
