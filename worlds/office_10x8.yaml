# The third held-out world (issue 12), written in session 9 (2026-12-16) before anything was
# measured on it: never to be used for training, for tuning or for choosing a policy. Only
# the shipped default is evaluated here, once per claim. A 10 x 8 m office floor crossed from
# the south rooms to the north open-plan office: a corridor 1.4 m wide runs east-west across
# the middle, with two doorways on each side; a walker paces the whole corridor, another
# walks the south rooms' hall, and a third circles a column among the north desks; a box
# (a dropped parcel) appears in the open office during the episode.
format: hybridnav-world/1
name: office_10x8
arena: {size: [10.0, 8.0], wall_thickness: 0.15, wall_height: 0.5}
walls:
  - {from: [-5.0, -0.7], to: [-3.2, -0.7], thickness: 0.15, height: 0.5}  # corridor, south side
  - {from: [-2.0, -0.7], to: [1.5, -0.7], thickness: 0.15, height: 0.5}
  - {from: [2.7, -0.7], to: [5.0, -0.7], thickness: 0.15, height: 0.5}
  - {from: [-5.0, 0.7], to: [-1.0, 0.7], thickness: 0.15, height: 0.5}    # corridor, north side
  - {from: [0.2, 0.7], to: [3.0, 0.7], thickness: 0.15, height: 0.5}
  - {from: [4.2, 0.7], to: [5.0, 0.7], thickness: 0.15, height: 0.5}
  - {from: [0.0, -4.0], to: [0.0, -2.1], thickness: 0.15, height: 0.5}    # between south rooms
static_obstacles:
  - {id: column, type: cylinder, center: [-2.6, 2.4], radius: 0.2, height: 0.5}
  - {id: desk_1, type: box, center: [1.4, 2.7], size: [1.2, 0.6], yaw: 0.0, height: 0.5}
  - {id: desk_2, type: box, center: [3.6, 2.1], size: [0.6, 1.2], yaw: 0.0, height: 0.5}
  - {id: cabinet_sw, type: box, center: [-3.6, -3.5], size: [0.9, 0.4], yaw: 0.0, height: 0.5}
  - {id: cabinet_se, type: box, center: [2.4, -3.0], size: [0.5, 0.5], yaw: 0.6, height: 0.5}
moving_obstacles:
  - id: corridor_walker
    shape: {type: cylinder, radius: 0.17, height: 0.5}
    motion: {type: waypoints, points: [[-4.4, 0.0], [4.4, 0.0]], speed: 0.3}
  - id: hall_walker
    shape: {type: cylinder, radius: 0.17, height: 0.5}
    motion: {type: waypoints, points: [[-4.2, -1.4], [4.2, -1.4]], speed: 0.2}
  - id: column_circler
    shape: {type: cylinder, radius: 0.17, height: 0.5}
    motion: {type: orbit, center: [-2.6, 2.4], radius: 0.9, angular_velocity: 0.25, phase: 2.0}
random_obstacles:
  - id: parcel
    shape: {type: box, size: [0.3, 0.3], height: 0.5}
    count: [1, 1]
    regions: [{type: rect, x: [-1.2, 2.5], y: [1.4, 3.4]}]
    clearance: 0.5
    appear: {mode: during_episode, window: [3.0, 20.0]}
spawn:
  robot:
    regions: [{type: rect, x: [-4.5, 4.5], y: [-3.6, -2.0]}]
    clearance: 0.3
  goal:
    regions: [{type: rect, x: [-4.5, 4.5], y: [1.4, 3.6]}]
    clearance: 0.3
    min_start_distance: 5.0
