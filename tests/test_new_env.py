"""A seventh env needs nothing but its own module: registration, suites, baselines, leaderboard.

Temporary modules (written under ``tmp_path``, imported from ``sys.path``) register through the
public route, :func:`suspension_env.register_env`: a variant of the semi-active quarter car (a
spring 20 % softer, its own suite), and a plant the package does not hold — a quarter car with a
seat and driver (3 DOF), its parameters, state-space model, observer signals, unseen speed and
suites declared in the module alone. Everything that iterates over the registered ids must then
offer them, from their declarations and controller specs alone, and nothing else is edited.
"""

from __future__ import annotations

import importlib
import json
import subprocess
import sys
import textwrap
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import suspension_env
from suspension_env import evaluation

NEW_ID = "test/SoftQuarterCarSemiActive-v0"
REPO = Path(__file__).resolve().parents[1]

MODULE = textwrap.dedent(f'''
    """A quarter car with a spring 20 % softer than Jeong et al. 2022's, semi-active damper."""

    import dataclasses

    from suspension_env.envs.definitions import QuarterCarSemiActiveDefinition
    from suspension_env.envs.quarter_car import (
        QuarterCarSemiActiveEnv,
        QuarterCarSemiActiveVectorEnv,
    )
    from suspension_env.plants.quarter_car import QuarterCarParams
    from suspension_env.registration import EnvDeclaration, ScenarioGrid

    SOFT = dataclasses.replace(QuarterCarParams(), k_s=0.8 * QuarterCarParams().k_s)


    class SoftDefinition(QuarterCarSemiActiveDefinition):
        env_id = "{NEW_ID}"


    class SoftEnv(QuarterCarSemiActiveEnv):
        definition_type = SoftDefinition


    class SoftVectorEnv(QuarterCarSemiActiveVectorEnv):
        definition_type = SoftDefinition


    ENV_SPECS = (
        EnvDeclaration(
            id="{NEW_ID}",
            entry_point=f"{{__name__}}:SoftEnv",
            vector_entry_point=f"{{__name__}}:SoftVectorEnv",
            suites=(ScenarioGrid(("B", "C"), (50.0,), seeds_per_cell=2),
                    ScenarioGrid(("bump",), (25.0,), seed_offset=100, duration_s=4.0)),
            kwargs={{"params": SOFT}}),
    )
''')


SEAT_ID = "test/SeatQuarterCar-v0"
SEAT_MODULE = textwrap.dedent(f'''
    """A quarter car with a seat and driver on the body (3 DOF), a semi-active suspension damper.

    Body and wheel: Jeong et al. 2022 Table 1 (the quarter car). Seat and driver (assumptions):
    80 kg on a cushion of 50 kN/m and 1 kN·s/m — a 4 Hz seat mode, damping ratio 0.25. The
    comfort output ``acc`` is the driver's vertical acceleration.
    """

    from dataclasses import dataclass
    from types import MappingProxyType

    import numpy as np

    from suspension_env.envs.definitions import QuarterCarSemiActiveDefinition
    from suspension_env.envs.batched_plant import LinearBatchedPlant
    from suspension_env.envs.quarter_car import (
        QuarterCarSemiActiveEnv,
        QuarterCarSemiActiveVectorEnv,
    )
    from suspension_env.registration import EnvDeclaration, ScenarioGrid

    STATES = ("z_s", "z_u", "z_p", "vel_s", "vel_u", "vel_p")
    INPUTS = ("u", "z_r")
    OUTPUTS = ("acc", "stroke", "tire_defl", "stroke_rate", "vel_s", "vel_u")


    @dataclass(frozen=True)
    class SeatQuarterCarParams:
        m_q: float = 487.5  # body (kg)
        m_u: float = 62.0  # wheel (kg)
        m_p: float = 80.0  # seat and driver (kg)
        k_s: float = 35_000.0  # suspension spring (N/m)
        b_s: float = 3_500.0  # suspension damper (N·s/m); the semi-active damper replaces it
        k_t: float = 391_961.0  # tyre (N/m)
        k_p: float = 50_000.0  # seat cushion (N/m)
        c_p: float = 1_000.0  # seat damping (N·s/m)


    def state_matrices(p, controlled):
        b = 0.0 if controlled else p.b_s
        m = np.array([p.m_q, p.m_u, p.m_p])
        # stiffness and damping between the masses (body–wheel, body–seat), tyre to the road
        K = np.array([[p.k_s + p.k_p, -p.k_s, -p.k_p], [-p.k_s, p.k_s + p.k_t, 0.0],
                      [-p.k_p, 0.0, p.k_p]])
        C = np.array([[b + p.c_p, -b, -p.c_p], [-b, b, 0.0], [-p.c_p, 0.0, p.c_p]])
        A = np.block([[np.zeros((3, 3)), np.eye(3)], [-K / m[:, None], -C / m[:, None]]])
        B = np.array([[0.0], [0.0], [0.0], [1.0 / p.m_q], [-1.0 / p.m_u], [0.0]])
        L = np.array([[0.0], [0.0], [0.0], [0.0], [p.k_t / p.m_u], [0.0]])
        e = np.eye(6)
        rows = {{"acc": (A[5], 0.0, 0.0), "stroke": (e[0] - e[1], 0.0, 0.0),
                "tire_defl": (e[1], 0.0, -1.0), "stroke_rate": (e[3] - e[4], 0.0, 0.0),
                "vel_s": (e[3], 0.0, 0.0), "vel_u": (e[4], 0.0, 0.0)}}
        return {{"A": A, "B": B, "L": L, "C": np.vstack([rows[n][0] for n in OUTPUTS]),
                "D_u": np.array([[rows[n][1]] for n in OUTPUTS]),
                "D_r": np.array([[rows[n][2]] for n in OUTPUTS])}}


    class SeatQuarterCarDefinition(QuarterCarSemiActiveDefinition):
        env_id = "{SEAT_ID}"
        plant_name = "seat_quarter_car"
        params_type = SeatQuarterCarParams
        reference_name = "the passive damper b_s"
        velocity_signals = MappingProxyType({{"sprung": ((1.0, "output", ("vel_s",)),),
                                             "unsprung": ((1.0, "output", ("vel_u",)),)}})

        def _matrices(self, hardware, params=None):
            return state_matrices(params or self.params, hardware == "controlled")

        def make_plant(self, hardware, params=None):
            return LinearBatchedPlant(
                self._matrices(hardware, params), OUTPUTS,
                {{"acc": ["acc"], "stroke": ["stroke"], "stroke_rate": ["stroke_rate"],
                 "tire_defl": ["tire_defl"]}}, STATES, "displacement", self.config.physics_dt)

        def linear_model(self):
            import control

            m = self._matrices("controlled")
            return control.ss(m["A"], np.hstack([m["B"], m["L"]]), m["C"],
                              np.hstack([m["D_u"], m["D_r"]]), states=list(STATES),
                              inputs=list(INPUTS), outputs=list(OUTPUTS), name="seat_quarter_car")

        def static_tire_loads(self):
            p = self.params
            return np.array([(p.m_q + p.m_u + p.m_p) * 9.80665])


    class SeatEnv(QuarterCarSemiActiveEnv):
        definition_type = SeatQuarterCarDefinition


    class SeatVectorEnv(QuarterCarSemiActiveVectorEnv):
        definition_type = SeatQuarterCarDefinition


    ENV_SPECS = (
        EnvDeclaration(
            id="{SEAT_ID}",
            entry_point=f"{{__name__}}:SeatEnv",
            vector_entry_point=f"{{__name__}}:SeatVectorEnv",
            suites=(ScenarioGrid(("B", "C"), (50.0,), seeds_per_cell=2),),
            unseen_speed_kmh=100.0),
    )
''')

def _tree_state() -> str:
    """Every tracked file's content hash and every untracked file outside ``tmp_path``."""
    out = subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"], cwd=REPO,
                         capture_output=True, text=True, check=True).stdout
    diff = subprocess.run(["git", "diff", "HEAD"], cwd=REPO, capture_output=True, text=True,
                          check=True).stdout
    return out + diff


def _registered(tmp_path, monkeypatch, name: str, text: str):
    """The module ``text`` as ``tmp_path/<name>.py``, its one env registered publicly; removed
    again afterwards, and nothing outside ``tmp_path`` edited."""
    before = _tree_state()
    (tmp_path / f"{name}.py").write_text(text)
    monkeypatch.syspath_prepend(str(tmp_path))
    module = importlib.import_module(name)
    (declaration,) = module.ENV_SPECS
    suspension_env.register_env(declaration)
    try:
        yield module
    finally:
        suspension_env.unregister_env(declaration.id)
        sys.modules.pop(name, None)
        assert _tree_state() == before  # nothing outside the temporary module was edited


@pytest.fixture()
def soft_env(tmp_path, monkeypatch):
    yield from _registered(tmp_path, monkeypatch, "soft_quarter_car", MODULE)


@pytest.fixture()
def seat_env(tmp_path, monkeypatch):
    yield from _registered(tmp_path, monkeypatch, "seat_quarter_car", SEAT_MODULE)


def test_a_seventh_env_is_its_own_module(soft_env):
    import agents.leaderboard
    import baselines

    assert NEW_ID in suspension_env.ENV_IDS
    assert suspension_env.ENV_IDS[:6] == tuple(
        d.id for m in ("tractor_cabin", "macpherson_strut", "quarter_car", "full_car")
        for d in importlib.import_module(f"suspension_env.envs.{m}").ENV_SPECS)

    # gym.make steps it, with the declared default parameters (the softer spring).
    env = gym.make(NEW_ID, duration_s=0.1)
    obs, _ = env.reset(seed=0)
    obs, reward, *_ = env.step(env.action_space.sample())
    assert np.all(np.isfinite(obs)) and np.isfinite(reward)
    spec = suspension_env.controller_spec(env)
    assert spec.env_id == NEW_ID and spec.params.k_s == pytest.approx(0.8 * 35_000.0)
    vec = gym.make_vec(NEW_ID, num_envs=2, vectorization_mode="vector_entry_point",
                       duration_s=0.1)
    vec.reset(seed=0)
    vec.step(np.zeros((2, 1)))

    # Its suites are the declared blocks (seeds from the suite starts, as every env's).
    test = evaluation.get_suite(NEW_ID, "test")
    assert [(s.road, s.speed_kmh, s.seed, s.duration_s) for s in test.scenarios] == [
        ("B", 50.0, 10_000, 10.0), ("B", 50.0, 10_001, 10.0), ("C", 50.0, 10_002, 10.0),
        ("C", 50.0, 10_003, 10.0), ("bump", 25.0, 10_100, 4.0)]
    assert evaluation.get_suite(NEW_ID, "validation").scenarios[0].seed == 50_000
    smoke = evaluation.get_suite(NEW_ID, "smoke")
    assert [(s.road, s.speed_kmh, s.seed, s.duration_s) for s in smoke.scenarios] == [
        ("C", 50.0, 90_000, 2.0)]

    # The baselines that apply follow from its spec: the semi-active quarter car's family,
    # not the active car's passive or LQ designs, nor another paper's tuned controllers.
    shipped = "suspension/QuarterCarSemiActive-v0"
    for observation in ("sensors", "state"):
        for mode in (None, "damping", "force"):
            assert baselines.available(NEW_ID, observation, mode) == baselines.available(
                shipped, observation, mode)
    offered = baselines.available(NEW_ID)
    assert {"constant", "skyhook", "skyhook_on_off", "groundhook", "hybrid"} <= set(offered)
    assert "passive" not in offered and not any(n.startswith("LQ") for n in offered)

    rows = agents.leaderboard.run([NEW_ID], "smoke", progress=False)
    assert {r["controller"] for r in rows} == set(offered) | {
        f"{n} (state)" for n in baselines.available(NEW_ID, "state") if n not in offered}
    assert all(r["env_id"] == NEW_ID and r["suite"] == "smoke" and r["scenarios"] == 1
               for r in rows)
    assert all(r["kind"] == "baseline" for r in rows)  # no trained agent of this env
    assert sorted(r["rank"] for r in rows if r["admissible"]) == list(
        range(1, sum(r["admissible"] for r in rows) + 1))
    json.dumps(rows)


def test_a_new_plant_is_its_own_module(seat_env):
    """A 3-DOF plant the package does not hold: made, checked, observed, ranked, shifted."""
    import control
    from gymnasium.utils.env_checker import check_env

    import agents.generalisation
    import agents.leaderboard
    import baselines
    from baselines.observers import velocity_rows

    env = gym.make(SEAT_ID)
    check_env(env.unwrapped, skip_render_check=True)
    spec = suspension_env.controller_spec(env)
    assert spec.plant == "seat_quarter_car" and spec.state_names[:6] == seat_env.STATES

    # The env's model is the seat car's: an independent assembly, M ẍ + C ẋ + K x = F.
    p = seat_env.SeatQuarterCarParams()
    M = np.diag([p.m_q, p.m_u, p.m_p])
    K = np.array([[p.k_s + p.k_p, -p.k_s, -p.k_p], [-p.k_s, p.k_s + p.k_t, 0.0],
                  [-p.k_p, 0.0, p.k_p]])
    C = np.array([[p.c_p, 0.0, -p.c_p], [0.0, 0.0, 0.0], [-p.c_p, 0.0, p.c_p]])  # b_s replaced
    A = np.block([[np.zeros((3, 3)), np.eye(3)],
                  [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    assert np.allclose(spec.linear_model.A, A, rtol=1e-12)
    seat_mode = np.sqrt(p.k_p / p.m_p) / (2 * np.pi)  # ≈ 4 Hz, the undamped seat alone
    modes = np.abs(control.poles(control.ss(A, np.zeros((6, 1)), np.eye(6), 0))) / (2 * np.pi)
    assert np.min(np.abs(modes - seat_mode)) < 0.5  # the seat's mode is among the plant's

    # Single = vector env, bit for bit; the observer's body velocity is the state's.
    vec = gym.make_vec(SEAT_ID, num_envs=2, vectorization_mode="vector_entry_point")
    obs, _ = env.reset(seed=3)
    vobs, _ = vec.reset(seed=[3, 4])
    rng = np.random.default_rng(0)
    for _ in range(20):
        a = rng.uniform(-1, 1, (1,)).astype(np.float32)
        obs, *_ = env.step(a)
        vobs, *_ = vec.step(np.stack([a, a]))
        np.testing.assert_array_equal(vobs[0], obs)
    state_env = gym.make(SEAT_ID, observation="state")
    x, _ = state_env.reset(seed=0)
    for _ in range(30):
        x, *_ = state_env.step(np.array([0.3], dtype=np.float32))
    rows = velocity_rows(state_env)
    assert rows.sprung @ x[:6] == pytest.approx(x[3]) and rows.rate @ x[:6] == pytest.approx(
        x[3] - x[4])

    # The semi-active laws apply from its spec; the leaderboard ranks them on its suite.
    offered = baselines.available(SEAT_ID)
    assert {"constant", "skyhook", "groundhook"} <= set(offered)
    rows = agents.leaderboard.run([SEAT_ID], "smoke", progress=False)
    assert {r["controller"] for r in rows} >= set(offered) and all(
        r["env_id"] == SEAT_ID for r in rows)
    assert sorted(r["rank"] for r in rows) == list(range(1, len(rows) + 1))
    suite, _ = agents.generalisation.shifted(SEAT_ID, "test", "unseen_speed")
    assert {s.speed_kmh for s in suite.scenarios} == {100.0}


def test_the_registration_is_removed_again(soft_env):
    suspension_env.unregister_env(NEW_ID)
    try:
        assert NEW_ID not in suspension_env.ENV_IDS and NEW_ID not in gym.registry
        with pytest.raises(ValueError, match="env_id must be one of"):
            evaluation.get_suite(NEW_ID, "smoke")
    finally:
        suspension_env.register_env(soft_env.ENV_SPECS[0])  # the fixture removes it


def test_declarations_are_checked_with_the_accepted_values():
    from suspension_env import EnvDeclaration, ScenarioGrid

    with pytest.raises(ValueError, match="registered already"):
        suspension_env.register_env(EnvDeclaration(
            id="suspension/QuarterCar-v0", entry_point="x:Y", suites=()))
    with pytest.raises(ValueError, match=r"ScenarioGrid\.roads must be a non-empty tuple"):
        ScenarioGrid((), (40.0,))
    with pytest.raises(ValueError, match="seeds_per_cell must be an integer >= 1"):
        ScenarioGrid(("A",), (40.0,), seeds_per_cell=0)
    with pytest.raises(ValueError, match="'module:Class'"):
        EnvDeclaration(id="test/X-v0", entry_point="no_colon")
    with pytest.raises(ValueError, match="namespaced id"):
        EnvDeclaration(id="X-v0", entry_point="x:Y")


def test_an_env_without_suites_is_refused_by_name():
    decl = suspension_env.EnvDeclaration(
        id="test/NoSuites-v0", entry_point="suspension_env.envs.quarter_car:QuarterCarEnv")
    suspension_env.register_env(decl)
    try:
        with pytest.raises(ValueError, match=r"test/NoSuites-v0.*declares no evaluation suites"):
            evaluation.get_suite("test/NoSuites-v0", "test")
    finally:
        suspension_env.unregister_env("test/NoSuites-v0")
    with pytest.raises(ValueError, match="env_id must be one of"):
        evaluation.get_suite("suspension/Unknown-v0")
