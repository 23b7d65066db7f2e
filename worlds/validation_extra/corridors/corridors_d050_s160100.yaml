format: hybridnav-world/1
name: corridors_d050_s160100
arena:
  size:
  - 9.815
  - 5.788
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - -4.908
  - -0.725
  to:
  - -1.412
  - -0.725
  thickness: 0.15
- from:
  - -0.262
  - -0.725
  to:
  - 2.605
  - -0.725
  thickness: 0.15
- from:
  - 3.755
  - -0.725
  to:
  - 4.908
  - -0.725
  thickness: 0.15
- from:
  - 1.171
  - -0.725
  to:
  - 1.171
  - -2.894
  thickness: 0.15
- from:
  - -4.908
  - 0.725
  to:
  - -2.29
  - 0.725
  thickness: 0.15
- from:
  - -1.14
  - 0.725
  to:
  - -0.488
  - 0.725
  thickness: 0.15
- from:
  - 0.662
  - 0.725
  to:
  - 1.201
  - 0.725
  thickness: 0.15
- from:
  - 2.351
  - 0.725
  to:
  - 4.908
  - 0.725
  thickness: 0.15
- from:
  - -0.814
  - 0.725
  to:
  - -0.814
  - 2.894
  thickness: 0.15
- from:
  - 0.931
  - 0.725
  to:
  - 0.931
  - 2.894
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
    - - -3.708
      - -0.289
    - - 3.708
      - -0.371
    speed: 0.118
    loop: false
random_obstacles: []
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -4.608
      - -3.908
      y:
      - -0.475
      - 0.475
    - type: rect
      x:
      - 3.908
      - 4.608
      y:
      - -0.475
      - 0.475
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - -4.608
      - 4.608
      y:
      - -2.594
      - 2.594
    clearance: 0.3
    min_start_distance: 4.908
