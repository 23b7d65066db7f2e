format: hybridnav-world/1
name: rooms_d050_s180000
arena:
  size:
  - 6.971
  - 6.971
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - 0.0
  - -3.485
  to:
  - 0.0
  - -1.75
  thickness: 0.15
- from:
  - 0.0
  - -0.75
  to:
  - 0.0
  - 1.805
  thickness: 0.15
- from:
  - 0.0
  - 2.805
  to:
  - 0.0
  - 3.485
  thickness: 0.15
- from:
  - -3.485
  - 0.0
  to:
  - -1.607
  - 0.0
  thickness: 0.15
- from:
  - -0.607
  - 0.0
  to:
  - 1.311
  - 0.0
  thickness: 0.15
- from:
  - 2.311
  - 0.0
  to:
  - 3.485
  - 0.0
  thickness: 0.15
static_obstacles:
- id: f00_0
  type: box
  center:
  - -1.89
  - -1.491
  size:
  - 0.651
  - 0.651
  yaw: 0.627
- id: f01_0
  type: box
  center:
  - -1.357
  - 2.124
  size:
  - 0.454
  - 0.454
  yaw: 0.849
- id: f10_0
  type: box
  center:
  - 1.897
  - -2.257
  size:
  - 0.386
  - 0.386
  yaw: 0.16
- id: f11_0
  type: box
  center:
  - 1.936
  - 1.939
  size:
  - 0.355
  - 0.355
  yaw: 0.452
moving_obstacles:
- id: person0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: orbit
    center:
    - -1.743
    - -1.743
    radius: 0.897
    angular_velocity: -0.288
    phase: 2.189
random_obstacles: []
spawn:
  robot:
    regions: &id001
    - type: rect
      x:
      - -3.085
      - 3.085
      y:
      - -3.085
      - 3.085
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.182
