observation:
  fov_deg: 180.0
  sectors: 180
  frames: 1
  goal_input: false
  previous_action: false
reward:
  goal: 100.0
  collision: -120.0
  timeout: -120.0
  progress_gain: 300.0
  step_penalty: 0.0
agent:
  td3:
    learning_rate: 0.0003
    gamma: 0.99
    tau: 0.005
    batch_size: 256
    policy_noise: 0.2
    noise_clip: 0.5
    policy_delay: 2
    exploration_noise: 0.1
  ddpg:
    learning_rate: 0.0003
    gamma: 0.99
    tau: 0.005
    batch_size: 256
    exploration_noise: 0.1
  sac:
    learning_rate: 0.0003
    gamma: 0.99
    tau: 0.005
    batch_size: 256
training:
  learning_starts: 5000
  buffer_size: 1000000
  final_eval_episodes: 100
  eval_every: 25000
  eval_episodes: 20
  checkpoint_every: 10000
transfer:
  steps: 50000
  world: worlds/static_4x4.yaml
lookahead: 1.5
