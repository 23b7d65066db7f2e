"""The Gymnasium Env passes Gymnasium's own checker and runs episodes to an end; the hybrid
ids plan, and Stable-Baselines3 trains on them."""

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
        obs, _reward, terminated, truncated, info = env.step(np.array([0.5, 0.15]))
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


def test_hybrid_id_passes_the_checker_and_its_subgoals_follow_a_plan() -> None:
    import gymnasium as gym

    import hybridnav.learning.gym_ids  # noqa: F401

    env = gym.make("hybridnav/Dynamic8x8Hybrid-v0")
    check_env(env.unwrapped, skip_render_check=True)
    obs, info = env.reset(seed=1000)
    assert env.observation_space.contains(obs) and info["planning"]["calls"] == 1
    goal = env.unwrapped.engine.scenario.goal
    start = env.unwrapped.engine.last.pose
    sub = info["subgoal"]
    # dynamic_8x8's sub-goals lie on the plan, at most the default preset's 3 m lookahead away
    assert np.hypot(sub[0] - start.x, sub[1] - start.y) <= 3.0 + 1e-6
    assert np.hypot(goal[0] - start.x, goal[1] - start.y) > 3.0 and tuple(sub) != tuple(goal)
    env.close()


def test_a_shipped_policy_runs_in_the_env_and_the_evaluation_counts_it() -> None:
    import gymnasium as gym

    import hybridnav.learning.gym_ids  # noqa: F401
    from hybridnav.evaluation.gym_evaluation import evaluate_in_env
    from hybridnav.learning.policy import load_policy

    policy = load_policy("models/td3_rrt_default.pt")
    env = gym.make("hybridnav/Dynamic8x8Hybrid-v0")
    out = evaluate_in_env(env, policy.act, episodes=2, scenario_seed=1000)
    assert [e["outcome"] for e in out["episodes"]] != [] and len(out["episodes"]) == 2
    assert sum(v["count"] for v in out["summary"].values()) == 2
    # the episode ends the way through ROS: episode 1 of seed 1000 reaches its goal there
    assert out["episodes"][1]["outcome"] == "SUCCESS"
    env.close()


def test_stable_baselines3_td3_trains_on_the_hybrid_id() -> None:
    import gymnasium as gym
    from stable_baselines3 import TD3

    import hybridnav.learning.gym_ids  # noqa: F401

    env = gym.make("hybridnav/Dynamic8x8Hybrid-v0")
    model = TD3("MlpPolicy", env, learning_starts=100, buffer_size=1000, seed=0, device="cpu")
    model.learn(total_timesteps=300)
    assert model.num_timesteps == 300 and model.replay_buffer.size() == 300
    action, _ = model.predict(env.reset(seed=1000)[0], deterministic=True)
    assert env.action_space.contains(action)
    env.close()


def test_the_chain_holds_sub_goals_back_from_movers_paths_only_when_asked() -> None:
    """dynamic_8x8's cylinders cross the route: with a mover horizon the chain's own tracker
    holds some sub-goals back; without one, none."""
    from hybridnav.planning.planning_chain import ChainConfig
    from hybridnav.sim.go_to_goal import go_to_goal
    from hybridnav.task.actions import from_command

    held = {}
    for horizon in (0.0, 2.0):
        env = NavigationEnv("worlds/dynamic_8x8.yaml", planner="rrt",
                            chain=ChainConfig(mover_horizon=horizon))  # fmt: skip
        total = 0
        for seed in range(3):
            env.reset(seed=seed)
            for _ in range(400):
                pose = env.engine.last.pose
                cmd = go_to_goal(pose.x, pose.y, pose.yaw, *env.target)
                *_, terminated, truncated, _ = env.step(from_command(*cmd))
                if terminated or truncated:
                    break
            total += env.chain.stats.held_back
        held[horizon] = total
        env.close()
    assert held[0.0] == 0 and held[2.0] > 0, held
