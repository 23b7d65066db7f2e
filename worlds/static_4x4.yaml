# The paper's static training world (Fig. 3): 4 x 4 m, fixed obstacles only.
# The fixed obstacles sit off the ring of radius 1.2 m so that the dynamic world,
# which has the same ones, can run its rotating cylinders on that ring.
format: hybridnav-world/1
name: static_4x4
arena: {size: [4.0, 4.0], wall_thickness: 0.15, wall_height: 0.5}
walls: []
static_obstacles:
  - {id: c1, type: cylinder, center: [0.0, 0.0], radius: 0.2, height: 0.5}
  - {id: c2, type: cylinder, center: [-1.35, 1.3], radius: 0.15, height: 0.5}
  - {id: c3, type: cylinder, center: [1.35, -1.3], radius: 0.15, height: 0.5}
  - {id: b1, type: box, center: [1.3, 1.3], size: [0.4, 0.4], yaw: 0.0, height: 0.5}
  - {id: b2, type: box, center: [-1.3, -1.3], size: [0.4, 0.4], yaw: 0.785, height: 0.5}
moving_obstacles: []
random_obstacles: []
spawn:
  robot: {regions: [{type: rect, x: [-1.7, 1.7], y: [-1.7, 1.7]}], clearance: 0.3}
  goal: {regions: [{type: rect, x: [-1.7, 1.7], y: [-1.7, 1.7]}], clearance: 0.3, min_start_distance: 1.5}
