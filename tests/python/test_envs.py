"""The Gymnasium contract of auvsim.envs and VectorEnv = n single envs."""
import numpy as np
import pytest

import auvsim
from auvsim import envs
from conftest import STATIC_C

FREE = {"obstacles": [], "controller.kind": "open_loop", "controller.schedule": [], "expect": {}}


def check_step_types(env, out):
    obs, reward, terminated, truncated, info = out
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float32
    assert env.observation_space.contains(obs)
    assert isinstance(reward, float) and np.isfinite(reward)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict)


@pytest.mark.parametrize("env_id", ["avoid-static-c", "avoid-dynamic-s1", "avoid-3d-c", "track-spiral"])
def test_reset_and_step_follow_the_contract(env_id):
    env = envs.make(env_id)
    obs, info = env.reset(seed=1)
    assert obs.shape == env.observation_space.shape and env.observation_space.contains(obs)
    assert isinstance(info, dict) and "episode_seed" in info
    assert env.action_space.shape == (env.world.num_inputs,)
    env.action_space.seed(0)
    for _ in range(3):
        action = env.action_space.sample()
        assert env.action_space.contains(action)
        check_step_types(env, env.step(action))


def test_spaces_are_box_like():
    env = envs.make("avoid-static-c")
    for space in (env.observation_space, env.action_space):
        assert hasattr(space, "shape") and hasattr(space, "dtype")
        assert space.low.shape == space.shape and space.high.shape == space.shape
    assert list(env.action_space.high) == pytest.approx([4.4, 0.5235988, 0.2374])


def test_observation_layout_is_as_documented():
    env = envs.make("avoid-static-c")
    obs, _ = env.reset(seed=0)
    state = env.sim.measured_state
    assert obs[0:6] == pytest.approx(state[6:12], abs=1e-6)
    assert obs[12] == pytest.approx(np.linalg.norm([49, 40, 5] - state[0:3]), rel=1e-6)
    # nearest first: Obs. 4 at (14, 12) is the closest of the three at the start
    assert obs[14 + 3] == pytest.approx(np.hypot(14 - state[0], 12 - state[1]) - 2.0, rel=1e-4)


def _reference_terms(state, measured, clearance, obstacles, goal, sizes, previous, collided,
                     goal_reached):
    """AvoidanceEnv's documented observation and reward, from the state, in plain numpy."""
    phi, theta, psi = measured[3:6]
    rz = np.array([[np.cos(psi), -np.sin(psi), 0], [np.sin(psi), np.cos(psi), 0], [0, 0, 1]])
    ry = np.array([[np.cos(theta), 0, np.sin(theta)], [0, 1, 0], [-np.sin(theta), 0, np.cos(theta)]])
    rx = np.array([[1, 0, 0], [0, np.cos(phi), -np.sin(phi)], [0, np.sin(phi), np.cos(phi)]])
    body = (rz @ ry @ rx).T
    to_goal = goal - measured[0:3]
    obs = list(measured[6:12]) + list(measured[3:6]) + list(body @ to_goal)
    obs += [np.linalg.norm(to_goal), min(max(clearance, -1.0), 50.0)]
    ranges = [np.linalg.norm(p - measured[0:3]) - size for p, size in zip(obstacles, sizes)]
    for j in list(np.argsort(ranges))[:3]:
        obs += list(body @ (obstacles[j] - measured[0:3])) + [min(ranges[j], 50.0)]
    obs += [0.0, 0.0, 0.0, 50.0] * ((26 - len(obs)) // 4)
    distance = np.linalg.norm(goal - state[0:3])
    reward = previous - distance - 0.5 * min(max(1.0 - clearance, 0.0), 1.0)
    reward += -50.0 * collided + 50.0 * goal_reached
    return np.array(obs), reward, distance


@pytest.mark.parametrize("env_id", ["avoid-static-c", "avoid-dynamic-s1", "avoid-3d-c"])
def test_observation_and_reward_match_a_numpy_reference(env_id):
    env = envs.make(env_id)
    env.reset(seed=2)
    goal = env.world.goal
    sizes = [max(o["radii"][0], o["radii"][1]) if "radii" in o else 0.0 for o in env.world.obstacles]
    rng = np.random.default_rng(0)
    previous = np.linalg.norm(goal - env.sim.state[0:3])
    for _ in range(60):
        obs, reward, terminated, truncated, _ = env.step(
            rng.uniform(env.action_space.low, env.action_space.high))
        sim = env.sim
        positions = [o.position for o in sim.obstacles]
        want, want_reward, previous = _reference_terms(
            sim.state, sim.measured_state, sim.clearance, positions, goal, sizes, previous,
            sim.collided, sim.goal_reached)
        assert obs == pytest.approx(want.astype(np.float32), rel=1e-5, abs=1e-5)
        assert reward == pytest.approx(want_reward, rel=1e-9, abs=1e-9)
        if terminated or truncated:
            break


def test_terminated_on_collision():
    env = envs.AvoidanceEnv(STATIC_C, overrides={
        "obstacles": [{"cylinder": {"position": [6.0, 0.0, 5.0], "radii": [1.0, 1.0], "height": 10}}],
        "expect": {}})
    env.reset(seed=0)
    for _ in range(100):
        obs, reward, terminated, truncated, info = env.step(np.array([4.4, 0.0, 0.0], np.float32))
        if terminated or truncated:
            break
    assert terminated and not truncated and info["collided"]
    assert reward < -40
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(3, np.float32))


def test_terminated_on_goal():
    env = envs.AvoidanceEnv(STATIC_C, overrides={**FREE, "mission.goal.position": [12.0, 0.0, 5.0]})
    env.reset(seed=0)
    for _ in range(200):
        obs, reward, terminated, truncated, info = env.step(np.array([3.0, 0.0, 0.0], np.float32))
        if terminated or truncated:
            break
    assert terminated and info["goal_reached"] and reward > 40


def test_truncated_on_the_time_limit():
    env = envs.make("avoid-static-c", max_episode_seconds=1.0)
    env.reset(seed=0)
    flags = [env.step(np.array([2.0, 0.0, 0.0], np.float32))[2:4] for _ in range(10)]
    assert flags[-1] == (False, True) and all(f == (False, False) for f in flags[:-1])


def episode(env, seed, options=None, steps=15):
    obs, _ = env.reset(seed=seed, options=options)
    out = [obs]
    for k in range(steps):
        out.append(env.step(np.array([2.0, 0.1 * np.sin(k), 0.0], np.float32))[0])
    return np.array(out)


def test_the_seed_decides_everything_including_randomisation():
    env = envs.make("avoid-static-c")
    options = {"current_speed": 0.5, "obstacle_jitter": 2.0, "initial_heading_jitter": 0.3}
    a, b = episode(env, 5, options), episode(env, 5, options)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, episode(env, 6, options))
    assert not np.array_equal(a, episode(env, 5))  # the options change the episode


def test_randomisation_moves_what_it_says():
    env = envs.make("avoid-static-c", randomize={"current_speed": 0.5, "obstacle_jitter": 1.0})
    _, info = env.reset(seed=2)
    speed = np.linalg.norm(info["current"])
    assert 0.0 < speed <= 0.5
    shift = env.world.obstacles[0]["position"] - np.array([39.0, 35.5, 5.0])
    assert np.all(np.abs(shift[:2]) <= 1.0) and np.any(shift[:2] != 0) and shift[2] == 0
    with pytest.raises(ValueError, match="unknown"):
        env.reset(options={"gravity": 2})


def test_tracking_env_rewards_staying_on_the_reference():
    env = envs.make("track-spiral")
    obs, _ = env.reset(seed=0)
    assert obs.shape == (16,)
    _, reward, *_ = env.step(np.zeros(env.action_space.shape, np.float32))
    assert reward < 0


def test_render_mode_rgb_array():
    env = envs.make("avoid-static-c", render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8


def test_unknown_env_id():
    with pytest.raises(ValueError, match="avoid-static-c"):
        envs.make("avoid-nowhere")


def test_vector_env_equals_n_single_envs():
    n, steps = 4, 25
    vec = auvsim.VectorEnv(n, "avoid-static-c", threads=2, max_episode_seconds=1.0)
    singles = [envs.make("avoid-static-c", max_episode_seconds=1.0) for _ in range(n)]
    rng = np.random.default_rng(0)
    obs, _ = vec.reset(seed=10)
    single_obs = [e.reset(seed=10 + i)[0] for i, e in enumerate(singles)]
    assert obs.shape == (n, 26) and np.array_equal(obs, np.stack(single_obs))
    resets = 0
    for _ in range(steps):
        actions = rng.uniform(vec.action_space.low, vec.action_space.high).astype(np.float32)
        obs, rewards, terminated, truncated, info = vec.step(actions)
        for i, env in enumerate(singles):
            o, r, te, tr, _ = env.step(actions[i])
            assert (te, tr) == (bool(terminated[i]), bool(truncated[i]))
            assert r == rewards[i]
            if te or tr:
                assert np.array_equal(info["final_observation"][i], o)
                o, _ = env.reset()  # auto-reset, continuing the env's generator
                resets += 1
            assert np.array_equal(obs[i], o), i
    assert resets == 2 * n  # 1 s episodes of 10 steps, 25 steps
    assert rewards.shape == (n,) and terminated.dtype == bool


def test_vector_env_rejects_wrong_shapes():
    vec = auvsim.VectorEnv(2, "avoid-static-c")
    vec.reset(seed=0)
    with pytest.raises(ValueError, match=r"\(2, 3\)"):
        vec.step(np.zeros((3, 3)))


def test_vector_env_of_tracking_envs_truncates_and_auto_resets():
    vec = auvsim.VectorEnv(3, "track-spiral", threads=2, max_episode_seconds=0.5)
    obs, _ = vec.reset(seed=1)
    assert obs.shape == (3, 16)
    for k in range(5):
        obs, rewards, terminated, truncated, info = vec.step(np.zeros(vec.action_space.shape))
    assert truncated.all() and not terminated.any()
    assert len(info["final_observation"]) == 3
    assert np.all(obs[:, 15] == 0.0)  # the new episodes start at t = 0
