format: hybridnav-world/1
name: aisles_d050_s160000
arena:
  size:
  - 8.15
  - 8.261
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
  - 5.061
- id: shelf1
  type: box
  center:
  - -0.875
  - 0.0
  size:
  - 0.6
  - 5.061
- id: shelf2
  type: box
  center:
  - 0.875
  - 0.0
  size:
  - 0.6
  - 5.061
- id: shelf3
  type: box
  center:
  - 2.625
  - 0.0
  size:
  - 0.6
  - 5.061
moving_obstacles:
- id: cart0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 0.0
      - -3.33
    - - 0.0
      - 3.33
    speed: 0.211
    loop: false
- id: cart1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 1.75
      - -3.33
    - - 1.75
      - 3.33
    speed: 0.103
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
    - -2.53
    - 2.53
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
      - -3.83
      - -2.93
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - -3.775
      - 3.775
      y:
      - 2.93
      - 3.83
    clearance: 0.3
    min_start_distance: 5.061
