format: hybridnav-world/1
name: rooms_d080_s160220
arena:
  size:
  - 10.277
  - 6.852
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - -1.713
  - -3.426
  to:
  - -1.713
  - -2.574
  thickness: 0.15
- from:
  - -1.713
  - -1.784
  to:
  - -1.713
  - 1.439
  thickness: 0.15
- from:
  - -1.713
  - 2.229
  to:
  - -1.713
  - 3.426
  thickness: 0.15
- from:
  - 1.713
  - -3.426
  to:
  - 1.713
  - -2.424
  thickness: 0.15
- from:
  - 1.713
  - -1.634
  to:
  - 1.713
  - 0.881
  thickness: 0.15
- from:
  - 1.713
  - 1.671
  to:
  - 1.713
  - 3.426
  thickness: 0.15
- from:
  - -5.139
  - 0.0
  to:
  - -4.006
  - 0.0
  thickness: 0.15
- from:
  - -3.216
  - 0.0
  to:
  - 0.067
  - 0.0
  thickness: 0.15
- from:
  - 0.857
  - 0.0
  to:
  - 2.982
  - 0.0
  thickness: 0.15
- from:
  - 3.772
  - 0.0
  to:
  - 5.139
  - 0.0
  thickness: 0.15
static_obstacles:
- id: f00_0
  type: cylinder
  center:
  - -3.152
  - -1.556
  radius: 0.282
- id: f01_0
  type: box
  center:
  - -2.975
  - 2.176
  size:
  - 0.396
  - 0.396
  yaw: 1.162
- id: f01_1
  type: cylinder
  center:
  - -4.058
  - 1.277
  radius: 0.161
- id: f10_0
  type: box
  center:
  - 0.065
  - -1.959
  size:
  - 0.667
  - 0.667
  yaw: 0.371
- id: f11_0
  type: cylinder
  center:
  - 0.035
  - 1.98
  radius: 0.265
- id: f20_0
  type: box
  center:
  - 3.139
  - -1.653
  size:
  - 0.417
  - 0.417
  yaw: 1.552
- id: f21_0
  type: cylinder
  center:
  - 3.893
  - 2.138
  radius: 0.192
- id: f21_1
  type: cylinder
  center:
  - 2.863
  - 1.284
  radius: 0.23
moving_obstacles:
- id: person0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: orbit
    center:
    - -3.426
    - -1.713
    radius: 0.997
    angular_velocity: 0.386
    phase: 3.633
- id: person1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: orbit
    center:
    - 0.0
    - -1.713
    radius: 0.644
    angular_velocity: 0.395
    phase: 4.456
random_obstacles: []
spawn:
  robot:
    regions: &id001
    - type: rect
      x:
      - -4.739
      - 4.739
      y:
      - -3.026
      - 3.026
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.111
