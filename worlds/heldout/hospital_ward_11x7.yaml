# Held out (issue 26): a hospital ward, written before anything ran on it. A corridor with
# four rooms each side (0.95 m doors), beds and lockers, a nurse who walks the corridor and
# stops at two doors, a cart going up and down it, a wheelchair left in it now and then.
format: hybridnav-world/1
name: hospital_ward_11x7
arena:
  size: [11.0, 7.0]
  wall_thickness: 0.15
  wall_height: 0.5
walls:
- from: [-5.5, -0.8]
  to: [-4.6, -0.8]
  thickness: 0.15
- from: [-3.65, -0.8]
  to: [-1.85, -0.8]
  thickness: 0.15
- from: [-0.9, -0.8]
  to: [0.9, -0.8]
  thickness: 0.15
- from: [1.85, -0.8]
  to: [3.65, -0.8]
  thickness: 0.15
- from: [4.6, -0.8]
  to: [5.5, -0.8]
  thickness: 0.15
- from: [-5.5, 0.8]
  to: [-4.6, 0.8]
  thickness: 0.15
- from: [-3.65, 0.8]
  to: [-1.85, 0.8]
  thickness: 0.15
- from: [-0.9, 0.8]
  to: [0.9, 0.8]
  thickness: 0.15
- from: [1.85, 0.8]
  to: [3.65, 0.8]
  thickness: 0.15
- from: [4.6, 0.8]
  to: [5.5, 0.8]
  thickness: 0.15
- from: [-2.75, 0.8]
  to: [-2.75, 3.5]
  thickness: 0.15
- from: [-2.75, -0.8]
  to: [-2.75, -3.5]
  thickness: 0.15
- from: [0.0, 0.8]
  to: [0.0, 3.5]
  thickness: 0.15
- from: [0.0, -0.8]
  to: [0.0, -3.5]
  thickness: 0.15
- from: [2.75, 0.8]
  to: [2.75, 3.5]
  thickness: 0.15
- from: [2.75, -0.8]
  to: [2.75, -3.5]
  thickness: 0.15
static_obstacles:
- id: bed0n
  type: box
  center: [-3.375, 2.45]
  size: [0.9, 1.9]
- id: locker0n
  type: box
  center: [-5.1, 3.2]
  size: [0.45, 0.45]
- id: bed0s
  type: box
  center: [-4.875, -2.45]
  size: [0.9, 1.9]
- id: locker0s
  type: box
  center: [-3.15, -3.2]
  size: [0.45, 0.45]
- id: bed1n
  type: box
  center: [-2.125, 2.45]
  size: [0.9, 1.9]
- id: locker1n
  type: box
  center: [-0.4, 3.2]
  size: [0.45, 0.45]
- id: bed1s
  type: box
  center: [-0.625, -2.45]
  size: [0.9, 1.9]
- id: locker1s
  type: box
  center: [-2.35, -3.2]
  size: [0.45, 0.45]
- id: bed2n
  type: box
  center: [2.125, 2.45]
  size: [0.9, 1.9]
- id: locker2n
  type: box
  center: [0.4, 3.2]
  size: [0.45, 0.45]
- id: bed2s
  type: box
  center: [0.625, -2.45]
  size: [0.9, 1.9]
- id: locker2s
  type: box
  center: [2.35, -3.2]
  size: [0.45, 0.45]
- id: bed3n
  type: box
  center: [3.375, 2.45]
  size: [0.9, 1.9]
- id: locker3n
  type: box
  center: [5.1, 3.2]
  size: [0.45, 0.45]
- id: bed3s
  type: box
  center: [4.875, -2.45]
  size: [0.9, 1.9]
- id: locker3s
  type: box
  center: [3.15, -3.2]
  size: [0.45, 0.45]
moving_obstacles:
- id: nurse
  shape: {type: cylinder, radius: 0.18}
  motion:
    type: keyframes
    loop: reverse
    points:
    - [0.0, -4.6, 0.3]
    - [8.0, -1.4, 0.3]
    - [11.0, -1.4, 0.3]
    - [16.0, 1.4, 0.3]
    - [20.0, 1.4, 0.3]
    - [28.0, 4.6, 0.3]
- id: cart
  shape:
    type: box
    size: [0.5, 0.35]
  motion:
    type: waypoints
    points:
    - [4.8, -0.35]
    - [-4.8, -0.35]
    speed: 0.25
    loop: false
random_obstacles:
- id: wheelchair
  shape:
    type: box
    size: [0.45, 0.45]
  count: [0, 1]
  regions:
  - type: rect
    x: [-4.5, 4.5]
    y: [0.4, 0.45]
  clearance: 0.1
  appear:
    mode: during_episode
    window: [5.0, 25.0]
spawn:
  robot:
    regions:
    - type: rect
      x: [-5.2, 5.2]
      y: [-3.2, 3.2]
    clearance: 0.35
  goal:
    regions:
    - type: rect
      x: [-5.2, 5.2]
      y: [-3.2, 3.2]
    clearance: 0.35
    min_start_distance: 4.0
max_episode_time: 90.0
