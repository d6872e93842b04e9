"""A short CleanRL-style PPO loop in plain numpy on selfmodel.make (no deep-learning framework):
tanh MLP policy and value networks with hand-written backprop, GAE, clipped surrogate, Adam.
Time limits are bootstrapped from info["final_obs"] (the vector env's same-step autoreset).

    PYTHONPATH=build/python python3 examples/python/ppo_numpy.py --robot hopper --steps 200000
"""
import argparse
import time

import numpy as np

import selfmodel


class Mlp:
    """tanh MLP with a linear output; forward() keeps what backward() needs."""

    def __init__(self, sizes, rng, out_scale):
        self.params = []
        for i, (a, b) in enumerate(zip(sizes[:-1], sizes[1:])):
            scale = out_scale if i == len(sizes) - 2 else np.sqrt(2.0)
            w = rng.standard_normal((a, b))
            w *= scale / np.linalg.norm(w, axis=0, keepdims=True)  # column-normalised init
            self.params += [w, np.zeros(b)]

    def forward(self, x):
        self.acts = [x]
        n = len(self.params) // 2
        for i in range(n):
            x = x @ self.params[2 * i] + self.params[2 * i + 1]
            if i < n - 1:
                x = np.tanh(x)
            self.acts.append(x)
        return x

    def backward(self, dout):
        grads = [None] * len(self.params)
        n = len(self.params) // 2
        for i in reversed(range(n)):
            grads[2 * i] = self.acts[i].T @ dout
            grads[2 * i + 1] = dout.sum(axis=0)
            if i > 0:
                dout = (dout @ self.params[2 * i].T) * (1.0 - self.acts[i] ** 2)
        return grads


class Adam:
    def __init__(self, params, lr):
        self.params, self.lr, self.t = params, lr, 0
        self.m = [np.zeros_like(p) for p in params]
        self.v = [np.zeros_like(p) for p in params]

    def step(self, grads, max_norm=0.5):
        norm = np.sqrt(sum(float((g ** 2).sum()) for g in grads))
        scale = min(1.0, max_norm / (norm + 1e-8))
        self.t += 1
        for p, g, m, v in zip(self.params, grads, self.m, self.v):
            g = g * scale
            m += 0.1 * (g - m)
            v += 0.001 * (g * g - v)
            p -= self.lr * (m / (1 - 0.9 ** self.t)) / (np.sqrt(v / (1 - 0.999 ** self.t)) + 1e-8)


class ObsNorm:
    """Running mean and variance of the observations (updated from every batch)."""

    def __init__(self, dim):
        self.mean, self.var, self.count = np.zeros(dim), np.ones(dim), 1e-4

    def update(self, x):
        m, v, n = x.mean(0), x.var(0), len(x)
        d, tot = m - self.mean, self.count + n
        self.mean = self.mean + d * n / tot
        self.var = (self.var * self.count + v * n + d * d * self.count * n / tot) / tot
        self.count = tot

    def __call__(self, x):
        return np.clip((x - self.mean) / np.sqrt(self.var + 1e-8), -10, 10)


def log_prob(a, mu, log_std):
    return (-0.5 * ((a - mu) / np.exp(log_std)) ** 2 - log_std - 0.5 * np.log(2 * np.pi)).sum(1)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--robot", default="hopper")
    p.add_argument("--task", default="walk")
    p.add_argument("--steps", type=int, default=200000, help="total env steps")
    p.add_argument("--envs", type=int, default=8)
    p.add_argument("--rollout", type=int, default=256, help="steps per env per update")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--threads", type=int, default=1)
    a = p.parse_args()
    gamma, lam, clip, epochs, minibatches, lr = 0.99, 0.95, 0.2, 10, 8, 3e-4

    env = selfmodel.make(a.robot, task=a.task, num_envs=a.envs, seed=a.seed, threads=a.threads)
    D, A, N, T = env.single_observation_space.shape[0], env.single_action_space.shape[0], a.envs, a.rollout
    rng = np.random.default_rng(a.seed)
    pi, vf = Mlp([D, 64, 64, A], rng, 0.01), Mlp([D, 64, 64, 1], rng, 1.0)
    log_std = np.zeros(A)
    opt_pi, opt_v = Adam(pi.params + [log_std], lr), Adam(vf.params, lr)
    norm = ObsNorm(D)

    obs, _ = env.reset()
    returns, t0, sim_time = [], time.perf_counter(), 0.0
    buf = {k: np.zeros((T, N) + s) for k, s in
           (("obs", (D,)), ("act", (A,)), ("logp", ()), ("rew", ()), ("done", ()), ("val", ()))}
    for update in range(a.steps // (T * N)):
        norm.update(obs)
        for t in range(T):
            x = norm(obs)
            mu, v = pi.forward(x), vf.forward(x)[:, 0]
            act = mu + np.exp(log_std) * rng.standard_normal(mu.shape)
            s0 = time.perf_counter()
            nxt, rew, term, trunc, info = env.step(act)
            sim_time += time.perf_counter() - s0
            # A time limit is not a real end: bootstrap from the episode's last state.
            if trunc.any():
                fin = vf.forward(norm(info["final_obs"][trunc]))[:, 0]
                rew = rew.copy()
                rew[trunc] += gamma * fin
            done = term | trunc
            returns += list(info["episode"]["r"][done])
            for k, val in (("obs", x), ("act", act), ("logp", log_prob(act, mu, log_std)),
                           ("rew", rew), ("done", done), ("val", v)):
                buf[k][t] = val
            obs = nxt
        # GAE over the rollout, bootstrapping from the state after its last step.
        next_v = vf.forward(norm(obs))[:, 0]
        adv, last = np.zeros((T, N)), np.zeros(N)
        for t in reversed(range(T)):
            nv = next_v if t == T - 1 else buf["val"][t + 1]
            live = 1.0 - buf["done"][t]
            delta = buf["rew"][t] + gamma * nv * live - buf["val"][t]
            last = delta + gamma * lam * live * last
            adv[t] = last
        ret = adv + buf["val"]
        flat = {k: v.reshape((T * N,) + v.shape[2:]) for k, v in buf.items()}
        fa, fr = adv.reshape(-1), ret.reshape(-1)
        for _ in range(epochs):
            for mb in np.array_split(rng.permutation(T * N), minibatches):
                x, act, B = flat["obs"][mb], flat["act"][mb], len(mb)
                ad = (fa[mb] - fa[mb].mean()) / (fa[mb].std() + 1e-8)
                mu = pi.forward(x)
                ratio = np.exp(log_prob(act, mu, log_std) - flat["logp"][mb])
                unclipped = -ad * ratio >= -ad * np.clip(ratio, 1 - clip, 1 + clip)
                dlogp = np.where(unclipped, -ad * ratio, 0.0)[:, None] / B
                z = (act - mu) / np.exp(log_std)
                g = pi.backward(dlogp * z / np.exp(log_std))
                opt_pi.step(g + [(dlogp * (z * z - 1.0)).sum(0)])
                v = vf.forward(x)[:, 0]
                opt_v.step(vf.backward(((v - fr[mb]) / B)[:, None]))
        recent = returns[-50:]
        if update % 10 == 0 or update == a.steps // (T * N) - 1:
            print(f"steps {(update + 1) * T * N:7d}  episodes {len(returns):5d}  "
                  f"mean return (last 50) {np.mean(recent) if recent else float('nan'):8.3f}  "
                  f"{time.perf_counter() - t0:6.1f} s (env.step {sim_time:5.1f} s)", flush=True)
    first = returns[:50]
    print(f"first 50 episodes: mean return {np.mean(first):.3f}; last 50: {np.mean(returns[-50:]):.3f}")


if __name__ == "__main__":
    main()
