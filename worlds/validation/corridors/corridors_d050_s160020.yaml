format: hybridnav-world/1
name: corridors_d050_s160020
arena:
  size:
  - 9.116
  - 5.756
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - -4.558
  - -0.725
  to:
  - -2.233
  - -0.725
  thickness: 0.15
- from:
  - 0.116
  - -0.725
  to:
  - 0.897
  - -0.725
  thickness: 0.15
- from:
  - 2.047
  - -0.725
  to:
  - 4.558
  - -0.725
  thickness: 0.15
- from:
  - -1.059
  - -0.725
  to:
  - -1.059
  - -2.878
  thickness: 0.15
- from:
  - 0.507
  - -0.725
  to:
  - 0.507
  - -2.878
  thickness: 0.15
- from:
  - -4.558
  - 0.725
  to:
  - -2.749
  - 0.725
  thickness: 0.15
- from:
  - -1.599
  - 0.725
  to:
  - 0.727
  - 0.725
  thickness: 0.15
- from:
  - 1.877
  - 0.725
  to:
  - 4.558
  - 0.725
  thickness: 0.15
- from:
  - -0.436
  - 0.725
  to:
  - -0.436
  - 2.878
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
    - - -3.358
      - -0.122
    - - 3.358
      - 0.374
    speed: 0.174
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -4.258
      - -3.558
      y:
      - -0.475
      - 0.475
    - type: rect
      x:
      - 3.558
      - 4.258
      y:
      - -0.475
      - 0.475
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - -4.258
      - 4.258
      y:
      - -2.578
      - 2.578
    clearance: 0.3
    min_start_distance: 4.558
