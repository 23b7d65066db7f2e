#!/usr/bin/env python3
"""Trainer: learns TD3, DDPG or SAC against the simulator node in lockstep, over ROS.

Resets episodes through /sim/reset, publishes /cmd_vel, and builds each observation
from the /scan, /odom and (hybrid) /subgoal of the matching stamp. Writes to `out`:
episodes.csv, train.csv, eval.csv, tensorboard/, checkpoint.pt (+ buffer.npz), and at
the end final_eval.json (the fixed evaluation set). Ctrl-C saves and exits; running
it again with the same `out` resumes. `scripts/launch.py train` starts it with the
simulator (and the planning chain) on a private domain.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import rclpy
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from hybridnav.learning.agents.checkpoint import CheckpointError
from hybridnav.learning.presets import load_preset
from hybridnav.learning.run_setup import make_agent, run_config, run_meta
from hybridnav.learning.training import Trainer, evaluate, set_threads
from hybridnav.records.atomic_write import write_json_atomic
from hybridnav_ros.interrupts import install_interrupt_handlers
from hybridnav_ros.parameters import declare_parameters
from hybridnav_ros.ros_env import RosNavigationEnv

PARAMS: dict[str, tuple] = {
    "algorithm": ("td3", "td3 | ddpg | sac"),
    "preset": ("default", "paper | default | quick, or a path to a preset YAML"),
    "use_subgoals": (True, "hybrid: act towards /subgoal (false: TD3 alone, the final goal)"),
    "steps": (300_000, "total environment steps to reach (resumes below it)"),
    "seed": (0, "training seed: agent initialisation, noise, and the episode scenarios"),
    "out": ("runs/train", "output directory (resumed when it holds a checkpoint)"),
    "init_from": ("", "transfer: initialise networks and targets from this checkpoint"),
    "world": ("", "the simulator's world file, recorded in the run's metadata"),
    "progress": (True, "show a progress bar"),
    "safety": (
        False,
        "the collision monitor is in the loop: commands go out on /cmd_vel_nav, and "
        "/safety/state prices each change it makes (reward.intervention_penalty)",
    ),
    "final_eval": (
        -1,
        "episodes of the final evaluation in this process (-1: the preset's; the launcher "
        "passes 0 and evaluates over parallel chains itself)",
    ),
}


class TrainerNode(Node):
    def __init__(self) -> None:
        super().__init__("trainer")
        self.p = declare_parameters(self, PARAMS)
        self.preset = load_preset(str(self.p["preset"]))
        set_threads(self.preset.training.torch_threads)
        self.agent = make_agent(self.preset, str(self.p["algorithm"]), int(self.p["seed"]))
        self.out = Path(str(self.p["out"]))
        if self.p["init_from"] and not (self.out / "checkpoint.pt").exists():
            self.agent.init_from(str(self.p["init_from"]))
            self.get_logger().info(f"networks initialised from {self.p['init_from']}")
        self.env = RosNavigationEnv(
            self,
            self.preset.observation,
            self.preset.reward,
            bool(self.p["use_subgoals"]),
            safety=bool(self.p["safety"]),
        )
        self.run_cfg = run_config(
            self.preset,
            self.agent,
            int(self.p["steps"]),
            int(self.p["seed"]),
            progress=bool(self.p["progress"]),
            transferred=bool(self.p["init_from"]),
        )

    def meta(self) -> dict:
        p = self.p
        return run_meta(self.preset, p["algorithm"], bool(p["use_subgoals"]), p["world"],
                        p["seed"], p["init_from"], bool(p["safety"]))  # fmt: skip

    def train(self) -> int:
        self.env.wait_connected(60)
        trainer = Trainer(self.agent, self.env, self.run_cfg, self.out, meta=self.meta())
        if trainer.resumed:
            self.get_logger().info(f"resuming {self.out} at step {trainer.global_step}")
        t0 = time.perf_counter()
        summary = trainer.run()
        summary["wall_s"] = round(time.perf_counter() - t0, 1)
        if self.p["safety"]:  # steps where the monitor ended the learner's trajectory (SAILR)
            summary["interventions_ended"] = self.env.interventions_ended
        if summary["interrupted"]:
            return 130
        final = int(self.p["final_eval"])
        final = self.preset.training.final_eval_episodes if final < 0 else final
        done = self.out / "final_eval.json"
        if done.exists() and json.loads(done.read_text()).get("global_step") == trainer.global_step:
            final = 0  # this run was already evaluated at this step
        if final > 0:
            t1 = time.perf_counter()
            ev = evaluate(trainer.agent, self.env, self.run_cfg.eval_seed, final)
            ev["wall_s"] = round(time.perf_counter() - t1, 1)
            ev["global_step"] = trainer.global_step
            write_json_atomic(self.out / "final_eval.json", ev)
            summary["final_eval"] = {k: ev[k] for k in ("episodes", "success", "collision")}
        write_json_atomic(self.out / "progress.json", summary)
        print(json.dumps(summary), flush=True)
        return 0


def main(argv: list[str] | None = None) -> int:
    rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
    install_interrupt_handlers()  # SIGTERM saves like Ctrl-C
    try:
        try:
            node = TrainerNode()
        except (ValueError, CheckpointError) as exc:
            sys.stderr.write(f"trainer: {exc}\n")
            return 2
        try:
            return node.train()
        except KeyboardInterrupt:
            return 130
        finally:
            node.destroy_node()
    finally:
        rclpy.try_shutdown()


if __name__ == "__main__":
    sys.exit(main())
