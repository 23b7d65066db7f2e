# A 5 x 4 m room cut by one wall from the top down to y = -0.9: start and goal lie either
# side of it near the top, so the way from one to the other is down, round the wall's end
# through the 1 m gap at the bottom, and up again. Nothing moves: a controller that
# follows the planner's sub-goals arrives in one way only.
format: hybridnav-world/1
name: wall_between
arena: {size: [5.0, 4.0], wall_thickness: 0.15, wall_height: 0.5}
walls:
  - {from: [0.0, 2.0], to: [0.0, -0.9], thickness: 0.15, height: 0.5}
static_obstacles: []
moving_obstacles: []
random_obstacles: []
spawn:
  robot: {regions: [{type: rect, x: [-1.9, -1.5], y: [0.8, 1.4]}], clearance: 0.3}
  goal: {regions: [{type: rect, x: [1.5, 1.9], y: [0.8, 1.4]}], clearance: 0.3}
