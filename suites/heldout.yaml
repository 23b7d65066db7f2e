# The held-out suite (issue 26): worlds nothing is trained or tuned on. A world used to
# choose or tune anything leaves the suite (say so in NOTES.md and here).
# - clinic_10x9: held out since it was written (session 8);
# - worlds/heldout/hospital_ward_11x7.yaml and cafe_8x8.yaml: written by hand in session 16,
#   committed before anything ran on them (only check_world.py has read them);
# - worlds/heldout/generated/: two worlds of every generator family at difficulty 0.5, from
#   `scripts/generate_worlds.py --seed 9000` (world seeds 180000-180039); training on
#   generated worlds must keep to --seed below 9000 (world seeds below 180000).
# `launch.py evaluate --suite` (not written yet) reads it: every world for `episodes`
# episodes of `scenario_seed`, unless the entry says otherwise.
format: hybridnav-suite/1
name: heldout
episodes: 50
scenario_seed: 5000
worlds:
  - {world: worlds/clinic_10x9.yaml}
  - {world: worlds/heldout/hospital_ward_11x7.yaml}
  - {world: worlds/heldout/cafe_8x8.yaml}
  - {world: worlds/heldout/generated/aisles/aisles_d050_s180000.yaml}
  - {world: worlds/heldout/generated/aisles/aisles_d050_s180020.yaml}
  - {world: worlds/heldout/generated/cluttered/cluttered_d050_s180000.yaml}
  - {world: worlds/heldout/generated/cluttered/cluttered_d050_s180020.yaml}
  - {world: worlds/heldout/generated/corridors/corridors_d050_s180000.yaml}
  - {world: worlds/heldout/generated/corridors/corridors_d050_s180020.yaml}
  - {world: worlds/heldout/generated/plaza/plaza_d050_s180000.yaml}
  - {world: worlds/heldout/generated/plaza/plaza_d050_s180020.yaml}
  - {world: worlds/heldout/generated/rooms/rooms_d050_s180000.yaml}
  - {world: worlds/heldout/generated/rooms/rooms_d050_s180020.yaml}
