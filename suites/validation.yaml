# The validation suite: where the project chooses and tunes (the held-out suite,
# suites/heldout.yaml, is only ever measured). Two worlds of every generator family at
# difficulty 0.5 from `scripts/generate_worlds.py --family F --count 2 --seed 8000
# --difficulty 0.5 -o worlds/validation/F` (world seeds 160000-160039: above training's,
# below 1600, and below the held-out suite's, 180000 and up), and dynamic_8x8 apart (its own
# 100 scenarios of seed 1000 are the no-worse check). Scenario seed 7000: not the
# held-out suite's 5000.
format: hybridnav-suite/1
name: validation
episodes: 25
scenario_seed: 7000
worlds:
  - {world: worlds/validation/aisles/aisles_d050_s160000.yaml}
  - {world: worlds/validation/aisles/aisles_d050_s160020.yaml}
  - {world: worlds/validation/cluttered/cluttered_d050_s160000.yaml}
  - {world: worlds/validation/cluttered/cluttered_d050_s160020.yaml}
  - {world: worlds/validation/corridors/corridors_d050_s160000.yaml}
  - {world: worlds/validation/corridors/corridors_d050_s160020.yaml}
  - {world: worlds/validation/plaza/plaza_d050_s160000.yaml}
  - {world: worlds/validation/plaza/plaza_d050_s160020.yaml}
  - {world: worlds/validation/rooms/rooms_d050_s160000.yaml}
  - {world: worlds/validation/rooms/rooms_d050_s160020.yaml}
