#!/usr/bin/env python3
"""Learning curves of a training run: success, collision and return against steps.

    python scripts/plot_training.py runs/td3_rrt            (a run directory)
    python scripts/plot_training.py results/learning_curves/td3_rrt_default   (shipped curves)

Top: the success and collision rates of the last `--window` training episodes, and each
periodic evaluation on the fixed scenario set as a point with its Wilson 95% interval.
Bottom: the episode return (rolling mean) and the evaluation's mean return. Writes
RUN/learning_curves.png (or `-o FILE`).
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "src"))


def read_csv(path: Path) -> list[dict[str, str]]:
    if not path.is_file():
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def curves(run: Path) -> tuple[list[dict], list[dict]]:
    """(episode rows, evaluation rows) of a run directory or of a shipped-curves prefix."""
    if run.is_dir():
        return read_csv(run / "episodes.csv"), read_csv(run / "eval.csv")
    return (
        read_csv(run.with_name(run.name + "_episodes.csv")),
        read_csv(run.with_name(run.name + "_eval.csv")),
    )


def rolling(values: list[float], window: int) -> list[float]:
    out, total = [], 0.0
    for i, v in enumerate(values):
        total += v
        if i >= window:
            total -= values[i - window]
        out.append(total / min(i + 1, window))
    return out


def plot(run: Path, out: Path, window: int) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from hybridnav.evaluation.outcome_rates import wilson_interval

    episodes, evals = curves(run)
    if not episodes:
        raise FileNotFoundError(f"{run}: no episodes.csv (or {run.name}_episodes.csv) to plot")
    steps = [int(r["global_step"]) for r in episodes]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    for outcome, colour in (("SUCCESS", "tab:green"), ("COLLISION", "tab:red")):
        hits = [float(r["outcome"] == outcome) for r in episodes]
        top.plot(steps, rolling(hits, window), color=colour, lw=1.2,
                 label=f"{outcome.lower()} (last {window} training episodes)")  # fmt: skip
    for name, colour, marker in (("success", "tab:green", "o"), ("collision", "tab:red", "s")):
        if not evals:
            break
        xs = [int(r["global_step"]) for r in evals]
        n = [int(r["episodes"]) for r in evals]
        p = [float(r[name]) for r in evals]
        ci = [wilson_interval(round(pi * ni), ni) for pi, ni in zip(p, n, strict=True)]
        err = [[pi - lo for pi, (lo, _) in zip(p, ci, strict=True)],
               [hi - pi for pi, (_, hi) in zip(p, ci, strict=True)]]  # fmt: skip
        label = f"{name}, evaluation ({n[-1]} fixed scenarios, 95% interval)"
        top.errorbar(xs, p, yerr=err, fmt=marker, color=colour, ms=4, capsize=3, mfc="white",
                     label=label)  # fmt: skip
    top.set_ylim(-0.02, 1.02)
    top.set_ylabel("rate")
    top.legend(fontsize=7, loc="upper left")
    top.grid(alpha=0.3)
    returns = [float(r["return"]) for r in episodes]
    bottom.plot(steps, returns, color="0.8", lw=0.5, label="episode return")
    bottom.plot(steps, rolling(returns, window), color="tab:blue", lw=1.2,
                label=f"rolling mean ({window})")  # fmt: skip
    if evals:
        bottom.plot([int(r["global_step"]) for r in evals],
                    [float(r["mean_return"]) for r in evals], "o", color="tab:purple", ms=4,
                    mfc="white", label="evaluation mean return")  # fmt: skip
    bottom.set_xlabel("training steps")
    bottom.set_ylabel("return")
    bottom.legend(fontsize=7, loc="upper left")
    bottom.grid(alpha=0.3)
    fig.suptitle(f"{run.name}: {len(episodes)} episodes, {steps[-1]} steps")
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path, help="a run directory, or a results/learning_curves prefix")
    ap.add_argument("-o", "--out", type=Path, help="PNG to write")
    ap.add_argument("--window", type=int, default=100, help="episodes in the rolling rates")
    args = ap.parse_args(argv)
    out = args.out or (
        args.run / "learning_curves.png" if args.run.is_dir() else args.run.with_suffix(".png")
    )
    try:
        path = plot(args.run, out, args.window)
    except FileNotFoundError as exc:
        sys.stderr.write(f"plot_training.py: {exc}\n")
        return 2
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
