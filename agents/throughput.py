"""PPO training throughput: the batched env's SB3 adapter against ``make_vec_env``.

``python -m agents.throughput [--env ID] [--n-envs 8] [--timesteps 4096] [--repeats 3]`` trains
PPO with the env's YAML hyperparameters and wrappers (no suite evaluation) on each vector env,
the two alternating, and prints the best and every steps/s, and the share of the training time
spent inside the env (its ``reset`` and ``step_wait``), beside the same PPO on Gymnasium's
Pendulum-v1 (``make_vec_env``) as the reference of a cheap env. A measurement, not a test: the
numbers depend on the machine and its load.
"""

from __future__ import annotations

import argparse
import time

from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvObs, VecEnvStepReturn

from agents.training import _RUN_KEYS, load_hyperparams, wrap_for_training
from agents.vec_env import make_sb3_vec_env

BACKENDS = ("adapter", "make_vec_env")
REFERENCE_ENV_ID = "Pendulum-v1"


class _EnvTimer(VecEnvWrapper):
    """Adds up the seconds spent in the wrapped env's ``reset`` and ``step_wait``."""

    def __init__(self, venv: VecEnv) -> None:
        super().__init__(venv)
        self.seconds = 0.0

    def reset(self) -> VecEnvObs:
        start = time.perf_counter()
        out = self.venv.reset()
        self.seconds += time.perf_counter() - start
        return out

    def step_wait(self) -> VecEnvStepReturn:
        start = time.perf_counter()
        out = self.venv.step_wait()
        self.seconds += time.perf_counter() - start
        return out


def ppo_steps_per_s(env_id: str, backend: str, n_envs: int = 8, timesteps: int = 4096,
                    seed: int = 0, hp_env_id: str | None = None) -> tuple[float, float]:
    """Timesteps per second of ``PPO.learn`` on ``backend`` (one of :data:`BACKENDS`) and the
    fraction of its time spent inside the env; the hyperparameters are those of
    ``hp_env_id`` (default ``env_id``)."""
    hp = load_hyperparams("ppo", hp_env_id or env_id)
    env_kwargs = dict(hp.get("env_kwargs") or {}) if hp_env_id is None else {}
    base: VecEnv
    if backend == "adapter":
        base = make_sb3_vec_env(env_id, n_envs, seed, env_kwargs)
    elif backend == "make_vec_env":
        base = make_vec_env(env_id, n_envs=n_envs, seed=seed,
                            env_kwargs={"render_mode": None, **env_kwargs})
    else:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    timer = _EnvTimer(base)
    kwargs = {k: v for k, v in hp.items() if k not in _RUN_KEYS}
    model = PPO(hp["policy"], wrap_for_training(timer, hp), seed=seed, verbose=0, device="cpu",
                **kwargs)
    timer.seconds = 0.0
    start = time.perf_counter()
    model.learn(total_timesteps=timesteps)
    elapsed = time.perf_counter() - start
    venv = model.get_env()
    if venv is not None:
        venv.close()
    return model.num_timesteps / elapsed, timer.seconds / elapsed


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="suspension/QuarterCar-v0")
    parser.add_argument("--n-envs", type=int, default=8)
    parser.add_argument("--timesteps", type=int, default=4096)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args(argv)
    runs: dict[tuple[str, str], list[tuple[float, float]]] = {
        (args.env, backend): [] for backend in BACKENDS}
    runs[(REFERENCE_ENV_ID, "make_vec_env")] = []
    for _ in range(args.repeats):
        for (env_id, backend), results in runs.items():
            hp_env = args.env if env_id == REFERENCE_ENV_ID else None
            results.append(ppo_steps_per_s(env_id, backend, args.n_envs, args.timesteps,
                                           hp_env_id=hp_env))
    for (env_id, backend), results in runs.items():
        rate, fraction = max(results)
        print(f"PPO on {env_id}, {args.n_envs} envs, {backend:>12}: {rate:6.0f} steps/s, "
              f"{fraction:.0%} of the time in the env (best of "
              f"{' '.join(f'{r:.0f}' for r, _ in results)} steps/s)")


if __name__ == "__main__":
    main()
