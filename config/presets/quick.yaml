# For tests and smoke runs: the default task, tiny budgets.
observation: {fov_deg: 360.0, sectors: 30, frames: 2, goal_input: true, previous_action: true}
reward: {step_penalty: 1.0}
agent:
  td3: {exploration_noise: 0.2, batch_size: 64}
  ddpg: {exploration_noise: 0.2, batch_size: 64}
  sac: {batch_size: 64}
training: {learning_starts: 300, buffer_size: 20000, log_every: 200, checkpoint_every: 500,
           eval_every: 1000, eval_episodes: 2, final_eval_episodes: 3}
transfer: {steps: 500, world: worlds/static_4x4.yaml}
lookahead: 3.0
