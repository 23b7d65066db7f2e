# The paper's dynamic world (Fig. 4): 8 x 8 m with the static world's fixed
# obstacles at the centre, four cylinders rotating on a ring of radius 1.2 m,
# blue boxes that appear during the episode in the central corridor, and interior
# walls that make dead ends:
#  - w1 (x = -2.2, from the top wall down to y = -1.2) and its arm a1 close a room
#    in the top-left whose only way out is a 1 m gap at its bottom-left corner;
#  - w2 and a2 mirror it in the bottom-right;
#  - together w1 and w2 stand between the start and goal bands (x = -3.6..-2.6
#    and x = 2.6..3.6), so a robot heading straight for the goal runs into a wall
#    or a room corner and a global route matters.
format: hybridnav-world/1
name: dynamic_8x8
arena: {size: [8.0, 8.0], wall_thickness: 0.15, wall_height: 0.5}
walls:
  - {from: [-2.2, 4.0], to: [-2.2, -1.2], thickness: 0.15, height: 0.5}   # w1
  - {from: [-2.2, -1.2], to: [-3.0, -1.2], thickness: 0.15, height: 0.5}  # a1
  - {from: [2.2, -4.0], to: [2.2, 1.2], thickness: 0.15, height: 0.5}     # w2
  - {from: [2.2, 1.2], to: [3.0, 1.2], thickness: 0.15, height: 0.5}      # a2
static_obstacles:
  - {id: c1, type: cylinder, center: [0.0, 0.0], radius: 0.2, height: 0.5}
  - {id: c2, type: cylinder, center: [-1.35, 1.3], radius: 0.15, height: 0.5}
  - {id: c3, type: cylinder, center: [1.35, -1.3], radius: 0.15, height: 0.5}
  - {id: b1, type: box, center: [1.3, 1.3], size: [0.4, 0.4], yaw: 0.0, height: 0.5}
  - {id: b2, type: box, center: [-1.3, -1.3], size: [0.4, 0.4], yaw: 0.785, height: 0.5}
moving_obstacles:
  - id: r1
    shape: {type: cylinder, radius: 0.15, height: 0.5}
    motion: {type: orbit, center: [0.0, 0.0], radius: 1.2, angular_velocity: 0.25, phase: 0.0}
  - id: r2
    shape: {type: cylinder, radius: 0.15, height: 0.5}
    motion: {type: orbit, center: [0.0, 0.0], radius: 1.2, angular_velocity: 0.25, phase: 1.5708}
  - id: r3
    shape: {type: cylinder, radius: 0.15, height: 0.5}
    motion: {type: orbit, center: [0.0, 0.0], radius: 1.2, angular_velocity: 0.25, phase: 3.1416}
  - id: r4
    shape: {type: cylinder, radius: 0.15, height: 0.5}
    motion: {type: orbit, center: [0.0, 0.0], radius: 1.2, angular_velocity: 0.25, phase: 4.7124}
random_obstacles:
  - id: blue_box
    shape: {type: box, size: [0.3, 0.3], height: 0.5}
    count: [1, 3]
    regions: [{type: rect, x: [-1.9, 1.9], y: [-3.6, 3.6]}]
    clearance: 0.5
    appear: {mode: during_episode, window: [3.0, 20.0]}
spawn:
  robot:
    regions:
      - {type: rect, x: [-3.6, -2.6], y: [-3.6, 3.6]}
      - {type: rect, x: [2.6, 3.6], y: [-3.6, 3.6]}
    clearance: 0.3
  goal:
    regions:
      - {type: rect, x: [-3.6, -2.6], y: [-3.6, 3.6]}
      - {type: rect, x: [2.6, 3.6], y: [-3.6, 3.6]}
    clearance: 0.3
    min_start_distance: 5.0
