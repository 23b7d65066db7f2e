# A candidate for training the controller alone to arrive safely (issue 12): SAILR's form of
# "the collision monitor's verdicts" (Wagener et al. 2021), `launch.py train --safety monitor
# --preset safety_end`.
# - `safety_loop` (the `default` preset, the monitor in the loop, 5 per unit of action it
#   moves), plus:
# - a change of at least 0.25 normalised units (0.5 rad/s of turn, or 0.03 m/s of speed, in
#   the [-1, 1]^2 action square) ends the learner's trajectory at that step, priced as a
#   collision (-120) and stored without bootstrap; the episode itself goes on under the
#   monitor, so the robot lives on to see the rest of the route. The policy thereby learns
#   that an action the monitor had to overrule is as bad as the hit it prevented, a second
#   or two before the hit, and many times per episode rather than once.
observation: {fov_deg: 360.0, sectors: 90, frames: 2, goal_input: true, previous_action: true}
reward: {goal: 100.0, collision: -120.0, timeout: -120.0, progress_gain: 300.0, step_penalty: 1.0,
         intervention_penalty: 5.0, intervention_end: 0.25}
agent:
  td3: {exploration_noise: 0.2}
  ddpg: {exploration_noise: 0.2}
  sac: {}
training: {learning_starts: 5000, buffer_size: 1000000, eval_every: 25000, eval_episodes: 20}
transfer: {steps: 50000, world: worlds/static_4x4.yaml}
lookahead: 3.0
