# An empty 4 x 4 m room in which a box appears at (0, 0) at t = 0.5 s: right on the
# straight route from (-1.5, 0) to (1.5, 0), after that route was planned.
format: hybridnav-world/1
name: box_on_path
arena: {size: [4.0, 4.0], wall_thickness: 0.15, wall_height: 0.5}
walls: []
static_obstacles: []
moving_obstacles: []
random_obstacles:
  - id: blocker
    shape: {type: box, size: [0.4, 0.4], height: 0.5}
    count: [1, 1]
    regions: [{type: rect, x: [0.0, 0.01], y: [0.0, 0.01]}]
    clearance: 0.5
    appear: {mode: during_episode, window: [0.5, 0.5]}
spawn:
  robot: {regions: [{type: rect, x: [-1.7, -1.2], y: [-1.0, 1.0]}], clearance: 0.3}
  goal: {regions: [{type: rect, x: [1.2, 1.7], y: [-1.0, 1.0]}], clearance: 0.3, min_start_distance: 1.5}
