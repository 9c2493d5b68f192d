"""Seed 004's reinforcement-learning baselines: `multipih rl train` (the optional extra [rl]).

    multipih rl train --observation force|stereo [--set THT4] [--steps 50000] --out DIR
        [--seed 0] [--envs 1] [--checkpoint-every 2000] [--drive ur5e]
        [--exit-rule paper|penalty]

Trains Soft Actor-Critic with seed 004's Table 1 hyperparameters on its insertion task
(multipih.rl); the folder resumes (rerun the same command), a larger --steps extends a finished
run, other settings are refused.
"""

from __future__ import annotations

import argparse

from multipih.exceptions import ConfigError


def add_arguments(p: argparse.ArgumentParser) -> None:
    sub = p.add_subparsers(dest="rl_command", required=True)
    t = sub.add_parser(
        "train",
        help="train SAC-Force or SAC-SV (resumable)",
        description="Trains Soft Actor-Critic on seed 004's insertion task into --out; rerun "
        "the same command to resume.",
    )
    t.add_argument(
        "--observation",
        required=True,
        choices=["force", "stereo"],
        help="force: SAC-Force (the averaged F/T); stereo: SAC-SV (two 128x128 tool cameras)",
    )
    t.add_argument(
        "--exit-rule",
        default="paper",
        choices=["paper", "penalty"],
        help="what leaving the workspace and the rotation limit cost: seed 004's step reward "
        "and -2 (paper), or a force stop's -2 and -1 per step left (penalty: ours) "
        "(default paper)",
    )
    t.add_argument("--set", default="THT4", help="the part (default THT4)")
    t.add_argument("--steps", type=int, default=50_000, help="environment steps (default 50000)")
    t.add_argument("--out", required=True, help="output folder (resumable)")
    t.add_argument("--seed", type=int, default=0, help="seed of resets and networks (default 0)")
    t.add_argument("--envs", type=int, default=1, help="parallel environments (default 1)")
    t.add_argument(
        "--checkpoint-every",
        type=int,
        default=2000,
        help="steps between checkpoints (default 2000)",
    )
    t.add_argument(
        "--drive", default="ur5e", choices=["ur5e", "wrist"], help="robot drive (default ur5e)"
    )


def run(args: argparse.Namespace) -> int:
    try:
        from multipih.rl.train import SACSettings, train
    except ImportError as e:
        raise ConfigError(
            f'rl: expected the optional extra (pip install -e ".[rl]"), got: {e}'
        ) from None
    settings = SACSettings(
        observation=args.observation,
        exit_rule=args.exit_rule,
        set_name=args.set,
        drive=args.drive,
        steps=args.steps,
        seed=args.seed,
        n_envs=args.envs,
        checkpoint_every=args.checkpoint_every,
    )
    path = train(settings, args.out)
    print(f"rl: wrote {path}")
    return 0
