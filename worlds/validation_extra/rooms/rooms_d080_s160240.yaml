format: hybridnav-world/1
name: rooms_d080_s160240
arena:
  size:
  - 6.767
  - 6.767
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from:
  - 0.0
  - -3.384
  to:
  - 0.0
  - -2.567
  thickness: 0.15
- from:
  - 0.0
  - -1.777
  to:
  - 0.0
  - 0.986
  thickness: 0.15
- from:
  - 0.0
  - 1.776
  to:
  - 0.0
  - 3.384
  thickness: 0.15
- from:
  - -3.384
  - 0.0
  to:
  - -2.722
  - 0.0
  thickness: 0.15
- from:
  - -1.932
  - 0.0
  to:
  - 1.122
  - 0.0
  thickness: 0.15
- from:
  - 1.912
  - 0.0
  to:
  - 3.384
  - 0.0
  thickness: 0.15
static_obstacles:
- id: f00_0
  type: cylinder
  center:
  - -1.989
  - -1.646
  radius: 0.277
- id: f01_0
  type: box
  center:
  - -2.097
  - 1.34
  size:
  - 0.504
  - 0.504
  yaw: 0.887
- id: f10_0
  type: box
  center:
  - 1.957
  - -1.506
  size:
  - 0.555
  - 0.555
  yaw: 0.334
- id: f11_0
  type: cylinder
  center:
  - 1.839
  - 1.582
  radius: 0.315
moving_obstacles:
- id: person0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: orbit
    center:
    - -1.692
    - -1.692
    radius: 0.726
    angular_velocity: -0.163
    phase: 5.94
- id: person1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: orbit
    center:
    - 1.692
    - -1.692
    radius: 0.972
    angular_velocity: -0.224
    phase: 2.65
random_obstacles: []
spawn:
  robot:
    regions: &id001
    - type: rect
      x:
      - -2.984
      - 2.984
      y:
      - -2.984
      - 2.984
    clearance: 0.3
  goal:
    regions: *id001
    clearance: 0.3
    min_start_distance: 4.06
