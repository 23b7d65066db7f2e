#!/usr/bin/env python3
"""A policy on the fixed scenarios through the Gymnasium env (no ROS): a shipped policy file,
or a Stable-Baselines3 model, so both are compared on the same episodes.

    python scripts/evaluate_gym.py --policy models/td3_rrt_default.pt
    python scripts/evaluate_gym.py --sb3 td3:my_td3.zip --env hybridnav/Dynamic8x8Hybrid-v0

The ROS chain (`launch.py evaluate --safety off --goal-approach 0`) is the reference; this
runs the same core in one process (see hybridnav.planning.planning_chain for the one
difference).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))


def sb3_actor(spec: str):
    """`ALGO:PATH` (td3, ddpg, sac, ppo, a2c ...) -> observation -> action."""
    import stable_baselines3

    algo, _, path = spec.partition(":")
    cls = getattr(stable_baselines3, algo.upper(), None)
    if cls is None or not path:
        raise SystemExit(f"evaluate_gym.py: --sb3 {spec!r}: expected ALGO:PATH with an SB3 ALGO")
    model = cls.load(path, device="cpu")
    return lambda obs: model.predict(obs, deterministic=True)[0]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--env", default="hybridnav/Dynamic8x8Hybrid-v0", help="a hybridnav/* id")
    ap.add_argument("--preset", help="observation and reward (default: the policy file's)")
    who = ap.add_mutually_exclusive_group(required=True)
    who.add_argument("--policy", help="a hybridnav policy file (models/*.pt)")
    who.add_argument("--sb3", metavar="ALGO:ZIP", help="a Stable-Baselines3 model")
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--scenario-seed", type=int, default=1000)
    ap.add_argument("--out", help="JSON file for the outcomes and rates")
    args = ap.parse_args(argv)

    import gymnasium as gym
    import torch
    from tqdm import tqdm

    import hybridnav.learning.gym_ids  # noqa: F401  (registers the ids)
    from hybridnav.evaluation.gym_evaluation import evaluate_in_env
    from hybridnav.learning.agents.checkpoint import CheckpointError
    from hybridnav.learning.policy import load_policy
    from hybridnav.records.atomic_write import write_json_atomic
    from hybridnav.records.provenance import git_commit

    torch.set_num_threads(1)
    preset = args.preset
    if args.policy:
        try:
            policy = load_policy(args.policy)
        except CheckpointError as e:
            sys.stderr.write(f"evaluate_gym.py: {e}\n")
            return 2
        act = policy.act
        preset = preset or policy.meta.get("preset", {}).get("name", "default")
    else:
        act = sb3_actor(args.sb3)
    env = gym.make(args.env, preset=preset or "default")
    if args.policy and env.observation_space.shape != (policy.spec.size,):
        sys.stderr.write(
            f"evaluate_gym.py: {args.policy} takes {policy.spec.size} inputs, {args.env} with "
            f"preset {preset!r} gives {env.observation_space.shape[0]}: pass --preset\n"
        )
        return 2
    bar = tqdm(total=args.episodes, unit="episode", desc="evaluate_gym")

    def tick(_ep: int, outcome: str) -> None:
        bar.update()
        bar.set_postfix_str(outcome)

    out = evaluate_in_env(env, act, args.episodes, args.scenario_seed, tick)
    bar.close()
    env.close()
    s = out["summary"]
    print(", ".join(f"{k} {v['rate']:.0%} [{v['low']:.0%}, {v['high']:.0%}]" for k, v in s.items())
          + f"; {out['steps_per_s']:.0f} steps/s")  # fmt: skip
    if args.out:
        write_json_atomic(args.out, {"command": sys.argv, "commit": git_commit(), "env": args.env,
                                     "preset": preset, "policy": args.policy or args.sb3,
                                     "scenario_seed": args.scenario_seed, **out})  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
