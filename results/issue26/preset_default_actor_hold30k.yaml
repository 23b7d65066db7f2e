# the default preset, the actor held 30k steps after a buffer-less resume (session 34)
observation:
  fov_deg: 360.0
  sectors: 90
  frames: 2
  goal_input: true
  previous_action: true
reward:
  goal: 100.0
  collision: -120.0
  timeout: -120.0
  progress_gain: 300.0
  step_penalty: 1.0
agent:
  td3:
    exploration_noise: 0.2
  ddpg:
    exploration_noise: 0.2
  sac: {}
training:
  learning_starts: 5000
  buffer_size: 1000000
  eval_every: 25000
  eval_episodes: 20
  actor_hold: 30000
transfer:
  steps: 50000
  world: worlds/static_4x4.yaml
lookahead: 3.0
