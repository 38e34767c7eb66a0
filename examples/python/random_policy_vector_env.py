"""A random policy on 16 avoidance environments stepped together (auvsim.VectorEnv): batched
numpy in and out, auto-reset, currents and obstacle positions randomised by the seed.

    PYTHONPATH=build/python python3 examples/python/random_policy_vector_env.py
"""
import argparse
import time

import numpy as np

import auvsim


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--envs", type=int, default=16)
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--out", help="unused; accepted like the other examples")
    args = parser.parse_args()

    vec = auvsim.VectorEnv(args.envs, "avoid-static-c", max_episode_seconds=10.0,
                           randomize={"current_speed": 0.3, "obstacle_jitter": 2.0})
    rng = np.random.default_rng(0)
    obs, _ = vec.reset(seed=0)
    returns = np.zeros(args.envs)
    finished, collisions = [], 0
    start = time.perf_counter()
    for _ in range(args.steps):
        actions = rng.uniform(vec.action_space.low, vec.action_space.high).astype(np.float32)
        actions[:, 0] = vec.action_space.high[:, 0]  # full ahead, random fins
        obs, rewards, terminated, truncated, info = vec.step(actions)
        returns += rewards
        for i in np.flatnonzero(terminated | truncated):
            finished.append(returns[i])
            collisions += bool(info["final_info"][i]["collided"])
            returns[i] = 0.0
    seconds = time.perf_counter() - start
    steps = args.envs * args.steps
    print(f"{steps} env steps in {seconds:.2f} s ({steps / seconds:.0f} steps/s, "
          f"{vec.threads} threads); {len(finished)} episodes, mean return "
          f"{np.mean(finished):.2f}, {collisions} ended in a collision")
    assert obs.shape == (args.envs,) + vec.single_observation_space.shape
    assert len(finished) >= args.envs, "every env should have finished an episode"


if __name__ == "__main__":
    main()
