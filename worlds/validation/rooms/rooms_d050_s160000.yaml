format: hybridnav-world/1
name: rooms_d050_s160000
arena:
  size:
  - 10.647
  - 7.098
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - -1.775
  - -3.549
  to:
  - -1.775
  - -1.635
  thickness: 0.15
- from:
  - -1.775
  - -0.635
  to:
  - -1.775
  - 1.458
  thickness: 0.15
- from:
  - -1.775
  - 2.458
  to:
  - -1.775
  - 3.549
  thickness: 0.15
- from:
  - 1.775
  - -3.549
  to:
  - 1.775
  - -2.905
  thickness: 0.15
- from:
  - 1.775
  - -1.905
  to:
  - 1.775
  - 1.057
  thickness: 0.15
- from:
  - 1.775
  - 2.057
  to:
  - 1.775
  - 3.549
  thickness: 0.15
- from:
  - -5.324
  - 0.0
  to:
  - -4.103
  - 0.0
  thickness: 0.15
- from:
  - -3.103
  - 0.0
  to:
  - 0.006
  - 0.0
  thickness: 0.15
- from:
  - 1.006
  - 0.0
  to:
  - 3.253
  - 0.0
  thickness: 0.15
- from:
  - 4.253
  - 0.0
  to:
  - 5.324
  - 0.0
  thickness: 0.15
static_obstacles:
- id: f00_0
  type: cylinder
  center:
  - -3.156
  - -2.069
  radius: 0.273
- id: f01_0
  type: cylinder
  center:
  - -2.939
  - 2.118
  radius: 0.198
- id: f10_0
  type: box
  center:
  - 0.463
  - -2.221
  size:
  - 0.444
  - 0.444
  yaw: 0.012
- id: f10_1
  type: cylinder
  center:
  - -0.623
  - -1.085
  radius: 0.173
- id: f11_0
  type: box
  center:
  - -0.058
  - 2.297
  size:
  - 0.462
  - 0.462
  yaw: 0.115
- id: f20_0
  type: cylinder
  center:
  - 4.011
  - -1.769
  radius: 0.188
- id: f21_0
  type: box
  center:
  - 3.597
  - 1.997
  size:
  - 0.669
  - 0.669
  yaw: 0.125
moving_obstacles:
- id: person0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: orbit
    center:
    - -3.549
    - -1.775
    radius: 0.778
    angular_velocity: -0.288
    phase: 3.971
random_obstacles: []
spawn:
  robot:
    regions: &id001
    - type: rect
      x:
      - -4.924
      - 4.924
      y:
      - -3.149
      - 3.149
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.259
