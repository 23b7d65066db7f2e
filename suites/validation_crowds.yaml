# Harder generated worlds for validation (generator seed 8010 at difficulty 0.8, world seeds
# 160200-160240: neither training's nor the held-out suite's, 180000 and up), with
# suites/validation.yaml's scenarios: where a change for meetings with movers is chosen (the
# validation suite's d050 worlds give too few collisions with movers to tell).
format: hybridnav-suite/1
name: validation_crowds
episodes: 25
scenario_seed: 7000
worlds:
  - {world: worlds/validation_extra/plaza/plaza_d080_s160200.yaml}
  - {world: worlds/validation_extra/plaza/plaza_d080_s160220.yaml}
  - {world: worlds/validation_extra/plaza/plaza_d080_s160240.yaml}
  - {world: worlds/validation_extra/rooms/rooms_d080_s160200.yaml}
  - {world: worlds/validation_extra/rooms/rooms_d080_s160220.yaml}
  - {world: worlds/validation_extra/rooms/rooms_d080_s160240.yaml}
  - {world: worlds/validation_extra/cluttered/cluttered_d080_s160200.yaml}
  - {world: worlds/validation_extra/cluttered/cluttered_d080_s160220.yaml}
  - {world: worlds/validation_extra/cluttered/cluttered_d080_s160240.yaml}
