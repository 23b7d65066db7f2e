format: hybridnav-world/1
name: corridors_d050_s180000
arena:
  size:
  - 10.545
  - 5.729
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - -5.272
  - -0.725
  to:
  - -1.563
  - -0.725
  thickness: 0.15
- from:
  - 0.137
  - -0.725
  to:
  - 5.272
  - -0.725
  thickness: 0.15
- from:
  - -0.713
  - -0.725
  to:
  - -0.713
  - -2.864
  thickness: 0.15
- from:
  - -5.272
  - 0.725
  to:
  - -3.641
  - 0.725
  thickness: 0.15
- from:
  - -2.491
  - 0.725
  to:
  - -2.392
  - 0.725
  thickness: 0.15
- from:
  - -1.242
  - 0.725
  to:
  - -0.554
  - 0.725
  thickness: 0.15
- from:
  - 0.596
  - 0.725
  to:
  - 5.272
  - 0.725
  thickness: 0.15
- from:
  - -2.441
  - 0.725
  to:
  - -2.441
  - 2.864
  thickness: 0.15
- from:
  - -0.898
  - 0.725
  to:
  - -0.898
  - 2.864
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
    - - -4.072
      - -0.183
    - - 4.072
      - 0.081
    speed: 0.123
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -4.972
      - -4.272
      y:
      - -0.475
      - 0.475
    - type: rect
      x:
      - 4.272
      - 4.972
      y:
      - -0.475
      - 0.475
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - -4.972
      - 4.972
      y:
      - -2.564
      - 2.564
    clearance: 0.3
    min_start_distance: 5.272
