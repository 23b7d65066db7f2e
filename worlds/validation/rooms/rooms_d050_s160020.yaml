format: hybridnav-world/1
name: rooms_d050_s160020
arena:
  size:
  - 9.218
  - 6.146
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - -1.536
  - -3.073
  to:
  - -1.536
  - -1.837
  thickness: 0.15
- from:
  - -1.536
  - -0.837
  to:
  - -1.536
  - 1.197
  thickness: 0.15
- from:
  - -1.536
  - 2.197
  to:
  - -1.536
  - 3.073
  thickness: 0.15
- from:
  - 1.536
  - -3.073
  to:
  - 1.536
  - -1.697
  thickness: 0.15
- from:
  - 1.536
  - -0.697
  to:
  - 1.536
  - 0.685
  thickness: 0.15
- from:
  - 1.536
  - 1.685
  to:
  - 1.536
  - 3.073
  thickness: 0.15
- from:
  - -4.609
  - 0.0
  to:
  - -3.585
  - 0.0
  thickness: 0.15
- from:
  - -2.585
  - 0.0
  to:
  - -0.646
  - 0.0
  thickness: 0.15
- from:
  - 0.354
  - 0.0
  to:
  - 2.309
  - 0.0
  thickness: 0.15
- from:
  - 3.309
  - 0.0
  to:
  - 4.609
  - 0.0
  thickness: 0.15
static_obstacles:
- id: f00_0
  type: cylinder
  center:
  - -3.26
  - -1.84
  radius: 0.233
- id: f01_0
  type: cylinder
  center:
  - -3.112
  - 1.592
  radius: 0.258
- id: f10_0
  type: cylinder
  center:
  - -0.233
  - -1.596
  radius: 0.186
- id: f11_0
  type: box
  center:
  - -0.105
  - 1.639
  size:
  - 0.601
  - 0.601
  yaw: 0.8
- id: f20_0
  type: box
  center:
  - 3.109
  - -1.331
  size:
  - 0.362
  - 0.362
  yaw: 0.094
- id: f21_0
  type: cylinder
  center:
  - 2.725
  - 1.453
  radius: 0.18
moving_obstacles:
- id: person0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: orbit
    center:
    - -3.073
    - -1.536
    radius: 0.646
    angular_velocity: -0.256
    phase: 3.913
random_obstacles: []
spawn:
  robot:
    regions: &id001
    - type: rect
      x:
      - -4.209
      - 4.209
      y:
      - -2.673
      - 2.673
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 3.687
