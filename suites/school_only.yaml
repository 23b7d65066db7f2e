# The school floor alone (validation_handwritten's fourth world), for changes chosen on it.
format: hybridnav-suite/1
name: school_only
episodes: 50
scenario_seed: 7000
worlds:
  - {world: worlds/validation_extra/handwritten/school_12x8.yaml}
