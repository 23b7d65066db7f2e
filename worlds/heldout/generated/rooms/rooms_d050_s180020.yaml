format: hybridnav-world/1
name: rooms_d050_s180020
arena:
  size:
  - 10.483
  - 6.988
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - -1.747
  - -3.494
  to:
  - -1.747
  - -1.682
  thickness: 0.15
- from:
  - -1.747
  - -0.682
  to:
  - -1.747
  - 1.671
  thickness: 0.15
- from:
  - -1.747
  - 2.671
  to:
  - -1.747
  - 3.494
  thickness: 0.15
- from:
  - 1.747
  - -3.494
  to:
  - 1.747
  - -1.692
  thickness: 0.15
- from:
  - 1.747
  - -0.692
  to:
  - 1.747
  - 1.393
  thickness: 0.15
- from:
  - 1.747
  - 2.393
  to:
  - 1.747
  - 3.494
  thickness: 0.15
- from:
  - -5.241
  - 0.0
  to:
  - -3.96
  - 0.0
  thickness: 0.15
- from:
  - -2.96
  - 0.0
  to:
  - -1.185
  - 0.0
  thickness: 0.15
- from:
  - -0.185
  - 0.0
  to:
  - 3.173
  - 0.0
  thickness: 0.15
- from:
  - 4.173
  - 0.0
  to:
  - 5.241
  - 0.0
  thickness: 0.15
static_obstacles:
- id: f00_0
  type: box
  center:
  - -3.537
  - -1.667
  size:
  - 0.336
  - 0.336
  yaw: 0.704
- id: f01_0
  type: cylinder
  center:
  - -3.318
  - 2.35
  radius: 0.193
- id: f01_1
  type: cylinder
  center:
  - -3.788
  - 1.157
  radius: 0.183
- id: f10_0
  type: cylinder
  center:
  - -0.399
  - -1.655
  radius: 0.328
- id: f11_0
  type: cylinder
  center:
  - 0.185
  - 1.733
  radius: 0.205
- id: f20_0
  type: cylinder
  center:
  - 4.04
  - -2.378
  radius: 0.187
- id: f20_1
  type: cylinder
  center:
  - 3.173
  - -1.246
  radius: 0.199
- id: f21_0
  type: box
  center:
  - 3.06
  - 1.344
  size:
  - 0.426
  - 0.426
  yaw: 0.895
moving_obstacles:
- id: person0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: orbit
    center:
    - -3.494
    - -1.747
    radius: 0.795
    angular_velocity: -0.224
    phase: 5.907
random_obstacles: []
spawn:
  robot:
    regions: &id001
    - type: rect
      x:
      - -4.841
      - 4.841
      y:
      - -3.094
      - 3.094
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.193
