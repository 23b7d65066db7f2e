format: hybridnav-world/1
name: corridors_d050_s160000
arena:
  size:
  - 9.757
  - 4.454
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - -4.878
  - -0.725
  to:
  - -2.679
  - -0.725
  thickness: 0.15
- from:
  - -0.14
  - -0.725
  to:
  - 4.878
  - -0.725
  thickness: 0.15
- from:
  - -1.628
  - -0.725
  to:
  - -1.628
  - -2.227
  thickness: 0.15
- from:
  - -0.934
  - -0.725
  to:
  - -0.934
  - -2.227
  thickness: 0.15
- from:
  - -4.878
  - 0.725
  to:
  - -3.802
  - 0.725
  thickness: 0.15
- from:
  - -2.652
  - 0.725
  to:
  - 1.604
  - 0.725
  thickness: 0.15
- from:
  - 3.832
  - 0.725
  to:
  - 4.878
  - 0.725
  thickness: 0.15
- from:
  - -0.524
  - 0.725
  to:
  - -0.524
  - 2.227
  thickness: 0.15
- from:
  - 2.718
  - 0.725
  to:
  - 2.718
  - 2.227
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
    - - -3.678
      - -0.19
    - - 3.678
      - 0.254
    speed: 0.24
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -4.578
      - -3.878
      y:
      - -0.475
      - 0.475
    - type: rect
      x:
      - 3.878
      - 4.578
      y:
      - -0.475
      - 0.475
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - -4.578
      - 4.578
      y:
      - -1.927
      - 1.927
    clearance: 0.3
    min_start_distance: 4.878
