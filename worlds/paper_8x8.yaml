# The paper's dynamic course as its section 4.2 describes it, and nothing more (issue 27):
# "the same fixed obstacles as the first [static 4x4 m course], but also includes four
# rotating cylinders ... as well as blue boxes that appear randomly", on 8 x 8 m.
# How it is placed (the paper's Figures 3-4 are not in its text):
#  - the fixed obstacles are static_4x4's, with the same shapes at the same coordinates:
#    the small course sits at the centre of the large one, as Figure 4's description of "the
#    same fixed obstacles" reads most literally; dynamic_8x8 places them the same way, so the
#    two 8x8 worlds differ only in what the paper does not have (dynamic_8x8's interior walls
#    and start / goal bands);
#  - the four cylinders rotate on dynamic_8x8's ring (radius 1.2 m about the centre, between
#    the fixed obstacles, a quarter turn apart, 0.25 rad/s);
#  - the blue boxes appear during the episode anywhere in the arena (dynamic_8x8: only in its
#    central corridor), 1 to 3 of them, 0.5 m clear of the robot and the goal;
#  - start and goal anywhere in the free area, at least 3 m apart (the paper's mean path
#    lengths, 5.3-7.4 m, are of that order).
format: hybridnav-world/1
name: paper_8x8
arena: {size: [8.0, 8.0], wall_thickness: 0.15, wall_height: 0.5}
walls: []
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
    regions: [{type: rect, x: [-3.6, 3.6], y: [-3.6, 3.6]}]
    clearance: 0.5
    appear: {mode: during_episode, window: [3.0, 20.0]}
spawn:
  robot: {regions: [{type: rect, x: [-3.6, 3.6], y: [-3.6, 3.6]}], clearance: 0.3}
  goal:
    regions: [{type: rect, x: [-3.6, 3.6], y: [-3.6, 3.6]}]
    clearance: 0.3
    min_start_distance: 3.0
