# Held out (issue 26): a cafe, written before anything ran on it. Eight tables with two
# chairs each, a counter along the top wall, two waiters who carry orders to tables and
# wait there (timed keyframes), a guest walking along the walls, bags left on the floor.
format: hybridnav-world/1
name: cafe_8x8
arena:
  size: [8.0, 8.0]
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from: [-4.0, 3.0]
  to: [-1.2, 3.0]
  thickness: 0.15
static_obstacles:
- id: table0
  type: cylinder
  center: [-2.2, 2.0]
  radius: 0.35
- id: chair00
  type: box
  center: [-1.627, 2.177]
  size: [0.3, 0.3]
  yaw: 0.3
- id: chair01
  type: box
  center: [-2.773, 1.823]
  size: [0.3, 0.3]
  yaw: 3.442
- id: table1
  type: cylinder
  center: [0.0, 2.2]
  radius: 0.35
- id: chair10
  type: box
  center: [0.16, 2.778]
  size: [0.3, 0.3]
  yaw: 1.3
- id: chair11
  type: box
  center: [-0.16, 1.622]
  size: [0.3, 0.3]
  yaw: 4.442
- id: table2
  type: cylinder
  center: [2.2, 2.0]
  radius: 0.35
- id: chair20
  type: box
  center: [1.8, 2.447]
  size: [0.3, 0.3]
  yaw: 2.3
- id: chair21
  type: box
  center: [2.6, 1.553]
  size: [0.3, 0.3]
  yaw: 5.442
- id: table3
  type: cylinder
  center: [-2.3, -0.2]
  radius: 0.35
- id: chair30
  type: box
  center: [-2.892, -0.295]
  size: [0.3, 0.3]
  yaw: 3.3
- id: chair31
  type: box
  center: [-1.708, -0.105]
  size: [0.3, 0.3]
  yaw: 6.442
- id: table4
  type: cylinder
  center: [0.1, 0.0]
  radius: 0.35
- id: chair40
  type: box
  center: [-0.14, -0.55]
  size: [0.3, 0.3]
  yaw: 4.3
- id: chair41
  type: box
  center: [0.34, 0.55]
  size: [0.3, 0.3]
  yaw: 7.442
- id: table5
  type: cylinder
  center: [2.3, -0.3]
  radius: 0.35
- id: chair50
  type: box
  center: [2.633, -0.799]
  size: [0.3, 0.3]
  yaw: 5.3
- id: chair51
  type: box
  center: [1.967, 0.199]
  size: [0.3, 0.3]
  yaw: 8.442
- id: table6
  type: cylinder
  center: [-1.2, -2.2]
  radius: 0.35
- id: chair60
  type: box
  center: [-0.6, -2.19]
  size: [0.3, 0.3]
  yaw: 6.3
- id: chair61
  type: box
  center: [-1.8, -2.21]
  size: [0.3, 0.3]
  yaw: 9.442
- id: table7
  type: cylinder
  center: [1.3, -2.1]
  radius: 0.35
- id: chair70
  type: box
  center: [1.616, -1.59]
  size: [0.3, 0.3]
  yaw: 7.3
- id: chair71
  type: box
  center: [0.984, -2.61]
  size: [0.3, 0.3]
  yaw: 10.442
moving_obstacles:
- id: waiter1
  shape: {type: cylinder, radius: 0.18}
  motion:
    type: keyframes
    loop: restart
    points:
    - [0.0, -1.0, 2.7]
    - [4.0, -1.1, 1.1]
    - [7.0, -1.1, 1.1]
    - [10.0, 1.2, 1.1]
    - [13.0, 1.2, 1.1]
    - [16.0, -0.9, 1.2]
    - [19.0, -1.0, 2.7]
    - [21.0, -1.0, 2.7]
- id: waiter2
  shape: {type: cylinder, radius: 0.18}
  motion:
    type: keyframes
    loop: reverse
    points:
    - [0.0, -3.3, 2.5]
    - [5.0, -3.2, -1.2]
    - [8.0, -3.2, -1.2]
    - [12.0, 0.1, -1.1]
    - [15.0, 0.1, -1.1]
    - [19.0, 3.2, -1.2]
- id: guest
  shape: {type: cylinder, radius: 0.2}
  motion:
    type: waypoints
    points:
    - [3.4, -3.4]
    - [3.4, 3.3]
    - [-0.6, 3.4]
    speed: 0.3
    loop: false
random_obstacles:
- id: bag
  shape:
    type: box
    size: [0.3, 0.3]
  count: [0, 2]
  regions:
  - type: rect
    x: [-3.5, 3.5]
    y: [-3.5, 2.7]
  clearance: 0.45
  appear: {mode: episode_start}
spawn:
  robot:
    regions:
    - type: rect
      x: [-3.7, 3.7]
      y: [-3.7, 2.7]
    clearance: 0.35
  goal:
    regions:
    - type: rect
      x: [-3.7, 3.7]
      y: [-3.7, 3.7]
    clearance: 0.35
    min_start_distance: 3.5
