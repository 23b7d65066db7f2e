/**/collision_monitor:
  ros__parameters:
    track_max_extent_with_map: 0.9
/**/subgoal_manager:
  ros__parameters:
    track_max_extent_with_map: 0.9
/**/replanning_monitor:
  ros__parameters:
    track_max_extent_with_map: 0.9
