# A candidate for `default` (issue 12, levers 2 and 3), trained and measured against it:
# - `default`'s observation, but three pooled scans 0.3 s apart instead of two 0.1 s apart,
#   so that an orbiting cylinder (0.3 m/s) moves 9 cm, two sectors at 1.2 m, between frames;
# - a proximity cost, 5 * (1 m - nearest range) per step below 1 m, next to the progress
#   term (at full speed progress earns about 15 a step; at 0.3 m the cost is 3.5);
# - everything else as `default`.
observation: {fov_deg: 360.0, sectors: 90, frames: 3, frame_stride: 3, goal_input: true,
              previous_action: true}
reward: {goal: 100.0, collision: -120.0, timeout: -120.0, progress_gain: 300.0,
         step_penalty: 1.0, proximity_gain: 5.0, proximity_range: 1.0}
agent:
  td3: {exploration_noise: 0.2}
  ddpg: {exploration_noise: 0.2}
  sac: {}
training: {learning_starts: 5000, buffer_size: 1000000, eval_every: 25000, eval_episodes: 20}
transfer: {steps: 50000, world: worlds/static_4x4.yaml}
lookahead: 3.0
