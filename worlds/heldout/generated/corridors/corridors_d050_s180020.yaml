format: hybridnav-world/1
name: corridors_d050_s180020
arena:
  size:
  - 9.254
  - 6.11
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - -4.627
  - -0.725
  to:
  - 1.41
  - -0.725
  thickness: 0.15
- from:
  - 3.3
  - -0.725
  to:
  - 4.627
  - -0.725
  thickness: 0.15
- from:
  - 2.355
  - -0.725
  to:
  - 2.355
  - -3.055
  thickness: 0.15
- from:
  - -4.627
  - 0.725
  to:
  - -2.971
  - 0.725
  thickness: 0.15
- from:
  - -1.455
  - 0.725
  to:
  - 4.627
  - 0.725
  thickness: 0.15
- from:
  - -2.213
  - 0.725
  to:
  - -2.213
  - 3.055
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
    - - -3.427
      - -0.035
    - - 3.427
      - 0.215
    speed: 0.244
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -4.327
      - -3.627
      y:
      - -0.475
      - 0.475
    - type: rect
      x:
      - 3.627
      - 4.327
      y:
      - -0.475
      - 0.475
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - -4.327
      - 4.327
      y:
      - -2.755
      - 2.755
    clearance: 0.3
    min_start_distance: 4.627
