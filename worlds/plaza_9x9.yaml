# A second held-out world (issue 12), written in session 7 before anything was measured on
# it, when warehouse_10x10 had been looked at to design a collision-monitor lever: never
# used for training or for tuning anything. A 9 x 9 m public square, crossed south to north:
# a fountain at the centre with a walker circling it clockwise (dynamic_8x8's ring turns
# the other way), four planters, a low wall across the north third with two doorways,
# walkers on rectangular loops that cross the routes, and bags dropped during the episode.
format: hybridnav-world/1
name: plaza_9x9
arena: {size: [9.0, 9.0], wall_thickness: 0.15, wall_height: 0.5}
walls:
  - {from: [-4.5, 2.0], to: [-2.3, 2.0], thickness: 0.15, height: 0.5}   # north wall, west
  - {from: [-1.1, 2.0], to: [1.1, 2.0], thickness: 0.15, height: 0.5}    # ... middle
  - {from: [2.3, 2.0], to: [4.5, 2.0], thickness: 0.15, height: 0.5}     # ... east
static_obstacles:
  - {id: fountain, type: cylinder, center: [0.0, -0.5], radius: 0.45, height: 0.5}
  - {id: planter_sw, type: box, center: [-2.6, -2.4], size: [0.8, 0.5], yaw: 0.0, height: 0.5}
  - {id: planter_se, type: box, center: [2.6, -2.4], size: [0.8, 0.5], yaw: 0.0, height: 0.5}
  - {id: planter_w, type: box, center: [-3.0, 0.3], size: [0.5, 0.9], yaw: 0.4, height: 0.5}
  - {id: planter_e, type: box, center: [3.0, 0.3], size: [0.5, 0.9], yaw: -0.4, height: 0.5}
  - {id: lamp_n, type: cylinder, center: [-1.7, 3.3], radius: 0.1, height: 0.5}
  - {id: lamp_s, type: cylinder, center: [1.6, -3.5], radius: 0.1, height: 0.5}
moving_obstacles:
  - id: circler
    shape: {type: cylinder, radius: 0.17, height: 0.5}
    motion: {type: orbit, center: [0.0, -0.5], radius: 1.05, angular_velocity: -0.22, phase: 1.0}
  - id: walker_east_west
    shape: {type: cylinder, radius: 0.17, height: 0.5}
    motion: {type: waypoints, points: [[-3.6, -1.4], [3.6, -1.4], [3.6, -3.2], [-3.6, -3.2]],
             speed: 0.25, loop: true}
  - id: walker_doorways
    shape: {type: cylinder, radius: 0.17, height: 0.5}
    motion: {type: waypoints, points: [[-1.7, 1.2], [1.7, 1.2], [1.7, 3.4], [-1.7, 3.4]],
             speed: 0.2, loop: true}
random_obstacles:
  - id: dropped_bag
    shape: {type: box, size: [0.3, 0.3], height: 0.5}
    count: [1, 2]
    regions: [{type: rect, x: [-2.0, 2.0], y: [-3.0, 3.0]}]
    clearance: 0.5
    appear: {mode: during_episode, window: [3.0, 20.0]}
spawn:
  robot:
    regions: [{type: rect, x: [-3.8, 3.8], y: [-4.1, -3.7]}]
    clearance: 0.3
  goal:
    regions: [{type: rect, x: [-3.8, 3.8], y: [2.8, 4.0]}]
    clearance: 0.3
    min_start_distance: 6.0
