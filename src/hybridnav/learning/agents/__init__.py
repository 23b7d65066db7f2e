"""Off-policy agents (TD3, DDPG, SAC) on the CPU, each one readable module.

Every agent works in the normalised action box [-1, 1]^n; `hybridnav.task.actions`
maps that to (v, w). They share one replay buffer (`replay_buffer`), one network
builder (`networks`) and one checkpoint format (`checkpoint`), and offer the same
small interface: `act`, `update`, `save`, `load`. `algorithms.ALGORITHMS` picks one
by name. Import each name from the module that defines it.
"""
