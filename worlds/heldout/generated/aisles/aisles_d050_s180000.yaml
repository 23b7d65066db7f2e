format: hybridnav-world/1
name: aisles_d050_s180000
arena:
  size:
  - 6.4
  - 7.973
  wall_thickness: 0.15
  wall_height: 0.5
walls: []
static_obstacles:
- id: shelf0
  type: box
  center:
  - -1.75
  - 0.0
  size:
  - 0.6
  - 4.773
- id: shelf1
  type: box
  center:
  - 0.0
  - 0.0
  size:
  - 0.6
  - 4.773
- id: shelf2
  type: box
  center:
  - 1.75
  - 0.0
  size:
  - 0.6
  - 4.773
moving_obstacles:
- id: cart0
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 2.625
      - -3.186
    - - 2.625
      - 3.186
    speed: 0.199
    loop: false
- id: cart1
  shape:
    type: cylinder
    radius: 0.15
  motion:
    type: waypoints
    points:
    - - 0.875
      - -3.186
    - - 0.875
      - 3.186
    speed: 0.166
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
    - -2.8
    - 2.8
    y:
    - -2.386
    - 2.386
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
      - -2.9
      - 2.9
      y:
      - -3.686
      - -2.786
    clearance: 0.3
  goal:
    regions:
    - type: rect
      x:
      - -2.9
      - 2.9
      y:
      - 2.786
      - 3.686
    clearance: 0.3
    min_start_distance: 4.773
