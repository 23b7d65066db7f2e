# A validation world (issue 26), written in session 25 for choosing changes that meet walkers
# at doorways: never trained on, never in the held-out suite. A 12 x 8 m school floor: a
# corridor 1.6 m wide runs east-west through the middle, three classrooms to the south and
# two to the north, each with a 0.9 m doorway on the corridor. A walker paces the corridor
# and stops at each end; two walk from a south classroom across the corridor into a north
# one and back, waiting in each room, so they step out of a doorway at the robot's side; a
# fourth circles a table in the north-east room. A bag is dropped in the corridor during the
# episode. The robot starts in a south classroom, its goal is in a north one.
format: hybridnav-world/1
name: school_12x8
arena: {size: [12.0, 8.0], wall_thickness: 0.15, wall_height: 0.5}
walls:
  - {from: [-6.0, -0.8], to: [-4.0, -0.8], thickness: 0.15, height: 0.5}   # corridor, south side
  - {from: [-3.1, -0.8], to: [-0.45, -0.8], thickness: 0.15, height: 0.5}
  - {from: [0.45, -0.8], to: [3.1, -0.8], thickness: 0.15, height: 0.5}
  - {from: [4.0, -0.8], to: [6.0, -0.8], thickness: 0.15, height: 0.5}
  - {from: [-6.0, 0.8], to: [-2.3, 0.8], thickness: 0.15, height: 0.5}     # corridor, north side
  - {from: [-1.4, 0.8], to: [1.4, 0.8], thickness: 0.15, height: 0.5}
  - {from: [2.3, 0.8], to: [6.0, 0.8], thickness: 0.15, height: 0.5}
  - {from: [-1.8, -4.0], to: [-1.8, -0.8], thickness: 0.15, height: 0.5}   # between south rooms
  - {from: [1.8, -4.0], to: [1.8, -0.8], thickness: 0.15, height: 0.5}
  - {from: [0.0, 0.8], to: [0.0, 4.0], thickness: 0.15, height: 0.5}       # between north rooms
static_obstacles:
  - {id: desk_sw, type: box, center: [-5.0, -2.8], size: [1.0, 0.6], yaw: 0.0, height: 0.5}
  - {id: table_s, type: cylinder, center: [0.9, -2.9], radius: 0.3, height: 0.5}
  - {id: shelf_se, type: box, center: [5.5, -2.2], size: [0.4, 1.4], yaw: 0.0, height: 0.5}
  - {id: desk_nw_1, type: box, center: [-4.4, 2.7], size: [1.2, 0.6], yaw: 0.0, height: 0.5}
  - {id: desk_nw_2, type: box, center: [-1.0, 3.1], size: [0.6, 0.6], yaw: 0.3, height: 0.5}
  - {id: table_ne, type: cylinder, center: [3.6, 2.6], radius: 0.3, height: 0.5}
moving_obstacles:
  - id: corridor_pacer
    shape: {type: cylinder, radius: 0.18, height: 0.5}
    motion: {type: keyframes, points: [[0, -5.3, 0.1], [4, -5.3, 0.1], [32, 5.3, 0.1], [36, 5.3, 0.1]]}
  - id: crosser_west  # south-west room -> north-west room
    shape: {type: cylinder, radius: 0.17, height: 0.5}
    motion:
      type: keyframes
      points: [[0, -3.55, -2.4], [6, -3.55, -2.4], [12, -3.55, -0.3], [17, -1.85, 0.3], [23, -1.85, 2.3], [30, -1.85, 2.3]]
  - id: crosser_east  # south-middle room -> north-east room
    shape: {type: cylinder, radius: 0.17, height: 0.5}
    motion:
      type: keyframes
      points: [[0, 1.85, 2.2], [3, 1.85, 2.2], [10, 1.85, 0.3], [14, 0.0, -0.3], [20, 0.0, -2.2], [27, 0.0, -2.2]]
  - id: table_circler
    shape: {type: cylinder, radius: 0.17, height: 0.5}
    motion: {type: orbit, center: [3.6, 2.6], radius: 0.85, angular_velocity: 0.25, phase: 1.0}
random_obstacles:
  - id: dropped_bag
    shape: {type: box, size: [0.3, 0.3], height: 0.5}
    count: [1, 1]
    regions: [{type: rect, x: [-4.5, 4.5], y: [-0.2, 0.2]}]
    clearance: 0.5
    appear: {mode: during_episode, window: [3.0, 20.0]}
spawn:
  robot:
    regions:
      - {type: rect, x: [-5.6, -2.2], y: [-3.6, -1.3]}
      - {type: rect, x: [-1.4, 1.4], y: [-3.6, -1.3]}
      - {type: rect, x: [2.2, 5.6], y: [-3.6, -1.3]}
    clearance: 0.3
  goal:
    regions:
      - {type: rect, x: [-5.6, -0.4], y: [1.3, 3.6]}
      - {type: rect, x: [0.4, 5.6], y: [1.3, 3.6]}
    clearance: 0.3
    min_start_distance: 4.0
