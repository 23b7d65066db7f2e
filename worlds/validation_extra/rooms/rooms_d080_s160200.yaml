format: hybridnav-world/1
name: rooms_d080_s160200
arena:
  size:
  - 6.89
  - 6.89
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - 0.0
  - -3.445
  to:
  - 0.0
  - -1.922
  thickness: 0.15
- from:
  - 0.0
  - -1.132
  to:
  - 0.0
  - 0.937
  thickness: 0.15
- from:
  - 0.0
  - 1.727
  to:
  - 0.0
  - 3.445
  thickness: 0.15
- from:
  - -3.445
  - 0.0
  to:
  - -2.632
  - 0.0
  thickness: 0.15
- from:
  - -1.842
  - 0.0
  to:
  - 1.248
  - 0.0
  thickness: 0.15
- from:
  - 2.038
  - 0.0
  to:
  - 3.445
  - 0.0
  thickness: 0.15
static_obstacles:
- id: f00_0
  type: cylinder
  center:
  - -2.103
  - -2.248
  radius: 0.19
- id: f00_1
  type: cylinder
  center:
  - -1.255
  - -1.308
  radius: 0.169
- id: f01_0
  type: cylinder
  center:
  - -1.484
  - 1.616
  radius: 0.187
- id: f10_0
  type: box
  center:
  - 1.937
  - -1.768
  size:
  - 0.42
  - 0.42
  yaw: 1.282
- id: f11_0
  type: cylinder
  center:
  - 1.542
  - 1.734
  radius: 0.183
moving_obstacles:
- id: person0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: orbit
    center:
    - -1.722
    - -1.722
    radius: 0.664
    angular_velocity: 0.177
    phase: 6.064
- id: person1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: orbit
    center:
    - 1.722
    - -1.722
    radius: 0.973
    angular_velocity: -0.23
    phase: 1.083
random_obstacles: []
spawn:
  robot:
    regions: &id001
    - type: rect
      x:
      - -3.045
      - 3.045
      y:
      - -3.045
      - 3.045
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.134
