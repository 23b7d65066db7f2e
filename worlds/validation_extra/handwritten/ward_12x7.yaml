# A validation world (issue 26), written in session 27 for choosing changes that meet walkers
# who cross a corridor: never trained on, never in the held-out suite (written from how a
# hospital ward is laid out, not from the held-out ward). A 12 x 7 m ward: a corridor 1.8 m
# wide runs east-west through the middle, four patient rooms to the south and three to the
# north, each with a bed and a 1.0 m doorway on the corridor. Two nurses walk from a room
# on one side across the corridor into a room on the other and back, waiting at the bed; a
# patient walks the corridor slowly with a drip stand; a linen cart (a box) is pushed along
# the corridor and stops at doors; two visitors walk together from the west end into a north
# room. A bag may be dropped in the corridor. The robot starts in a south room, its goal is in
# a north one (or the other way: the spawn regions are the rooms of both sides).
format: hybridnav-world/1
name: ward_12x7
arena: {size: [12.0, 7.0], wall_thickness: 0.15, wall_height: 0.5}
max_episode_time: 90.0
walls:
  - {from: [-6.0, -0.9], to: [-5.0, -0.9], thickness: 0.15, height: 0.5}   # corridor, south side
  - {from: [-4.0, -0.9], to: [-2.0, -0.9], thickness: 0.15, height: 0.5}
  - {from: [-1.0, -0.9], to: [1.0, -0.9], thickness: 0.15, height: 0.5}
  - {from: [2.0, -0.9], to: [4.0, -0.9], thickness: 0.15, height: 0.5}
  - {from: [5.0, -0.9], to: [6.0, -0.9], thickness: 0.15, height: 0.5}
  - {from: [-6.0, 0.9], to: [-4.5, 0.9], thickness: 0.15, height: 0.5}     # corridor, north side
  - {from: [-3.5, 0.9], to: [-0.5, 0.9], thickness: 0.15, height: 0.5}
  - {from: [0.5, 0.9], to: [3.5, 0.9], thickness: 0.15, height: 0.5}
  - {from: [4.5, 0.9], to: [6.0, 0.9], thickness: 0.15, height: 0.5}
  - {from: [-3.0, -3.5], to: [-3.0, -0.9], thickness: 0.15, height: 0.5}   # between south rooms
  - {from: [0.0, -3.5], to: [0.0, -0.9], thickness: 0.15, height: 0.5}
  - {from: [3.0, -3.5], to: [3.0, -0.9], thickness: 0.15, height: 0.5}
  - {from: [-2.0, 0.9], to: [-2.0, 3.5], thickness: 0.15, height: 0.5}     # between north rooms
  - {from: [2.0, 0.9], to: [2.0, 3.5], thickness: 0.15, height: 0.5}
static_obstacles:  # beds against the outer walls, a locker, a chair
  - {id: bed_s1, type: box, center: [-5.3, -2.6], size: [0.9, 1.7], yaw: 0.0, height: 0.5}
  - {id: bed_s2, type: box, center: [-0.7, -2.6], size: [0.9, 1.7], yaw: 0.0, height: 0.5}
  - {id: bed_s3, type: box, center: [2.3, -2.6], size: [0.9, 1.7], yaw: 0.0, height: 0.5}
  - {id: bed_s4, type: box, center: [5.3, -2.6], size: [0.9, 1.7], yaw: 0.0, height: 0.5}
  - {id: bed_n1, type: box, center: [-5.3, 2.6], size: [0.9, 1.7], yaw: 0.0, height: 0.5}
  - {id: bed_n2, type: box, center: [1.3, 2.6], size: [0.9, 1.7], yaw: 0.0, height: 0.5}
  - {id: bed_n3, type: box, center: [5.3, 2.6], size: [0.9, 1.7], yaw: 0.0, height: 0.5}
  - {id: locker_s2, type: box, center: [-2.6, -3.1], size: [0.5, 0.5], yaw: 0.0, height: 0.5}
  - {id: chair_n2, type: cylinder, center: [-1.2, 2.9], radius: 0.25, height: 0.5}
moving_obstacles:
  - id: nurse_west  # south room 2 -> north room 2 (diagonally across the corridor)
    shape: {type: cylinder, radius: 0.18, height: 0.5}
    motion:
      type: keyframes
      points: [[0, -1.5, -2.2], [5, -1.5, -2.2], [9, -1.5, -0.6], [13, 0.0, 0.6], [17, 0.0, 2.0], [25, 0.0, 2.0]]
  - id: nurse_east  # north room 3 -> south room 4
    shape: {type: cylinder, radius: 0.18, height: 0.5}
    motion:
      type: keyframes
      points: [[0, 4.0, 2.2], [9, 4.0, 2.2], [13, 4.0, 0.6], [16, 4.5, -0.6], [20, 4.5, -2.0], [27, 4.5, -2.0]]
  - id: patient  # a slow walk along the corridor with a drip stand, resting at each end
    shape: {type: cylinder, radius: 0.22, height: 0.5}
    motion: {type: keyframes, points: [[0, -5.2, -0.35], [5, -5.2, -0.35], [45, 5.2, -0.35], [50, 5.2, -0.35]]}
  - id: linen_cart  # pushed along the corridor's north half, stopping at two doors
    shape: {type: box, size: [0.7, 0.45], height: 0.5}
    motion:
      type: keyframes
      points: [[0, 5.3, 0.4], [3, 5.3, 0.4], [6, 4.0, 0.4], [12, 4.0, 0.4], [22, 0.0, 0.4], [28, 0.0, 0.4], [38, -4.0, 0.4], [44, -4.0, 0.4], [47, -5.3, 0.4]]
  - id: visitor_a  # two visitors side by side: the west end -> north room 1
    shape: {type: cylinder, radius: 0.18, height: 0.5}
    motion:
      type: keyframes
      points: [[0, -5.6, -0.1], [8, -5.6, -0.1], [13, -4.2, -0.1], [17, -4.2, 2.0], [30, -4.2, 2.0]]
  - id: visitor_b
    shape: {type: cylinder, radius: 0.18, height: 0.5}
    motion:
      type: keyframes
      points: [[0, -5.6, 0.35], [8, -5.6, 0.35], [13, -3.8, 0.35], [17, -3.8, 2.4], [30, -3.8, 2.4]]
random_obstacles:
  - id: dropped_bag
    shape: {type: box, size: [0.3, 0.3], height: 0.5}
    count: [0, 1]
    regions: [{type: rect, x: [-4.5, 4.5], y: [-0.2, 0.2]}]
    clearance: 0.5
    appear: {mode: during_episode, window: [3.0, 20.0]}
spawn:
  robot:
    regions:
      - {type: rect, x: [-5.7, -3.3], y: [-3.2, -1.3]}
      - {type: rect, x: [-2.7, -0.3], y: [-3.2, -1.3]}
      - {type: rect, x: [0.3, 2.7], y: [-3.2, -1.3]}
      - {type: rect, x: [3.3, 5.7], y: [-3.2, -1.3]}
    clearance: 0.3
  goal:
    regions:
      - {type: rect, x: [-5.7, -2.3], y: [1.3, 3.2]}
      - {type: rect, x: [-1.7, 1.7], y: [1.3, 3.2]}
      - {type: rect, x: [2.3, 5.7], y: [1.3, 3.2]}
    clearance: 0.3
    min_start_distance: 4.0
