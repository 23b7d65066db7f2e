# Four more generated corridors worlds for validation (generator seed 8002, world seeds
# 160040-160100: neither training's, below 1600, nor the held-out suite's, 180000 and up),
# suites/validation.yaml's scenarios: where a change for meetings with a walker in a corridor
# is chosen (the validation suite's two corridors give too few of them to tell).
format: hybridnav-suite/1
name: validation_corridors_extra
episodes: 25
scenario_seed: 7000
worlds:
  - {world: worlds/validation_extra/corridors/corridors_d050_s160040.yaml}
  - {world: worlds/validation_extra/corridors/corridors_d050_s160060.yaml}
  - {world: worlds/validation_extra/corridors/corridors_d050_s160080.yaml}
  - {world: worlds/validation_extra/corridors/corridors_d050_s160100.yaml}
