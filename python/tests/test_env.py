"""DepthEnv: the Gymnasium-style reset/step interface."""

import numpy as np

import divesim


def test_reset_and_step_follow_the_gymnasium_interface():
    env = divesim.DepthEnv("default", action_period=0.5, max_time=30)
    obs, info = env.reset(seed=3)
    assert obs.shape == env.observation_space.shape == (5,)
    assert env.action_space.shape == (1,) and env.action_space.high[0] == np.radians(25.0)
    assert 8.0 <= info["target_depth_m"] <= 15.0
    assert obs[0] == 5.0 - info["target_depth_m"]
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step([0.3])  # beyond the limit: clipped
        total += reward
        steps += 1
        if terminated or truncated:
            break
    assert truncated and not terminated and steps == 60 and info["t"] == 30.0
    assert total < 0
    assert env.action_space.contains([0.1]) and not env.action_space.contains([1.0])


def test_the_same_seed_gives_the_same_episode():
    def episode(seed):
        env = divesim.DepthEnv("noisy_sensors_kalman", max_time=10)
        obs, info = env.reset(seed=seed)
        out = [obs]
        for k in range(20):
            out.append(env.step(np.array([0.05 * np.sin(k)]))[0])
        return np.array(out), info["target_depth_m"]

    a, b, c = episode(1), episode(1), episode(2)
    assert np.array_equal(a[0], b[0]) and a[1] == b[1]
    assert a[1] != c[1]
