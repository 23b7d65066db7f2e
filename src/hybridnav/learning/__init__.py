"""Learning: the agents (TD3, DDPG, SAC), the resumable training loop, presets, and loading
a trained policy for the controller.

Imports only the wings below it: `records`, `world`, `task`, `planning`, `sim`.
"""
