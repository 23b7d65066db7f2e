"""The Gymnasium Env passes Gymnasium's own checker and runs episodes to an end."""

from __future__ import annotations

import numpy as np
from gymnasium.utils.env_checker import check_env

from hybridnav.gym_env import NavigationEnv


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
