# A hand-written validation ward (session 27): corridor crossings by nurses, a slow patient,
# a pushed cart, two visitors walking together. For choosing changes against walkers who
# cross the robot's corridor; never trained on, not in the held-out suite.
format: hybridnav-suite/1
name: validation_ward
episodes: 50
scenario_seed: 7000
worlds:
  - {world: worlds/validation_extra/handwritten/ward_12x7.yaml}
