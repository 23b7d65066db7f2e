"""Task: what the learner sees (observation), gets (reward) and does (action mapping), as in
paper section 3.3. One definition shared by the simulator, training and the controller.

Imports only `records` and `world`.
"""
