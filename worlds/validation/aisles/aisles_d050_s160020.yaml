format: hybridnav-world/1
name: aisles_d050_s160020
arena:
  size:
  - 8.15
  - 7.91
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: shelf0
  type: box
  center:
  - -2.625
  - 0.0
  size:
  - 0.6
  - 4.71
- id: shelf1
  type: box
  center:
  - -0.875
  - 0.0
  size:
  - 0.6
  - 4.71
- id: shelf2
  type: box
  center:
  - 0.875
  - 0.0
  size:
  - 0.6
  - 4.71
- id: shelf3
  type: box
  center:
  - 2.625
  - 0.0
  size:
  - 0.6
  - 4.71
moving_obstacles:
- id: cart0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -3.5
      - -3.155
    - - -3.5
      - 3.155
    speed: 0.163
    loop: false
- id: cart1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 0.0
      - -3.155
    - - 0.0
      - 3.155
    speed: 0.21
    loop: false
random_obstacles:
- id: appearing
  shape:
    type: box
    size:
    - 0.3
    - 0.3
  count:
  - 0
  - 2
  regions:
  - type: rect
    x:
    - -3.675
    - 3.675
    y:
    - -2.355
    - 2.355
  clearance: 0.25
  appear:
    mode: during_episode
    window:
    - 3.0
    - 20.0
spawn:
  robot:
    regions:
    - type: rect
      x:
      - -3.775
      - 3.775
      y:
      - -3.655
      - -2.755
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - -3.775
      - 3.775
      y:
      - 2.755
      - 3.655
    clearance: 0.3
    min_start_distance: 4.71
