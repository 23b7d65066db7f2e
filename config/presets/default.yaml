# What measurably works best here (design section 10; see models/README.md for the numbers).
# - full 360 deg view, min-pooled into 90 sectors of 4 deg, and the previous scan too,
#   so an orbiting cylinder is seen from the side and its motion shows;
# - the final goal's distance and angle, and the previous action;
# - a per-step cost of 1 (the paper's reward alone stalls into spinning in place);
# - exploration noise 0.2 on the normalised action;
# - sub-goals up to 3 m ahead along free line of sight.
observation: {fov_deg: 360.0, sectors: 90, frames: 2, goal_input: true, previous_action: true}
reward: {goal: 100.0, collision: -120.0, timeout: -120.0, progress_gain: 300.0, step_penalty: 1.0}
agent:
  td3: {exploration_noise: 0.2}
  ddpg: {exploration_noise: 0.2}
  sac: {}
training: {learning_starts: 5000, buffer_size: 1000000, eval_every: 25000, eval_episodes: 20}
transfer: {steps: 50000, world: worlds/static_4x4.yaml}
lookahead: 3.0
