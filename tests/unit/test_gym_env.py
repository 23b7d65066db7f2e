"""The Gymnasium Env passes Gymnasium's own checker and runs episodes to an end."""

from __future__ import annotations

import numpy as np
from gymnasium.utils.env_checker import check_env

from hybridnav.sim.gym_env import NavigationEnv


def test_env_passes_the_gymnasium_checker() -> None:
    env = NavigationEnv("worlds/static_4x4.yaml")
    check_env(env, skip_render_check=True)
    env.close()


def test_env_episode_ends_and_reset_is_seeded() -> None:
    env = NavigationEnv("worlds/dynamic_8x8.yaml")
    obs, info = env.reset(seed=3)
    assert obs.shape == (362,) and env.observation_space.contains(obs)
    first = obs.copy()
    for _ in range(1000):
        obs, _reward, terminated, truncated, info = env.step(np.array([0.5, 0.3]))
        if terminated or truncated:
            break
    assert terminated or truncated
    assert info["outcome"] in ("SUCCESS", "COLLISION", "TIMEOUT")
    again, _ = env.reset(seed=3)
    np.testing.assert_array_equal(first, again)
    env.close()


def test_scan_is_min_pooled_over_the_front_field_of_view() -> None:
    import math

    from hybridnav.task.observation import ObservationSpec, build_observation

    spec = ObservationSpec(fov_deg=180.0, sectors=90)
    ranges = np.full(360, np.inf)
    ranges[0] = 1.0  # straight ahead
    ranges[89] = 0.05  # 89 deg left: too close -> clipped to range_min
    ranges[180] = 0.5  # behind: outside the view
    ranges[271] = -np.inf  # 89 deg right, too close (REP-117)
    obs = build_observation(spec, ranges, math.radians(1), 20.0, -math.pi / 2)
    assert obs.shape == (92,)
    # sectors of two beams, from -90 deg (right) to +90 deg (left); beam 0 is in sector 45
    assert obs[45] == np.float32(1.0 / 3.5)
    assert obs[89] == obs[0] == np.float32(0.12 / 3.5)
    assert np.count_nonzero(obs[:90] < 1.0) == 3  # the beam behind is not seen
    assert obs[90] == 1.0 and obs[91] == -0.5
