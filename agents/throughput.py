"""PPO training throughput: the batched env's SB3 adapter against ``make_vec_env``.

``python -m agents.throughput [--env ID] [--n-envs 8] [--timesteps 4096] [--repeats 3]`` trains
PPO with the env's YAML hyperparameters and wrappers (no suite evaluation) on each vector env,
the two alternating, and prints the best and every steps/s. A measurement, not a test: the
numbers depend on the machine and its load.
"""

from __future__ import annotations

import argparse
import time

from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env

from agents.training import _RUN_KEYS, load_hyperparams, wrap_for_training
from agents.vec_env import make_sb3_vec_env

BACKENDS = ("adapter", "make_vec_env")


def ppo_steps_per_s(env_id: str, backend: str, n_envs: int = 8, timesteps: int = 4096,
                    seed: int = 0) -> float:
    """Timesteps per second of ``PPO.learn`` on ``backend`` (one of :data:`BACKENDS`)."""
    hp = load_hyperparams("ppo", env_id)
    env_kwargs = dict(hp.get("env_kwargs") or {})
    if backend == "adapter":
        base = make_sb3_vec_env(env_id, n_envs, seed, env_kwargs)
    elif backend == "make_vec_env":
        base = make_vec_env(env_id, n_envs=n_envs, seed=seed,
                            env_kwargs={"render_mode": None, **env_kwargs})
    else:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    kwargs = {k: v for k, v in hp.items() if k not in _RUN_KEYS}
    model = PPO(hp["policy"], wrap_for_training(base, hp), seed=seed, verbose=0, device="cpu",
                **kwargs)
    start = time.perf_counter()
    model.learn(total_timesteps=timesteps)
    rate = model.num_timesteps / (time.perf_counter() - start)
    model.get_env().close()
    return rate


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="suspension/QuarterCar-v0")
    parser.add_argument("--n-envs", type=int, default=8)
    parser.add_argument("--timesteps", type=int, default=4096)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args(argv)
    rates: dict[str, list[float]] = {backend: [] for backend in BACKENDS}
    for _ in range(args.repeats):
        for backend in BACKENDS:
            rates[backend].append(ppo_steps_per_s(args.env, backend, args.n_envs,
                                                  args.timesteps))
    for backend, values in rates.items():
        print(f"PPO on {args.env}, {args.n_envs} envs, {backend:>12}: {max(values):6.0f} "
              f"steps/s (best of {' '.join(f'{v:.0f}' for v in values)})")


if __name__ == "__main__":
    main()
