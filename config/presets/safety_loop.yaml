# A candidate for training the controller alone to arrive safely (issue 12, "the collision
# monitor's verdicts as a cost"): `launch.py train --safety monitor --preset safety_loop`.
# - `default`'s observation, agent and planning settings;
# - the collision monitor node between the agent and the simulator while training, so the
#   episodes go on where the policy alone would have been hit; each change it makes costs
#   5 per unit of action moved (normalised [-1, 1]^2 square; a full brake from top speed is
#   2 units, so 10, against at most about 15 a step of progress), so that the policy learns
#   to leave a mover's path before the monitor has to;
# - learned from the agent's own action (the monitor is part of its environment), as in
#   "intervention as a cost" (Wagener et al., SAILR, 2021).
observation: {fov_deg: 360.0, sectors: 90, frames: 2, goal_input: true, previous_action: true}
reward: {goal: 100.0, collision: -120.0, timeout: -120.0, progress_gain: 300.0, step_penalty: 1.0,
         intervention_penalty: 5.0}
agent:
  td3: {exploration_noise: 0.2}
  ddpg: {exploration_noise: 0.2}
  sac: {}
training: {learning_starts: 5000, buffer_size: 1000000, eval_every: 25000, eval_episodes: 20}
transfer: {steps: 50000, world: worlds/static_4x4.yaml}
lookahead: 3.0
