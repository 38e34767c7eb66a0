"""Gymnasium-style environments on auvsim's closed loop, and VectorEnv.

    env = auvsim.envs.make("avoid-static-c")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

The classes subclass gymnasium.Env when gymnasium is importable (Debian 12 does not package it)
and follow the same contract otherwise. Observations, actions and rewards are documented on
AvoidanceEnv and TrackingEnv and in python/README.md. One control period per step; the seed
of reset decides everything (measurement noise, currents and every randomised option).
"""
import math
import os
import pathlib

import numpy as np

from . import _auvsim, _paths
from . import Simulation, World, load_world, load_world_string

try:  # a real gymnasium.Env and spaces.Box when gymnasium is there
    import gymnasium as _gym
    from gymnasium.spaces import Box as _GymBox
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _GymBox = None

__all__ = ["Box", "AvoidanceEnv", "TrackingEnv", "VectorEnv", "make", "registry"]

#: Where `make` finds world files: $AUVSIM_WORLDS, else the checkout's worlds/ folder.
WORLDS_DIR = pathlib.Path(os.environ.get("AUVSIM_WORLDS", _paths.WORLDS_DIR))


class _PlainBox:
    """A gymnasium.spaces.Box look-alike: shape, dtype, low, high, sample, contains, seed."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        shape = tuple(shape) if shape is not None else np.shape(low)
        self.shape = shape
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), shape).copy()
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(low, high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


Box = _GymBox if _GymBox is not None else _PlainBox
_EnvBase = _gym.Env if _gym is not None else object

# ------------------------------------------------------------------ shared vectorised maths


def _to_body(euler, v):
    """NED vectors v (n, 3) into the body frames of attitudes euler (n, 3): R^T v with
    R = Rz(psi) Ry(theta) Rx(phi)."""
    (cf, ct, cp), (sf, st, sp) = np.cos(euler).T, np.sin(euler).T
    r = np.empty((euler.shape[0], 3, 3))
    r[:, 0, 0] = cp * ct
    r[:, 0, 1] = cp * st * sf - sp * cf
    r[:, 0, 2] = cp * st * cf + sp * sf
    r[:, 1, 0] = sp * ct
    r[:, 1, 1] = sp * st * sf + cp * cf
    r[:, 1, 2] = sp * st * cf - cp * sf
    r[:, 2, 0] = -st
    r[:, 2, 1] = ct * sf
    r[:, 2, 2] = ct * cf
    return np.einsum("nji,nj->ni", r, v)


class _AuvEnv(_EnvBase):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, world, overrides=None, max_episode_seconds=None, randomize=None,
                 render_mode=None):
        if isinstance(world, World):
            if overrides:
                raise ValueError("overrides need a world file path, not a loaded World")
            self._base_world = world
        else:
            self._base_world = load_world(world, overrides)
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: expected None or 'rgb_array', got {render_mode!r}")
        self.render_mode = render_mode
        self._duration = max_episode_seconds
        self._randomize = dict(randomize or {})
        self.world = self._base_world
        self.sim = Simulation(self.world, duration=self._duration)
        low, high = self.world.input_low, self.world.input_high
        self.action_space = Box(low=low.astype(np.float32), high=high.astype(np.float32),
                                dtype=np.float32)
        dim = self._observation_size()
        self.observation_space = Box(low=-np.inf, high=np.inf, shape=(dim,), dtype=np.float32)
        self._rng = None
        self._over = True
        self.episode_seed = None

    # -- randomisation: overrides drawn from the episode's generator
    def _randomized_world(self, options):
        spec = dict(self._randomize)
        spec.update(options or {})
        unknown = set(spec) - {"current_speed", "obstacle_jitter", "initial_position_jitter",
                               "initial_heading_jitter"}
        if unknown:
            raise ValueError(f"reset options: unknown {sorted(unknown)}; known: current_speed, "
                             "obstacle_jitter, initial_position_jitter, initial_heading_jitter")
        if not any(spec.values()):
            return self._base_world, {}
        rng = self._rng
        overrides, drawn = {}, {}
        if spec.get("current_speed"):
            speed = rng.uniform(0.0, float(spec["current_speed"]))
            heading = rng.uniform(-math.pi, math.pi)
            current = [speed * math.cos(heading), speed * math.sin(heading), 0.0]
            overrides["environment.current.velocity"] = current
            drawn["current"] = np.array(current)
        if spec.get("obstacle_jitter"):
            j = float(spec["obstacle_jitter"])
            for o in self._base_world.obstacles:
                shift = rng.uniform(-j, j, size=2)
                p = o["position"] + np.array([shift[0], shift[1], 0.0])
                overrides[f"obstacles[{o['id']}].{o['kind']}.position"] = p.tolist()
            drawn["obstacle_shift_m"] = j
        initial = self._base_world.initial_state
        if spec.get("initial_position_jitter"):
            j = float(spec["initial_position_jitter"])
            dx, dy = rng.uniform(-j, j, size=2)
            overrides["vehicle.initial.x"] = float(initial[0] + dx)
            overrides["vehicle.initial.y"] = float(initial[1] + dy)
        if spec.get("initial_heading_jitter"):
            j = float(spec["initial_heading_jitter"])
            overrides["vehicle.initial.psi"] = float(initial[5] + rng.uniform(-j, j))
        base = self._base_world
        path = pathlib.Path(base.file) if base.file else pathlib.Path("world.yaml")
        world = load_world_string(base.yaml, path.name, overrides, path.parent)
        return world, drawn

    def reset(self, *, seed=None, options=None):
        """(observation, info). The seed (default: continue this env's generator, first seeded
        with the world's noise.seed) decides the episode: the simulation's seed and every
        randomised option. options: current_speed (m/s, constant horizontal current of uniform
        speed and heading), obstacle_jitter (m, each obstacle moved in x and y),
        initial_position_jitter (m), initial_heading_jitter (rad); the constructor's randomize
        dict gives defaults for every reset."""
        drawn = self._draw_episode(seed, options)
        self.sim.reset(self.episode_seed)
        return self._begin_episode(drawn)

    def _draw_episode(self, seed, options):
        """The first half of reset: the episode's seed and world (a new Simulation when the world
        is randomised); the simulation is then reset with self.episode_seed."""
        if seed is not None or self._rng is None:
            self._rng = np.random.default_rng(self._base_world.seed if seed is None else seed)
        if _gym is not None:
            self._np_random = self._rng
        self.episode_seed = int(self._rng.integers(0, 2**31 - 1))
        world, drawn = self._randomized_world(options)
        if world is not self.world:
            self.world = world
            self.sim = Simulation(world, duration=self._duration)
        return drawn

    def _begin_episode(self, drawn):
        """The second half of reset, after the simulation's: (observation, info)."""
        self._constants = self._episode_constants()
        self._memory = self._initial_memory()
        consts, memory = _stack([self._constants]), self._memory_batch()
        batch = _auvsim._observe([self.sim], *self._native_terms(consts, memory))
        obs = self._evaluate(batch, consts, memory)[0][0]
        self._over = False
        info = {"episode_seed": self.episode_seed, "time": self.sim.time}
        info.update(drawn)
        return obs, info

    def step(self, action):
        """(observation, reward, terminated, truncated, info) after one control period."""
        if self._over:
            raise RuntimeError(f"{type(self).__name__}.step: the episode is over; call reset()")
        action = np.asarray(action, dtype=np.float64)
        if action.shape != self.action_space.shape:
            raise ValueError(f"step(action): expected shape {self.action_space.shape}, "
                             f"got {action.shape}")
        self.sim.step(action)
        consts, memory = _stack([self._constants]), self._memory_batch()
        batch = _auvsim._observe([self.sim], *self._native_terms(consts, memory))
        obs, reward, terminated, truncated, memory = self._evaluate(batch, consts, memory)
        self._memory = {k: v[0] for k, v in memory.items()}
        self._over = bool(terminated[0] or truncated[0])
        return obs[0], float(reward[0]), bool(terminated[0]), bool(truncated[0]), self._info()

    @classmethod
    def _native_terms(cls, consts, memory):
        """(avoidance, previous_distance) for _auvsim's step / _observe: what lets C++ compute
        the observation, reward and flags (None, None: _evaluate computes them from the batch)."""
        return None, None

    def _memory_batch(self):
        return {k: np.array([v]) for k, v in self._memory.items()}

    def _info(self):
        sim = self.sim
        return {"time": sim.time, "clearance": sim.clearance, "collided": sim.collided,
                "goal_reached": sim.goal_reached, "stop_reason": sim.stop_reason}

    def render(self):
        """The current frame (H, W, 3) uint8 with render_mode 'rgb_array', else None."""
        if self.render_mode != "rgb_array":
            return None
        return self.sim.render()

    def close(self):
        pass


def _stack(constants):
    """Per-env dicts -> one dict of (n, ...) arrays (World values stay a list)."""
    out = {}
    for key in constants[0]:
        values = [c[key] for c in constants]
        out[key] = values if isinstance(values[0], World) else np.stack(values)
    return out


def _ended(batch, duration):
    """terminated, truncated: ended by a collision, the goal or a fault (a run that stopped
    before its duration without the goal) / by the time limit."""
    done = batch["done"]
    fault = done & ~batch["goal_reached"] & (batch["time"] < duration - 1e-9)
    terminated = batch["collided"] | batch["goal_reached"] | fault
    truncated = done & ~terminated
    return terminated, truncated


class AvoidanceEnv(_AuvEnv):
    """Reach the world's goal without touching its obstacles (worlds/paper/static_*, dynamic_*,
    3d_*, showcase/*).

    Observation (float32, 14 + 4 K with K = 3):
      [0:6]   body velocities u v w (m/s), p q r (rad/s)
      [6:9]   attitude phi theta psi (rad)
      [9:12]  goal vector in the body frame (m), [12] its length (m)
      [13]    hull clearance to the nearest obstacle or seabed (m, clipped to [-1, 50])
      [14:]   per nearest obstacle (by centre range less its largest horizontal semi-axis):
              the body-frame vector to its centre (3, m) and that range (1, m); absent
              obstacles are [0, 0, 0, 50]
    Observations are of the measured (noisy) state, as a controller would see.
    Action: the world's actuator inputs, [thrust N, rudder rad, stern rad] within
      vehicle.actuation's limits (commands outside are clamped by the plant).
    Reward per step: progress towards the goal (m, previous less current distance), less
      0.5 * (1 m - clearance) while closer than 1 m, -50 on a collision, +50 on reaching the goal.
    terminated: a collision, the goal reached, or a fault; truncated: the mission duration
      (or max_episode_seconds) used up.
    """

    K = _auvsim.AVOIDANCE_NEAREST
    FAR = _auvsim.AVOIDANCE_FAR
    SAFE = _auvsim.AVOIDANCE_SAFE

    def __init__(self, world, **kwargs):
        super().__init__(world, **kwargs)
        if self._base_world.goal is None:
            raise ValueError("AvoidanceEnv: the world has no mission.goal")

    def _observation_size(self):
        return 14 + 4 * self.K

    def _episode_constants(self):
        w = self.world
        sizes = [max(o["radii"][0], o["radii"][1]) if "radii" in o else 0.0 for o in w.obstacles]
        return {"goal": w.goal, "tolerance": np.float64(w.goal_tolerance),
                "sizes": np.array(sizes, dtype=np.float64).reshape(-1),
                "duration": np.float64(self.sim.duration)}

    def _initial_memory(self):
        return {"distance": float(np.linalg.norm(self._constants["goal"] - self.sim.state[:3]))}

    @classmethod
    def _native_terms(cls, consts, memory):
        return consts, memory["distance"]

    @classmethod
    def _evaluate(cls, batch, consts, memory):
        # Computed by _auvsim (python/src/avoidance_terms.cc) as the batch was stepped or
        # observed: in VectorEnv's threads, beside the steps.
        return (batch["observation"], batch["reward"], batch["terminated"], batch["truncated"],
                {"distance": batch["distance"]})


class TrackingEnv(_AuvEnv):
    """Follow the mission's reference (worlds/paper/track_*).

    Observation (float32, 16):
      [0:6]   body velocities u v w p q r, [6:9] attitude phi theta psi
      [9:12]  the reference position less the vehicle's, in the body frame (m)
      [12:15] the reference velocity in the body frame (m/s), [15] time / duration
    Action: the world's actuator inputs (the paper's tracking worlds are fully actuated:
      tau = [X Y Z K M N] in N and N m, within actuation.tau_min/max).
    Reward per step: minus the CB distance to the reference (m).
    terminated: a fault (or a collision); truncated: the mission duration used up.
    """

    def __init__(self, world, **kwargs):
        super().__init__(world, **kwargs)
        if not self._base_world.has_reference:
            raise ValueError("TrackingEnv: the world's mission has no reference")

    def _observation_size(self):
        return 16

    def _episode_constants(self):
        return {"world": self.world, "duration": np.float64(self.sim.duration),
                "period": np.float64(self.world.control_period)}

    def _initial_memory(self):
        return {}

    @classmethod
    def _evaluate(cls, batch, consts, memory):
        m = batch["measured_state"]
        t = batch["time"]
        n = m.shape[0]
        dt = consts["period"]
        ref = np.empty((n, 3))
        ref_next = np.empty((n, 3))
        for i, world in enumerate(consts["world"]):
            ref[i], ref_next[i] = world.reference_position(np.array([t[i], t[i] + dt[i]]))
        obs = np.empty((n, 16))
        obs[:, 0:6] = m[:, 6:12]
        obs[:, 6:9] = m[:, 3:6]
        obs[:, 9:12] = _to_body(m[:, 3:6], ref - m[:, 0:3])
        obs[:, 12:15] = _to_body(m[:, 3:6], (ref_next - ref) / dt[:, None])
        obs[:, 15] = t / consts["duration"]
        error = np.linalg.norm(ref - batch["state"][:, 0:3], axis=1)
        terminated, truncated = _ended(batch, consts["duration"])
        return obs.astype(np.float32), -error, terminated, truncated, {}


# ------------------------------------------------------------------ registry


registry = {
    "avoid-static-a": (AvoidanceEnv, "paper/static_a.yaml"),
    "avoid-static-b": (AvoidanceEnv, "paper/static_b.yaml"),
    "avoid-static-c": (AvoidanceEnv, "paper/static_c.yaml"),
    "avoid-dynamic-s1": (AvoidanceEnv, "paper/dynamic_s1.yaml"),
    "avoid-3d-c": (AvoidanceEnv, "paper/3d_c.yaml"),
    "avoid-rock-field": (AvoidanceEnv, "showcase/rock_field.yaml"),
    "track-spiral": (TrackingEnv, "paper/track_spiral_feasible.yaml"),
    "track-sinusoid": (TrackingEnv, "paper/track_sinusoid_feasible.yaml"),
}


def make(env_id, **kwargs):
    """An env by id (see `registry`), e.g. make("avoid-static-c", randomize={...}); keyword
    arguments go to the env's constructor (overrides, max_episode_seconds, randomize,
    render_mode)."""
    if env_id not in registry:
        raise ValueError(f"unknown env id {env_id!r}; known: {', '.join(sorted(registry))}")
    cls, world = registry[env_id]
    return cls(str(WORLDS_DIR / world), **kwargs)


# ------------------------------------------------------------------ VectorEnv


class VectorEnv:
    """n environments stepped together: the n simulations advance one control period each in
    C++ threads with the GIL released; observations, rewards and flags come back batched.

    env_fn: an env id for make, a world file path (AvoidanceEnv, or TrackingEnv when the world
    has a reference), or a callable returning an env (called with no argument). Every env must
    be of the same class. An env whose episode ends is reset at once (auto-reset): its row of
    the returned observation is the new episode's first, and info["final_observation"][i] /
    info["final_info"][i] hold the ended one's. reset(seed=s) seeds env i with s + i.
    """

    def __init__(self, n, env_fn, threads=None, **kwargs):
        if int(n) < 1:
            raise ValueError(f"VectorEnv: n must be >= 1, got {n}")
        self.num_envs = int(n)
        if callable(env_fn) and not isinstance(env_fn, (str, os.PathLike, World)):
            factory = env_fn
        elif isinstance(env_fn, str) and env_fn in registry:
            def factory():
                return make(env_fn, **kwargs)
        else:
            def factory():
                world = env_fn if isinstance(env_fn, World) else load_world(env_fn)
                cls = TrackingEnv if world.has_reference else AvoidanceEnv
                return cls(world, **kwargs)
        self.envs = [factory() for _ in range(self.num_envs)]
        self._cls = type(self.envs[0])
        if any(type(e) is not self._cls for e in self.envs):
            raise ValueError("VectorEnv: every env must be of the same class")
        self._stepper = _auvsim._BatchStepper(threads or os.cpu_count() or 1)
        first = self.envs[0]
        self.single_observation_space = first.observation_space
        self.single_action_space = first.action_space
        self.observation_space = Box(low=-np.inf, high=np.inf,
                                     shape=(self.num_envs,) + first.observation_space.shape,
                                     dtype=np.float32)
        self.action_space = Box(low=np.tile(first.action_space.low, (self.num_envs, 1)),
                                high=np.tile(first.action_space.high, (self.num_envs, 1)),
                                dtype=np.float32)

    @property
    def threads(self):
        return self._stepper.threads

    def reset(self, *, seed=None, options=None):
        """(observations (n, D), info with per-env lists)."""
        obs, infos = [], []
        for i, env in enumerate(self.envs):
            o, info = env.reset(seed=None if seed is None else seed + i, options=options)
            obs.append(o)
            infos.append(info)
        self._refresh()
        return np.stack(obs), {"episode_seed": [i["episode_seed"] for i in infos]}

    def _refresh(self):
        self._sims = [e.sim for e in self.envs]
        self._consts = _stack([e._constants for e in self.envs])
        self._memory = _stack([{k: np.asarray(v) for k, v in e._memory.items()}
                               for e in self.envs]) if self.envs[0]._memory else {}

    def step(self, actions):
        """(observations (n, D), rewards (n,), terminated (n,), truncated (n,), info)."""
        actions = np.asarray(actions, dtype=np.float64)
        if actions.shape != self.action_space.shape:
            raise ValueError(f"VectorEnv.step(actions): expected shape {self.action_space.shape}, "
                             f"got {actions.shape}")
        batch = self._stepper.step(self._sims, actions,
                                   *self._cls._native_terms(self._consts, self._memory))
        obs, reward, terminated, truncated, memory = self._cls._evaluate(
            batch, self._consts, self._memory)
        self._memory = memory
        info = {"time": batch["time"], "clearance": batch["clearance"],
                "collided": batch["collided"], "goal_reached": batch["goal_reached"]}
        ended = np.flatnonzero(terminated | truncated)
        if ended.size:
            info["final_observation"] = [None] * self.num_envs
            info["final_info"] = [None] * self.num_envs
            # Auto-reset as env.reset() would, with the simulations' resets (the costly part: a
            # new plant) in the pool's threads rather than one after another.
            drawn = {}
            for i in ended:
                env = self.envs[i]
                info["final_observation"][i] = obs[i].copy()
                info["final_info"][i] = env._info()
                drawn[i] = env._draw_episode(None, None)
            self._stepper.reset([self.envs[i].sim for i in ended],
                                [self.envs[i].episode_seed for i in ended])
            for i in ended:
                env = self.envs[i]
                obs[i], _ = env._begin_episode(drawn[i])
                # The new episode's row: its simulation (a randomised world makes a new one),
                # constants and memory.
                self._sims[i] = env.sim
                for key, value in env._constants.items():
                    self._consts[key][i] = value
                for key, value in env._memory.items():
                    self._memory[key][i] = value
        return obs, reward, terminated, truncated, info

    def close(self):
        pass
