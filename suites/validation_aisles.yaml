# The validation suite's two aisles worlds alone (suites/validation.yaml's scenarios): where
# a loss on them is taken apart one change or one sensor fault at a time.
format: hybridnav-suite/1
name: validation_aisles
episodes: 25
scenario_seed: 7000
worlds:
  - {world: worlds/validation/aisles/aisles_d050_s160000.yaml}
  - {world: worlds/validation/aisles/aisles_d050_s160020.yaml}
