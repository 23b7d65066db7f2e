format: hybridnav-world/1
name: corridors_d050_s160040
arena:
  size:
  - 9.112
  - 6.378
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - -4.556
  - -0.725
  to:
  - -1.376
  - -0.725
  thickness: 0.15
- from:
  - -0.226
  - -0.725
  to:
  - 1.665
  - -0.725
  thickness: 0.15
- from:
  - 3.563
  - -0.725
  to:
  - 4.556
  - -0.725
  thickness: 0.15
- from:
  - 0.719
  - -0.725
  to:
  - 0.719
  - -3.189
  thickness: 0.15
- from:
  - 2.614
  - -0.725
  to:
  - 2.614
  - -3.189
  thickness: 0.15
- from:
  - -4.556
  - 0.725
  to:
  - 1.705
  - 0.725
  thickness: 0.15
- from:
  - 3.247
  - 0.725
  to:
  - 4.556
  - 0.725
  thickness: 0.15
- from:
  - 2.476
  - 0.725
  to:
  - 2.476
  - 3.189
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
    - - -3.356
      - 0.209
    - - 3.356
      - -0.37
    speed: 0.254
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -4.256
      - -3.556
      y:
      - -0.475
      - 0.475
    - type: rect
      x:
      - 3.556
      - 4.256
      y:
      - -0.475
      - 0.475
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - -4.256
      - 4.256
      y:
      - -2.889
      - 2.889
    clearance: 0.3
    min_start_distance: 4.556
