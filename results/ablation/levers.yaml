# One row per lever tried for issue 12, in the order tried; `file` is an evaluate summary in
# this directory (or in results/), `lever` says what differs from the row before it.
# scripts/report_ablation.py writes README.md here from this list.
- file: ../eval_td3_rrt_default_seed1000.json
  lever: "before issue 12: the shipped policy, no safety layer, no goal approach"
- file: eval_td3_rrt_default_approach_seed1000.json
  lever: "+ goal approach (the last 0.5 m by a go-to-goal law), no collision monitor"
- file: eval_td3_rrt_default_monitor_seed1000.json
  lever: "+ collision monitor, no goal approach"
- file: eval_td3_rrt_default_monitor_approach_trackmoving_seed1000.json
  lever: "collision monitor + goal approach + the re-planning monitor leaves tracked movers out of the costmap (track_moving)"
- file: eval_td3_rrt_default_monitor_approach_nostuck_seed1000.json
  lever: "collision monitor + goal approach (track_moving off again)"
- file: eval_td3_rrt_default_monitor_approach_seed1000.json
  lever: "+ a stuck robot may come within 0.205 m of still points (the default of session 4)"
- file: ../eval_td3_rrt_default_monitor_reverse_approach_seed1000.json
  lever: "+ the collision monitor may back up at 0.1 m/s (`--reverse 0.1`; the policy never reverses): the default of `navigate` and `make demo` (unit tests ran beside it, no training)"
- file: eval_td3_rrt_default_monitor_reverse_approach_turnback1_seed1000.json
  lever: "default + a tracked mover may turn back (`--monitor-set turn_back_ttc=1.0`: its points moved at minus its velocity must stay clear 1 s too); meant for the warehouse's carts, measured on dynamic_8x8 first, where it costs 3 points of success: not adopted, so not run on the warehouse (one 20 s unit test file ran beside it)"
- file: eval_td3_rrt_motion_proximity_100k_seed1000.json
  lever: "levers 2 + 3, the learned controller alone: preset motion_proximity (3 scans 0.3 s apart, proximity cost) at 50k static + 100k dynamic steps (models/in_training/td3_rrt_motion_proximity/checkpoint_100k.pt, evaluated from a byte-identical copy in /tmp); no monitor, no goal approach; compare with the first row (120k steps)"
- file: eval_td3_rrt_safety_loop_50k_alone_seed1000.json
  lever: "the collision monitor in the training loop, the learned controller alone: `models/td3_rrt_default.pt` trained 50k more dynamic_8x8 steps with `launch.py train --safety monitor --preset safety_loop` (each change the monitor makes costs 5 per unit of normalised action; learned from the agent's own action; seed 3; 25 min; in training 93% success, 3% collisions with the monitor), then evaluated without it: worse than the first row (62/31/7); our reading: it leans on the monitor rather than learning from the cost (SAILR also ends the episode at an intervention, which this does not). Not adopted; the run is runs/td3_rrt_safety_loop (not committed)"
- file: eval_td3_rrt_safety_loop_50k_monitor_reverse_approach_seed1000.json
  lever: "the same policy (the monitor in the training loop) with what `navigate` runs (collision monitor, reverse 0.1, goal approach 0.5): it needs the monitor less (15% of commands changed against 21%) but times out more (9 oscillating); worse than the default (98/1/1). Not adopted (nothing ran beside it)"
- file: eval_td3_rrt_motion_proximity_250k_seed1000.json
  lever: "the budget, levers 2 + 3: the same motion_proximity run at 250k dynamic steps (its last checkpoint, models/in_training/td3_rrt_motion_proximity/checkpoint.pt, stopped at step 250220 of 300000 in session 4), the learned controller alone: the best controller alone so far, 27 points over its own 100k checkpoint and 14 over the shipped 120k default; 21 of its 22 collisions are movers from the side. Evaluated with 2 trainings beside it (1 job)"
- file: eval_td3_rrt_motion_proximity_250k_monitor_reverse_approach_seed1000.json
  lever: "the same 250k motion_proximity policy with what `navigate` runs (collision monitor, reverse 0.1, goal approach 0.5): 98 / 2 / 0 against the default's 98 / 1 / 1, with fewer commands changed (17.3% against 21%); no better on dynamic_8x8, so the shipped default stays and the warehouse was not run (a training ran beside it, 1 job)"
- file: eval_td3_rrt_safety_end_29k_alone_seed1000.json
  lever: "SAILR's form of the monitor in the training loop, the learned controller alone: `models/td3_rrt_default.pt` trained on with `launch.py train --safety monitor --preset safety_end` (as safety_loop, and a change of at least 0.25 normalised units ends the learner's trajectory there, priced as a collision, while the episode goes on; seed 3); stopped at 28883 of 50000 steps (27 min), since its periodic evaluation with the monitor had fallen to 15% success, 0% collisions, 85% timeouts at 25k: it learned that standing still is what the monitor never overrules. Evaluated from a byte-identical copy of runs/td3_rrt_safety_end/checkpoint.pt (not committed); 55 timeouts stuck or oscillating. Not adopted (a training ran beside it, 1 job)"
- file: eval_td3_rrt_default_monitor_reverse_approach_turnbackrecede_seed1000.json
  lever: "default + only a mover that drives away from the robot (the one it follows) may turn back (`--monitor-set turn_back_ttc=1.0 --monitor-set turn_back_min_recede=0.1`), made for the warehouse: 15 of its 24 collisions with the default are cart1 reversing at the east end of the cross aisle (t = 18.7 s) into a robot that had followed it and stood still behind it. On dynamic_8x8 one episode from the default each way (a training ran beside it, 1 job)"
- file: eval_td3_rrt_default_monitor_reverse_approach_turnbackrecede_warehouse_10x10_seed1000.json
  lever: "the same, on the warehouse (the second time a lever ran there, so warehouse_10x10 no longer counts as held out: worlds/plaza_9x9.yaml, written before this run, takes its place): worse than the default's 55 / 25 / 20, more head-on cart hits (20 against 9); keeping a followed cart's turn-back distance stops the robot in the aisle, where the returning cart still meets it. Not adopted (a training ran beside it, 1 job)"
- file: ../eval_td3_rrt_default_seed1_300k_seed1000.json
  lever: "the budget, the shipped recipe: td3_rrt_default_seed1's run (default preset, seed 1; 67 / 21 / 12 at 120k) continued with its replay buffer through ROS to 300k dynamic steps, the paper's budget (101 min more, with trainings and evaluations beside it), the learned controller alone: the best controller alone so far; periodic evaluation (20 episodes) 70, 60, 60, 70, 90, 85, 95% at 125k-275k. Shipped as models/td3_rrt_default_seed1_300k.pt (evaluated by the run's own final evaluation, 2 jobs, quiet)"
- file: ../eval_td3_rrt_default_seed1_300k_monitor_reverse_approach_seed1000.json
  lever: "the same 300k policy with what `navigate` runs (collision monitor, reverse 0.1, goal approach 0.5): 98 / 1 / 1, as the shipped default, with 20.5% of commands changed (21.0%). Not made the shipped default yet: only seed 1 has this budget (nothing ran beside it, 2 jobs)"
- file: eval_td3_rrt_default_seed1_415k_seed1000.json
  lever: "the budget, further: the same run going on with `launch.py train --in-process` from 300k to 414581 dynamic steps (23 min, about 100 steps/s, a second in-process training beside it), the learned controller alone: better again (300k: 83 / 14 / 3). Evaluated from a byte-identical copy of models/in_training/td3_rrt_default_seed1_1m/checkpoint.pt (nothing ran beside it, 2 jobs)"
- file: eval_td3_rrt_default_seed1_300k_rerun_seed1000.json
  lever: "the shipped 300k policy (seed 1), the learned controller alone, rerun at 423d3e4 as the side-by-side baseline of the next row: 97 of the 100 episodes end as in its row above (83 / 14 / 3 at a0c006d), so an evaluation repeats to about 3 episodes (re-plan wall-time budgets); a training ran beside it, 1 job"
- file: eval_td3_rrt_default_seed1_300k_subgoal_movers_seed1000.json
  lever: "issue 12 item 4's last part, the same policy alone + sub-goals held back short of a tracked mover's path (`--subgoal-set mover_horizon=2.0`: a waypoint whose segment from the robot comes within 0.3 m of a mover's swept path over the next 2 s is passed over, for the farthest that is clear; 6% of sub-goals held back): worse than the row before (9 successes became collisions, 8 of them with movers from the side and one with an appeared box; 3 collisions became successes); the policy was trained on line-of-sight sub-goals. Not adopted (a training ran beside it, 1 job)"
- file: eval_td3_rrt_default_monitor_reverse_approach_subgoal_movers_warehouse_10x10_seed1000.json
  lever: "the same sub-goal rule with what `navigate` runs, on the warehouse (where a robot follows a cart into an aisle; 2% of sub-goals held back): 56 / 25 / 19 against the default's 55 / 25 / 20; 86 of 100 episodes end the same way, the rest trade both ways. No help; not adopted (a training ran beside it, 1 job)"
- file: ../eval_td3_rrt_default_seed0_300k_seed1000.json
  lever: "the budget, the shipped recipe's other seed: seed 0 (default preset, transfer) trained to the paper's 300k dynamic steps in process (sessions 7 and 8, resumed twice with its replay buffer; 61 min of dynamic-stage training as train.csv counts it), the learned controller alone: 82 / 12 / 6 against seed 1's 83 / 14 / 3 at the same budget, and 62 / 31 / 7 for seed 0 at 120k (the run's own final evaluation, 2 jobs, a campaign training beside it). Shipped as models/td3_rrt_default_seed0_300k.pt"
- file: ../eval_td3_rrt_default_seed0_300k_monitor_reverse_approach_seed1000.json
  lever: "the same seed-0 300k policy with what `navigate` runs: 93 / 2 / 5, below seed 1's 98 / 1 / 1 and the 95 / 3 target (5 timeouts: 2 blocked, 2 oscillating, 1 stuck); over its two seeds the 300k recipe gets 95.5 / 1.5 with the default safety, as the 120k recipe did (98 and 94); a campaign training beside it, 1 job"
- file: ../eval_td3_rrt_default_seed1_300k_monitor_reverse_approach_plaza_9x9_seed1000.json
  lever: "**other worlds**: seed 1's 300k policy, the better 300k seed with the default safety, on plaza_9x9 (evaluated for making it the shipped default): 85 / 12 / 3 against the 120k default's 98 / 1 / 1 there; 11 of its 12 collisions are episodes the 120k policy got through, 5 of them side contact with the fountain at about 12 s. More training on dynamic_8x8 made the controller better alone there and worse elsewhere (2 jobs, a campaign training beside it)"
- file: ../eval_td3_rrt_default_seed1_300k_monitor_reverse_approach_warehouse_10x10_seed1000.json
  lever: "the same on the warehouse: 47 / 38 / 15 against the 120k default's 55 / 25 / 20 (27 of 38 collisions movers from the side). On dynamic_8x8 with the default safety the two tie (98 / 1 / 1), so the 120k policy stays the shipped models/td3_rrt_default.pt, and plaza_9x9, now used for this choice, no longer counts as held out (the 120k default's 98% there was measured before plaza was used for anything) (2 jobs, a campaign training beside it)"
