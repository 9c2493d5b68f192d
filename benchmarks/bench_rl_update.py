"""What one SAC gradient step costs on this machine, SAC-Force against SAC-SV (seed 004's
Table 1: batch 256; SAC-SV's two 3×128×128 images through the 5-layer CNNs).

    python benchmarks/bench_rl_update.py [--steps 5] [--rounds 3]

The replay buffer is filled with random transitions of the right shapes (no simulation); the
two models' gradient steps alternate (A B A B ...) and the medians of the rounds are printed as
CPU time (``time.process_time``, one torch thread) and wall time, with what 50 000 steps (one
update per environment step, seed 004's run) would take. Printed, never asserted.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np


def _model(observation: str) -> object:
    import gymnasium as gym

    from multipih.rl.train import SACSettings, make_model

    if observation == "stereo":
        img = gym.spaces.Box(0, 255, (3, 128, 128), dtype=np.uint8)
        space: gym.Space = gym.spaces.Dict({"cam0": img, "cam1": img})
    else:
        space = gym.spaces.Box(-10.0, 10.0, (6,), dtype=np.float32)

    class Stub(gym.Env):  # type: ignore[misc]
        observation_space = space
        action_space = gym.spaces.Box(-1.0, 1.0, (4,), dtype=np.float32)

        def reset(self, *, seed=None, options=None):
            return self.observation_space.sample(), {}

        def step(self, action):
            return self.observation_space.sample(), -1.0, False, False, {}

    model = make_model(SACSettings(observation=observation, buffer_size=1000), Stub())
    buf = model.replay_buffer
    rng = np.random.default_rng(0)
    for _ in range(600):
        o = space.sample()
        if isinstance(o, dict):
            o = {k: v[None] for k, v in o.items()}
        else:
            o = o[None]
        buf.add(o, o, rng.uniform(-1, 1, (1, 4)), np.array([-1.0]), np.array([False]), [{}])
    model._setup_learn(total_timesteps=1)  # SB3's own preparation for train()
    return model


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=5, help="gradient steps per round (default 5)")
    ap.add_argument("--rounds", type=int, default=3, help="rounds (default 3)")
    args = ap.parse_args()
    models = {"SAC-Force": _model("force"), "SAC-SV": _model("stereo")}
    cpu: dict[str, list[float]] = {k: [] for k in models}
    wall: dict[str, list[float]] = {k: [] for k in models}
    for _ in range(args.rounds):
        for name, m in models.items():
            c0, w0 = time.process_time(), time.perf_counter()
            m.train(gradient_steps=args.steps, batch_size=256)  # type: ignore[attr-defined]
            cpu[name].append((time.process_time() - c0) / args.steps)
            wall[name].append((time.perf_counter() - w0) / args.steps)
    print("| model | CPU per gradient step [s] | wall per step [s] | 50 000 steps, CPU [h] |")
    print("|---|---|---|---|")
    for name in models:
        c, w = statistics.median(cpu[name]), statistics.median(wall[name])
        print(f"| {name} | {c:.3f} | {w:.3f} | {50_000 * c / 3600:.1f} |")


if __name__ == "__main__":
    main()
