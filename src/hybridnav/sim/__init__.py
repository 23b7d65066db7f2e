"""Sim: stepping the world. Differential drive, LiDAR, the episode engine (reward, outcome,
time), the PyBullet scene, the Gymnasium environment and a scripted go-to-goal driver.

Imports only `records`, `world`, `task` and `planning`.
"""
