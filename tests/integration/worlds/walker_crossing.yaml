# An empty 4 x 4 m room crossed by a walker: it starts at (1.8, 0) and walks west along
# y = 0 at 0.3 m/s, across the straight route from (0, -1.5) to (0, 1.5).
format: hybridnav-world/1
name: walker_crossing
arena: {size: [4.0, 4.0], wall_thickness: 0.15, wall_height: 0.5}
walls: []
static_obstacles: []
moving_obstacles:
  - id: walker
    shape: {type: cylinder, radius: 0.17, height: 0.5}
    motion: {type: waypoints, points: [[1.8, 0.0], [-1.8, 0.0]], speed: 0.3}
random_obstacles: []
spawn:
  robot: {regions: [{type: rect, x: [-0.1, 0.1], y: [-1.6, -1.4]}], clearance: 0.3}
  goal: {regions: [{type: rect, x: [-0.1, 0.1], y: [1.4, 1.6]}], clearance: 0.3, min_start_distance: 2.5}
