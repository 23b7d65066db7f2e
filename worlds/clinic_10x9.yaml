# The fourth held-out world (issue 12), written in session 9 (2026-12-16) before anything ran
# on it, when office_10x8 had been looked into: never to be used for training, for tuning or
# for choosing a policy. A 10 x 9 m clinic floor crossed from the waiting room (south, with
# rows of chairs) through a 1.6 m opening and a 1.8 m corridor into one of three rooms
# (north). A cart runs up and down the corridor, a nurse walks a loop from the waiting room
# through the opening and along the corridor, a visitor circles a table in the east room,
# and a trolley is left in the corridor during the episode.
format: hybridnav-world/1
name: clinic_10x9
arena: {size: [10.0, 9.0], wall_thickness: 0.15, wall_height: 0.5}
walls:
  - {from: [-5.0, -1.0], to: [-0.8, -1.0], thickness: 0.15, height: 0.5}  # waiting room | corridor
  - {from: [0.8, -1.0], to: [5.0, -1.0], thickness: 0.15, height: 0.5}
  - {from: [-5.0, 0.8], to: [-4.0, 0.8], thickness: 0.15, height: 0.5}   # corridor | rooms
  - {from: [-3.0, 0.8], to: [-0.5, 0.8], thickness: 0.15, height: 0.5}
  - {from: [0.5, 0.8], to: [3.0, 0.8], thickness: 0.15, height: 0.5}
  - {from: [4.0, 0.8], to: [5.0, 0.8], thickness: 0.15, height: 0.5}
  - {from: [-1.7, 0.8], to: [-1.7, 4.5], thickness: 0.15, height: 0.5}   # between the rooms
  - {from: [1.7, 0.8], to: [1.7, 4.5], thickness: 0.15, height: 0.5}
static_obstacles:
  - {id: chairs_w, type: box, center: [-3.0, -3.0], size: [1.6, 0.45], yaw: 0.0, height: 0.5}
  - {id: chairs_c, type: box, center: [0.0, -3.3], size: [1.6, 0.45], yaw: 0.0, height: 0.5}
  - {id: chairs_e, type: box, center: [3.2, -2.6], size: [0.45, 1.4], yaw: 0.0, height: 0.5}
  - {id: bed_w, type: box, center: [-3.5, 3.4], size: [1.0, 1.6], yaw: 0.0, height: 0.5}
  - {id: desk_c, type: box, center: [0.6, 3.6], size: [1.0, 0.6], yaw: 0.0, height: 0.5}
  - {id: table_e, type: cylinder, center: [3.4, 2.8], radius: 0.3, height: 0.5}
moving_obstacles:
  - id: cart
    shape: {type: cylinder, radius: 0.2, height: 0.5}
    motion: {type: waypoints, points: [[-4.3, -0.3], [4.3, -0.3]], speed: 0.25}
  - id: nurse
    shape: {type: cylinder, radius: 0.17, height: 0.5}
    motion: {type: waypoints, points: [[-2.5, -2.0], [0.0, -2.0], [0.0, 0.25], [2.5, 0.25]],
             speed: 0.3, loop: true}
  - id: visitor
    shape: {type: cylinder, radius: 0.17, height: 0.5}
    motion: {type: orbit, center: [3.4, 2.8], radius: 0.8, angular_velocity: 0.3, phase: 0.5}
random_obstacles:
  - id: trolley
    shape: {type: box, size: [0.3, 0.3], height: 0.5}
    count: [1, 1]
    regions: [{type: rect, x: [-3.5, 3.5], y: [-0.5, 0.2]}]
    clearance: 0.5
    appear: {mode: during_episode, window: [3.0, 20.0]}
spawn:
  robot:
    regions: [{type: rect, x: [-4.5, 4.5], y: [-4.2, -1.6]}]
    clearance: 0.3
  goal:
    regions:
      - {type: rect, x: [-4.6, -2.1], y: [1.3, 4.1]}
      - {type: rect, x: [-1.3, 1.3], y: [1.3, 4.1]}
      - {type: rect, x: [2.1, 4.6], y: [1.3, 4.1]}
    clearance: 0.3
    min_start_distance: 4.0
