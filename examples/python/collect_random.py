"""Random motion from Python: step selfmodel.make's vector env with uniform random actions,
save the transitions as a selfmodel dataset (.npz), fit a small self-model on them and step
an imagined env inside that model.

    PYTHONPATH=build/python python3 examples/python/collect_random.py --out /tmp/hopper.npz
"""
import argparse
import time

import numpy as np

import selfmodel


def collect(robot, num_envs, episodes_per_env, episode_steps, seed):
    """Episode-major arrays (states, actions, next_states) and episode boundaries."""
    env = selfmodel.make(robot, num_envs=num_envs, seed=seed, task_options={"episode_steps": episode_steps})
    rng = np.random.default_rng(seed)
    obs, _ = env.reset()
    steps = episodes_per_env * episode_steps
    S = np.empty((steps, num_envs, obs.shape[1]))
    A = rng.uniform(-1.0, 1.0, (steps, num_envs, env.single_action_space.shape[0]))
    N = np.empty_like(S)
    for t in range(steps):
        S[t] = obs
        obs, _, terminated, truncated, info = env.step(A[t])
        # Where an episode ended, obs is already the next episode's start: take final_obs.
        N[t] = np.where(info["_final_obs"][:, None], info["final_obs"], obs)
    assert not terminated.any()  # the walk task only truncates (time limit)
    # env i's steps in time order, one episode after another
    flat = [x.transpose(1, 0, 2).reshape(steps * num_envs, -1) for x in (S, A, N)]
    begin = list(range(0, steps * num_envs + 1, episode_steps))
    return env, flat, begin


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--robot", default="hopper")
    p.add_argument("--envs", type=int, default=8)
    p.add_argument("--episodes", type=int, default=10, help="episodes per env")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, help="dataset file to write (.npz)")
    p.add_argument("--force", action="store_true", help="overwrite --out")
    args = p.parse_args()

    t0 = time.perf_counter()
    env, (S, A, N), begin = collect(args.robot, args.envs, args.episodes, 100, args.seed)
    data = selfmodel.Dataset(S, A, N, episode_begin=begin, terminated=np.zeros(len(S), np.uint8),
                             seed=args.seed, **env.dataset_metadata())
    data.save(args.out, overwrite=args.force)
    print(f"collected {data.num_transitions} transitions ({data.num_episodes} episodes) of "
          f"{data.robot} in {time.perf_counter() - t0:.2f} s -> {args.out}")

    t0 = time.perf_counter()
    model, report = selfmodel.fit(data, seed=args.seed,
                                  model={"hidden": [64, 64], "ensemble": 2, "max_epochs": 30})
    print(f"fitted K={model.ensemble_size} in {time.perf_counter() - t0:.2f} s, hold-out "
          f"ensemble loss {report['fit']['ensemble_holdout_loss']:.4f} (normalised MSE)")

    imagined = selfmodel.make_imagined(model, data, num_envs=4, seed=args.seed)
    obs, _ = imagined.reset()
    total, rng = np.zeros(4), np.random.default_rng(1)
    for _ in range(100):
        obs, reward, *_ = imagined.step(rng.uniform(-1, 1, (4, model.action_dim)))
        total += reward
    print(f"imagined random-policy returns over 100 steps: {np.round(total, 3)}")


if __name__ == "__main__":
    main()
