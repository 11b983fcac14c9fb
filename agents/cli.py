"""``suspension-bench``: the project's command line (``reproduce``, ``train``, ``leaderboard``,
``generalisation``, ``sweep``, ``export-zoo``).

Subcommands import what they need when they run, so ``suspension-bench --help`` is quick and
needs no torch.
"""

from __future__ import annotations

import argparse
import signal
import sys
import threading
from collections.abc import Sequence
from pathlib import Path
from types import FrameType

from suspension_env.results_io import OutputError, check_writable


def _reproduce(args: argparse.Namespace, parser: argparse.ArgumentParser) -> None:
    from baselines import reproduce

    unknown = [s for s in args.sections or () if s not in reproduce.SECTIONS]
    if unknown:
        parser.error(f"--sections: unknown {unknown}; valid values: "
                     f"{', '.join(reproduce.SECTIONS)}")
    try:
        check_writable(args.out, "--out", folder=True)
        if args.json is not None:
            check_writable(args.json, "--json", folder=False)
    except OutputError as error:
        parser.error(str(error))
    budget = reproduce.QUICK if args.quick else reproduce.FULL
    rows = reproduce.reproduce(args.sections, budget, progress=True)
    written = reproduce.write_report(rows, args.out, args.json)
    print(reproduce.markdown(rows))
    print("wrote:\n" + "\n".join(f"  {p}" for p in written))


def _train(args: argparse.Namespace, parser: argparse.ArgumentParser) -> None:
    from agents import training
    from agents.constrained import parse_gains

    try:  # usage errors before any training: the env, the overrides, a finished run
        gains = parse_gains(args.lagrangian or ()) or None
        training.plan_run(args.algo, args.env_id, args.seed, args.out, args.params or (),
                          args.force, args.cost_limit, gains)
    except (ValueError, FileExistsError) as error:
        parser.error(str(error))
    try:  # the run's name is claimed before training: another run of it is refused
        run_dir = training.train(args.algo, args.env_id, timesteps=args.timesteps,
                                 seed=args.seed, n_envs=args.n_envs, out=args.out,
                                 progress_bar=not args.no_progress,
                                 evaluations=args.evaluations, suite=args.selection_suite,
                                 torch_threads=args.torch_threads, params=args.params or (),
                                 tensorboard_log=args.tensorboard_log, verbose=args.verbose,
                                 force=args.force, cost_limit=args.cost_limit,
                                 lagrangian=gains)
    except (OutputError, FileExistsError) as error:
        parser.error(str(error))
    print(f"wrote {run_dir}")


def _check_ranking_args(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """Usage errors, before any evaluation runs, for the env ids, baseline names, shifts, own
    controllers, run folders, PyTorch threads and output paths of ``leaderboard`` and
    ``generalisation``."""
    import baselines
    import suspension_env
    from suspension_env.shifts import SHIFTS

    for flag, given, valid in (("--env", args.env, suspension_env.ENV_IDS),
                               ("--controllers", args.controllers, baselines.REGISTRY),
                               ("--shifts", getattr(args, "shifts", None), SHIFTS)):
        unknown = [v for v in given or () if v not in valid]
        if unknown:
            parser.error(f"{flag}: unknown {unknown}; valid values: {', '.join(valid)}")
    for path in getattr(args, "run", None) or ():
        _check_run_arg(parser, path, args.env or suspension_env.ENV_IDS)
    if args.torch_threads < 1:
        parser.error(f"--torch-threads must be an integer >= 1, got {args.torch_threads}")
    if getattr(args, "controller", None):
        from agents.leaderboard import user_entry

        for spec in args.controller:
            try:
                user_entry(spec)
            except ValueError as error:
                parser.error(str(error))
    try:
        check_writable(args.out, "--out", folder=True)
        if getattr(args, "json", None) is not None:
            check_writable(args.json, "--json", folder=False)
    except OutputError as error:
        parser.error(str(error))


def _check_run_arg(parser: argparse.ArgumentParser, path: Path, ranked: Sequence[str]) -> None:
    """A usage error unless ``--run path`` is a loadable run trained on one of ``ranked``."""
    from agents.run_folder import check_run, read_run

    try:
        run = read_run(path)
        check_run(run)
    except (FileNotFoundError, ValueError) as error:
        parser.error(f"--run: {error}")
    if run.env_id not in ranked:
        parser.error(f"--run: {path} was trained on {run.env_id}, not among the envs ranked "
                     f"({', '.join(ranked)})")


def _leaderboard(args: argparse.Namespace, parser: argparse.ArgumentParser) -> None:
    from agents import leaderboard

    _limit_torch_threads(args.torch_threads)
    try:  # OutputError comes from claiming --out, before any evaluation
        leaderboard.main(args.env, args.suite, args.controllers, args.controller or [],
                         args.out, args.json, args.run or (), force=args.force)
    except OutputError as error:
        parser.error(str(error))


def _sweep(args: argparse.Namespace, parser: argparse.ArgumentParser) -> None:
    try:
        import ray  # noqa: F401
    except ImportError:
        parser.error('sweep needs Ray Tune: pip install "suspension-env[ray]"')
    from agents import sweep

    try:  # usage errors before Ray starts: the grid, every trial's overrides and folder
        grid = sweep.parse_grid(args.grid or ())
        check_writable(args.out, "--out", folder=True)
        sweep.plan(args.algo, args.env_id, args.seeds, grid, args.out.resolve(), args.force)
        from agents.training import check_counts

        check_counts({"--timesteps": args.timesteps, "--n-envs": args.n_envs,
                      "--evaluations": args.evaluations})
        if args.cpus_per_trial <= 0:
            raise ValueError(f"--cpus-per-trial must be > 0, got {args.cpus_per_trial}")
    except (ValueError, FileExistsError) as error:
        parser.error(str(error))
    rows = sweep.sweep(args.algo, args.env_id, seeds=args.seeds, grid=grid, out=args.out,
                       timesteps=args.timesteps, n_envs=args.n_envs,
                       evaluations=args.evaluations, suite=args.selection_suite,
                       address=args.address, cpus_per_trial=args.cpus_per_trial,
                       force=args.force, verbose=args.verbose)
    for row in rows:
        score = (f"a_w {row['a_w']:.4f} m/s², {row['endstop_contacts']} end-stop contacts"
                 if "a_w" in row else row["status"])
        print(f"trial {row['trial']} (seed {row['seed']}): {score}  {row['run_dir']}")
    print(f"wrote {args.out / 'sweep.csv'} and {args.out / 'sweep.json'}")


def _export_zoo(args: argparse.Namespace, parser: argparse.ArgumentParser) -> None:
    from agents import run_folder, zoo

    try:
        run = run_folder.read_run(args.run_dir)
        if run.layout != "suspension-bench":
            parser.error(f"{args.run_dir} is already an rl-baselines3-zoo run")
        run_folder.check_run(run)
        check_writable(args.out, "--out", folder=True)
    except (FileNotFoundError, ValueError) as error:  # ValueError: RunFolderError, OutputError
        parser.error(str(error))
    print(f"wrote {zoo.export_run(args.run_dir, args.out)}")


def _generalisation(args: argparse.Namespace, parser: argparse.ArgumentParser) -> None:
    from agents import generalisation

    _limit_torch_threads(args.torch_threads)
    try:  # OutputError comes from claiming --out, before any evaluation
        generalisation.main(args.env, args.suite, args.shifts, args.controllers, args.out,
                            force=args.force)
    except OutputError as error:
        parser.error(str(error))


_FORCE_OUT = ("write into --out even if it holds files the tools did not write (they are "
              "kept; default: refuse)")


def _add_run_arguments(parser: argparse.ArgumentParser, what: str) -> None:
    """The arguments ``train`` and ``sweep`` share: what to train, how long, how it is scored."""
    parser.add_argument("algo", choices=("ppo", "sac"))
    parser.add_argument("env_id")
    parser.add_argument("--timesteps", type=int, help="default: the YAML's n_timesteps")
    parser.add_argument("--n-envs", type=int, help="default: the YAML's n_envs")
    parser.add_argument("--evaluations", type=int, default=10,
                        help=f"times the policy of {what} is scored on the selection suite; "
                        "the best is kept (default 10)")
    parser.add_argument("--selection-suite", default="validation",
                        choices=("validation", "smoke"),
                        help="suite the policy is scored and selected on (default: validation; "
                        "smoke: quick checks)")
    parser.add_argument("--force", action="store_true",
                        help="replace a finished run of the same name (default: refuse)")


def _add_torch_threads(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--torch-threads", type=int, default=1,
                        help="PyTorch intra-op threads (default 1: the agents' small MLPs run "
                        "no faster on more, and on a busy machine much slower)")


def _limit_torch_threads(threads: int) -> None:
    """Bound PyTorch's intra-op threads for the agents' inference (without the rl extra
    there are no agents to run, and nothing to bound)."""
    try:
        import torch
    except ImportError:
        return
    torch.set_num_threads(threads)


def main(argv: list[str] | None = None) -> None:
    import suspension_env

    parser = argparse.ArgumentParser(prog="suspension-bench",
                                     description="The suspension-env benchmark: reproduce the "
                                     "papers, train agents, rank controllers.")
    parser.add_argument("--version", action="version",
                        version=f"%(prog)s {suspension_env.__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("reproduce", help="rebuild the three papers' tables next to the "
                         "published values (Markdown, JSON, PNG)")
    rep.add_argument("--json", type=Path, help="also write the flat JSON here")
    rep.add_argument("--out", type=Path, default=Path("reproduction"),
                     help="output folder (default: ./reproduction)")
    rep.add_argument("--quick", action="store_true",
                     help="short records and fewer seeds (a smoke run, for CI)")
    rep.add_argument("--sections", nargs="+", metavar="SECTION",
                     help="only these sections (default: all)")
    rep.set_defaults(func=_reproduce)
    tr = sub.add_parser("train", help="train PPO or SAC on an env (agents/hyperparams/*.yml)")
    _add_run_arguments(tr, "a run")
    tr.add_argument("--seed", type=int, default=0)
    tr.add_argument("--out", type=Path, default=Path("runs"))
    tr.add_argument("--no-progress", action="store_true", help="no progress bar")
    _add_torch_threads(tr)
    tr.add_argument("--params", nargs="+", metavar="KEY:VALUE",
                    help="override the YAML's hyperparameters, values in YAML "
                    "(rl-zoo3's -params), e.g. learning_rate:0.001 'policy_kwargs:{net_arch: "
                    "[32, 32]}'; the run folder's name then carries their digest")
    tr.add_argument("--cost-limit", type=float, metavar="X",
                    help="constrain the expected episode sum of info['cost'] (end-stop "
                    "contacts) to X >= 0: PID-Lagrangian PPO/SAC (Stooke et al., ICML 2020); "
                    "default: the YAML's cost_limit, else unconstrained")
    tr.add_argument("--lagrangian", nargs="+", metavar="KEY:VALUE",
                    help="the multiplier's settings, merged into the YAML's lagrangian: kp, "
                    "ki, kd (PID gains, >= 0; default 1, 1, 0), lambda_init (>= 0, default 0), "
                    "lambda_max (> 0, default 1000); needs a cost limit")
    tr.add_argument("--tensorboard-log", type=Path,
                    help="SB3's TensorBoard log folder (needs the tensorboard package)")
    tr.add_argument("--verbose", type=int, default=1, choices=(0, 1, 2),
                    help="0 silent, 1 each validation score (default), 2 also SB3's logs")
    tr.set_defaults(func=_train)
    board = sub.add_parser("leaderboard", help="rank every applicable controller of every env "
                           "on a frozen suite (Markdown, JSON, CSV, PNG)")
    board.add_argument("--env", nargs="+", metavar="ID", help="env ids (default: all)")
    board.add_argument("--suite", default="test", choices=("test", "validation", "smoke"))
    board.add_argument("--controllers", nargs="+", metavar="NAME",
                       help="only these registered baselines (default: all that apply)")
    board.add_argument("--controller", action="append", metavar="MODULE:ATTRIBUTE",
                       help="add your own policy (an object with predict(), or a callable "
                       "building one from the env); repeatable")
    board.add_argument("--run", action="append", type=Path, metavar="RUN_DIR",
                       help="add a trained run folder (suspension-bench train's, or an "
                       "rl-baselines3-zoo run logs/<algo>/<env name>_<n>), ranked on its own "
                       "env; repeatable")
    board.add_argument("--out", type=Path, default=Path("leaderboard"))
    board.add_argument("--json", type=Path, help="also write the JSON rows here")
    _add_torch_threads(board)
    board.add_argument("--force", action="store_true", help=_FORCE_OUT)
    board.set_defaults(func=_leaderboard)
    gen = sub.add_parser("generalisation", help="the shipped agents and the baselines on "
                         "shifted suites (unseen speed, rougher road, double sensor noise, "
                         "±10 %% parameters): agent a_w over the best classical a_w")
    gen.add_argument("--env", nargs="+", metavar="ID", help="env ids (default: all)")
    gen.add_argument("--suite", default="test", choices=("test", "validation", "smoke"))
    gen.add_argument("--shifts", nargs="+", metavar="SHIFT",
                     help="among nominal, unseen_speed, rougher_road, double_sensor_noise, "
                     "parameters_10pct (default: all)")
    gen.add_argument("--controllers", nargs="+", metavar="NAME",
                     help="only these registered baselines (default: all that apply)")
    gen.add_argument("--out", type=Path, default=Path("generalisation"))
    _add_torch_threads(gen)
    gen.add_argument("--force", action="store_true", help=_FORCE_OUT)
    gen.set_defaults(func=_generalisation)
    sw = sub.add_parser("sweep", help="seeds × a hyperparameter grid of train on Ray Tune "
                        "(local Ray, or a cluster with --address); one results table")
    _add_run_arguments(sw, "each trial (each scoring reported to Tune)")
    sw.add_argument("--seeds", type=int, nargs="+", default=[0], help="default: 0")
    sw.add_argument("--grid", nargs="+", metavar="KEY:[V1,V2,...]",
                    help="values to try per hyperparameter, in YAML, e.g. "
                    "'learning_rate:[0.0003, 0.001]' (default: none, seeds only)")
    sw.add_argument("--out", type=Path, default=Path("sweeps"),
                    help="run folders, Tune's files and sweep.csv/.json (default: ./sweeps; on "
                    "a cluster, a folder every node writes)")
    sw.add_argument("--address", help="an existing Ray cluster (default: a local Ray)")
    sw.add_argument("--cpus-per-trial", type=float, default=1.0, help="default 1")
    sw.add_argument("--verbose", type=int, default=1, choices=(0, 1, 2),
                    help="Tune's progress output: 0 none, 1 a table (default), 2 everything")
    sw.set_defaults(func=_sweep)
    exp = sub.add_parser("export-zoo", help="write a suspension-bench train run in "
                         "rl-baselines3-zoo's layout, for python -m rl_zoo3.enjoy")
    exp.add_argument("run_dir", type=Path, help="the run folder, e.g. "
                     "agents/trained/ppo/QuarterCar-v0/seed0")
    exp.add_argument("--out", type=Path, default=Path("logs"),
                     help="zoo's log folder (default: ./logs); the run goes to "
                     "<out>/<algo>/<env name>_<next n>")
    exp.set_defaults(func=_export_zoo)
    args = parser.parse_args(argv)
    if args.func in (_leaderboard, _generalisation):
        _check_ranking_args(sub.choices[args.command], args)
    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _interrupt) if main_thread else None
    try:
        args.func(args, sub.choices[args.command])
    except KeyboardInterrupt as interrupt:
        code = 128 + (interrupt.args[0] if interrupt.args else signal.SIGINT)
        print(f"{parser.prog}: interrupted by signal {code - 128}; its partial outputs are "
              "removed", file=sys.stderr)
        raise SystemExit(code) from None
    finally:
        if main_thread:
            signal.signal(signal.SIGTERM, previous)


class Terminated(KeyboardInterrupt):
    """SIGTERM, handled as SIGINT is: every partial output is removed on the way out.

    A type of its own because CPython exits by SIGINT, whatever exit code follows, once a plain
    ``KeyboardInterrupt`` has left a code string being ``exec``-ed (a dataclass or a compiled
    function being built when the signal came): the run then ended with -2, not 143."""


def _interrupt(signum: int, frame: FrameType | None) -> None:
    """SIGTERM (what ``timeout`` and job schedulers send) as SIGINT (:class:`Terminated`)."""
    raise Terminated(signum)


if __name__ == "__main__":
    main()
