# Hand-written floors (corridors and aisles with walkers and carts, doorways), never trained
# on: the three worlds that were held out once (issue 12) and have since been looked at to
# design collision-monitor levers (office_10x8, warehouse_10x10, plaza_9x9), and a school
# floor written for validation (walkers stepping out of doorways). Where a change for such
# floors is chosen, with the validation suites' scenario seed; the held-out suite's
# hand-written worlds (clinic, hospital ward, cafe) stay unseen.
format: hybridnav-suite/1
name: validation_handwritten
episodes: 50
scenario_seed: 7000
worlds:
  - {world: worlds/office_10x8.yaml}
  - {world: worlds/warehouse_10x10.yaml}
  - {world: worlds/plaza_9x9.yaml}
  - {world: worlds/validation_extra/handwritten/school_12x8.yaml}
