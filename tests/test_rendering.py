"""render(): frames of the declared shape that follow the vehicle, SB3 defaults, RecordVideo."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import suspension_env
from suspension_env.envs import rendering
from suspension_env.plants import quarter_car

FRAME_SHAPE = (round(rendering.FRAME_SIZE_IN[1] * rendering.FRAME_DPI),
               round(rendering.FRAME_SIZE_IN[0] * rendering.FRAME_DPI), 3)


@pytest.mark.parametrize("env_id", suspension_env.ENV_IDS)
def test_rgb_frames_have_the_declared_shape_and_change_as_the_vehicle_moves(env_id):
    env = gym.make(env_id, render_mode="rgb_array", road="bump", duration_s=2.0)
    env.reset(seed=0)
    assert env.metadata["render_fps"] == 100 and "rgb_array" in env.metadata["render_modes"]
    first = env.render()
    assert first.shape == FRAME_SHAPE and first.dtype == np.uint8
    rng = np.random.default_rng(0)
    for _ in range(60):
        env.step(rng.uniform(-1, 1, env.action_space.shape))
    later = env.render()
    assert later.shape == FRAME_SHAPE and (later != first).mean() > 0.01
    env.close()


def _captured_corners(env, monkeypatch):
    captured = {}
    monkeypatch.setattr(rendering.SideView, "draw",
                        lambda self, corners, t, endstop: captured.update(corners=corners))
    env.render()
    return captured["corners"]


def test_the_side_view_puts_the_masses_at_the_plants_own_positions(monkeypatch):
    # The quarter car's states are absolute heights: the view's chain road + tyre deflection
    # (+ stroke) must land on z_u and z_s.
    env = gym.make("suspension/QuarterCar-v0", render_mode="rgb_array", road="D")
    env.reset(seed=1)
    for _ in range(37):
        env.step(np.array([0.3]))
    [corner] = _captured_corners(env.unwrapped, monkeypatch)
    x = env.unwrapped.core.x[0]
    z_s, z_u = (x[quarter_car.STATES.index(n)] for n in ("z_s", "z_u"))
    assert corner.body_m == pytest.approx(z_u, abs=1e-12)
    assert corner.sprung_m == pytest.approx(z_s, abs=1e-12)
    assert corner.road_m == env.unwrapped.core.ep.road_disp_at_steps[0, 37, 0]
    assert corner.actuated and corner.text.startswith("f ")
    # The tractor: the front corner hangs on the rubber mount x1, the rear on the controlled x2.
    tractor = gym.make("suspension/TractorCabin-v0", render_mode="rgb_array", road="C")
    tractor.reset(seed=2)
    for _ in range(20):
        tractor.step(np.array([-0.5]))
    front, rear = _captured_corners(tractor.unwrapped, monkeypatch)
    x = tractor.unwrapped.core.x[0]
    assert front.sprung_m - front.body_m == pytest.approx(x[0], abs=1e-12)
    assert rear.sprung_m - rear.body_m == pytest.approx(x[1], abs=1e-12)
    assert not front.actuated and rear.actuated and "c " in rear.text


def test_render_modes_are_checked_and_a_modeless_render_warns():
    with pytest.raises(ValueError, match="render_mode must be None, 'human' or 'rgb_array'"):
        gym.make("suspension/QuarterCar-v0", render_mode="ansi")
    env = gym.make("suspension/QuarterCar-v0").unwrapped
    env.reset(seed=0)
    with pytest.warns(UserWarning, match="render_mode"):
        assert env.render() is None


def test_human_mode_steps_and_draws_on_a_non_interactive_backend():
    import matplotlib

    matplotlib.use("Agg")
    env = gym.make("suspension/QuarterCarSemiActive-v0", render_mode="human", duration_s=0.05)
    env.reset(seed=0)
    env.step(np.zeros(1))  # draws the frame into the (here invisible) window
    assert env.render() is None
    # render() returns None in human mode: the window's figure (private) is what was drawn.
    assert env.unwrapped._view._figure.axes[-1].lines  # the comfort trace was drawn
    env.close()


def test_sb3_make_vec_env_with_its_defaults_works():
    from stable_baselines3.common.env_util import make_vec_env

    venv = make_vec_env("suspension/QuarterCar-v0", n_envs=2, seed=0)  # asks for rgb_array
    obs = venv.reset()
    # SB3 seeds env i with seed + i: each row is that env's own first observation.
    for i in range(2):
        alone, _ = gym.make("suspension/QuarterCar-v0").reset(seed=i)
        np.testing.assert_array_equal(obs[i], alone)
    venv.step(np.zeros((2, 1)))
    venv.close()


def test_record_video_writes_a_file(tmp_path):
    pytest.importorskip("moviepy")
    env = gym.make("suspension/QuarterCar-v0", render_mode="rgb_array", duration_s=0.3)
    env = gym.wrappers.RecordVideo(env, str(tmp_path), episode_trigger=lambda i: True,
                                   disable_logger=True)
    env.reset(seed=0)
    done = False
    while not done:
        _, _, terminated, truncated, _ = env.step(np.zeros(1))
        done = terminated or truncated
    env.close()
    videos = list(tmp_path.glob("*.mp4"))
    assert videos and videos[0].stat().st_size > 1000
