format: hybridnav-world/1
name: aisles_d050_s180020
arena:
  size:
  - 8.15
  - 7.414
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
  - 4.214
- id: shelf1
  type: box
  center:
  - -0.875
  - 0.0
  size:
  - 0.6
  - 4.214
- id: shelf2
  type: box
  center:
  - 0.875
  - 0.0
  size:
  - 0.6
  - 4.214
- id: shelf3
  type: box
  center:
  - 2.625
  - 0.0
  size:
  - 0.6
  - 4.214
moving_obstacles:
- id: cart0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 3.5
      - -2.907
    - - 3.5
      - 2.907
    speed: 0.204
    loop: false
- id: cart1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - -1.75
      - -2.907
    - - -1.75
      - 2.907
    speed: 0.186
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
    - -2.107
    - 2.107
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
      - -3.407
      - -2.507
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - -3.775
      - 3.775
      y:
      - 2.507
      - 3.407
    clearance: 0.3
    min_start_distance: 4.214
