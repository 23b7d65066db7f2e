# Held out (issue 12) until 2026-12-16: never trained on, but two collision-monitor levers were
# designed from its failures then, so worlds/plaza_9x9.yaml is the held-out world since. A 10 x 10 m
# warehouse floor: six shelf blocks in two rows, aisles 1.4 m wide between them and a cross
# aisle down the middle; two carts (cylinders) patrolling the cross aisle and one aisle;
# boxes dropped in the middle aisles during the episode. The robot starts on the west
# side and its goal is on the east side, so every route runs through the aisles.
format: hybridnav-world/1
name: warehouse_10x10
arena: {size: [10.0, 10.0], wall_thickness: 0.15, wall_height: 0.5}
walls:
  - {from: [-5.0, 3.6], to: [-3.8, 3.6], thickness: 0.15, height: 0.5}   # an office corner
  - {from: [3.8, -3.6], to: [5.0, -3.6], thickness: 0.15, height: 0.5}   # a loading bay
static_obstacles:
  - {id: s1, type: box, center: [-2.0, 2.4], size: [0.6, 3.4], yaw: 0.0, height: 0.5}
  - {id: s2, type: box, center: [0.0, 2.4], size: [0.6, 3.4], yaw: 0.0, height: 0.5}
  - {id: s3, type: box, center: [2.0, 2.4], size: [0.6, 3.4], yaw: 0.0, height: 0.5}
  - {id: s4, type: box, center: [-2.0, -2.4], size: [0.6, 3.4], yaw: 0.0, height: 0.5}
  - {id: s5, type: box, center: [0.0, -2.4], size: [0.6, 3.4], yaw: 0.0, height: 0.5}
  - {id: s6, type: box, center: [2.0, -2.4], size: [0.6, 3.4], yaw: 0.0, height: 0.5}
  - {id: p1, type: cylinder, center: [-3.3, 0.0], radius: 0.12, height: 0.5}  # pillars
  - {id: p2, type: cylinder, center: [3.3, 0.0], radius: 0.12, height: 0.5}
moving_obstacles:
  - id: cart1
    shape: {type: cylinder, radius: 0.2, height: 0.5}
    motion: {type: waypoints, points: [[-2.8, 0.0], [2.8, 0.0]], speed: 0.3}
  - id: cart2
    shape: {type: cylinder, radius: 0.2, height: 0.5}
    motion: {type: waypoints, points: [[1.0, -4.3], [1.0, 4.3]], speed: 0.25}
random_obstacles:
  - id: dropped_box
    shape: {type: box, size: [0.3, 0.3], height: 0.5}
    count: [1, 2]
    regions:
      - {type: rect, x: [-1.3, -0.7], y: [-4.2, 4.2]}
      - {type: rect, x: [0.7, 1.3], y: [-4.2, 4.2]}
    clearance: 0.4
    appear: {mode: during_episode, window: [3.0, 20.0]}
spawn:
  robot:
    regions: [{type: rect, x: [-4.6, -3.4], y: [-4.6, 3.2]}]
    clearance: 0.3
  goal:
    regions: [{type: rect, x: [3.4, 4.6], y: [-3.2, 4.6]}]
    clearance: 0.3
    min_start_distance: 6.0
