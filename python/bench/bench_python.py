"""Figures of the Python API (issue 12): medians of repeated runs, with the machine's load.

    PYTHONPATH=build/python python3 python/bench/bench_python.py [--repeats 7] [--quick]

  1. Simulation.step overhead: a Python loop of step(command) against the same number of
     control periods stepped from C++ (auvsim._auvsim._time_cpp_steps), per call.
  2. Open loop, 60 s at 200 Hz physics / 10 Hz control (worlds/remus_straight.yaml): real-time
     factor of a Python step loop against `auvsim run --no-render` (metrics.json's figure).
  3. VectorEnv of 64 avoid-static-c envs: steps per second with 2 threads against 1 (runs in
     turns, the median of the turns' ratios), how the time splits between the C++ batch
     step and the rest of VectorEnv.step (Python), and the machine's own ceiling: two
     independent 1-thread processes at once against one alone.
  4. The same 60 s open-loop run as a pure-numpy RK4 of Prestero's model (below, what a Python
     user would otherwise write): its wall time against auvsim's Python loop.
Timings are never asserted anywhere; they are printed.
"""
import argparse
import json
import math
import multiprocessing
import os
import pathlib
import statistics
import subprocess
import tempfile
import time

import numpy as np

import auvsim

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("AUVSIM_BINARY_DIR", ROOT / "build"))
STRAIGHT = ROOT / "worlds/remus_straight.yaml"
THRUST = 3.86  # remus_straight's schedule: Prestero's 1500 RPM


def load():
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def median_of(repeats, fn):
    return statistics.median(fn() for _ in range(repeats))


# ------------------------------------------------------------------ 1. step overhead

def step_overhead(repeats, calls):
    world = auvsim.load_world(STRAIGHT)
    command = np.array([THRUST, 0.0, 0.0])
    sim = auvsim.Simulation(world, duration=1e6)

    def python_loop():
        sim.reset(1)
        start = time.perf_counter()
        for _ in range(calls):
            sim.step(command)
        return time.perf_counter() - start

    def cpp_loop():
        sim.reset(1)
        return auvsim._auvsim._time_cpp_steps(sim, command, calls)

    python_s = median_of(repeats, python_loop)
    cpp_s = median_of(repeats, cpp_loop)
    return python_s / calls * 1e6, cpp_s / calls * 1e6


# ------------------------------------------------------------------ 2. real-time factor

def python_rtf(repeats):
    world = auvsim.load_world(STRAIGHT, {"mission.duration": 60})
    command = np.array([THRUST, 0.0, 0.0])
    sim = auvsim.Simulation(world)

    def once():
        sim.reset(world.seed)
        start = time.perf_counter()
        while not sim.done:
            sim.step(command)
        return 60.0 / (time.perf_counter() - start)

    return median_of(repeats, once), sim


def cli_rtf(repeats):
    cli = BUILD / "auvsim"

    def once():
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([str(cli), "run", str(STRAIGHT), "--set", "mission.duration=60",
                            "--no-render", "--quiet", "--out", out], check=False,
                           capture_output=True)
            return json.loads((pathlib.Path(out) / "metrics.json").read_text())["real_time_factor"]

    return median_of(repeats, once)


# ------------------------------------------------------------------ 3. VectorEnv

class _TimedStepper:
    """VectorEnv's batch stepper with the wall time spent inside it (the C++ part of a step,
    with AvoidanceEnv's observation and reward computed in its threads)."""

    def __init__(self, inner):
        self.inner, self.seconds = inner, 0.0

    def step(self, sims, actions, *terms):
        start = time.perf_counter()
        batch = self.inner.step(sims, actions, *terms)
        self.seconds += time.perf_counter() - start
        return batch


def _vector_env(n, threads):
    return auvsim.VectorEnv(n, "avoid-static-c", threads=threads, max_episode_seconds=30.0)


def _random_actions(vec, steps):
    space = vec.action_space
    return np.random.default_rng(0).uniform(space.low, space.high, size=(steps,) + space.shape)


def vector_scaling(n, steps, repeats):
    """VectorEnv(n) on 1 thread and on 2, measured in turns (1, 2, 1, 2, ...) so that a slow
    spell of the machine (other virtual machines on the host) falls on both alike. Returns per
    thread count the medians of (env steps per wall second, per CPU second, wall seconds of the
    batch step, wall seconds of the run), and the median of the turns' 2-thread / 1-thread
    ratios of steps per second."""
    vecs, steppers = {}, {}
    for threads in (1, 2):
        vecs[threads] = vec = _vector_env(n, threads)
        vec._stepper = steppers[threads] = _TimedStepper(vec._stepper)
    actions = _random_actions(vecs[1], steps)

    def once(threads):
        vec, stepper = vecs[threads], steppers[threads]
        vec.reset(seed=0)
        stepper.seconds = 0.0
        start, cpu = time.perf_counter(), time.process_time()
        for k in range(steps):
            vec.step(actions[k])
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu
        return n * steps / wall, n * steps / cpu, stepper.seconds, wall

    runs = {1: [], 2: []}
    for _ in range(repeats):
        for threads in (1, 2):
            runs[threads].append(once(threads))
    medians = {t: tuple(statistics.median(r[i] for r in runs[t]) for i in range(4)) for t in runs}
    ratios = [b[0] / a[0] for a, b in zip(runs[1], runs[2])]
    return medians, statistics.median(ratios), ratios


def _one_thread_rate(n, steps, queue):
    """Child process of two_process_ceiling: env steps per second of a 1-thread VectorEnv(n)."""
    vec = _vector_env(n, 1)
    actions = _random_actions(vec, steps)
    vec.reset(seed=0)
    vec.step(actions[0])  # warm
    vec.reset(seed=0)
    start = time.perf_counter()
    for k in range(steps):
        vec.step(actions[k])
    queue.put(n * steps / (time.perf_counter() - start))


def two_process_ceiling(n, steps, repeats):
    """What the machine itself gives two busy processes: two independent 1-thread
    VectorEnv(n) processes at once, their summed steps per second over one process alone
    (turns of alone, then two at once; the median of the turns' ratios). No thread pool can
    scale past it; on a virtual machine it moves with the host's load."""
    context = multiprocessing.get_context("fork")

    def rates(count):
        queue = context.Queue()
        procs = [context.Process(target=_one_thread_rate, args=(n, steps, queue))
                 for _ in range(count)]
        for p in procs:
            p.start()
        out = [queue.get() for _ in procs]
        for p in procs:
            p.join()
        return sum(out)

    ratios = []
    for _ in range(repeats):
        alone = rates(1)
        ratios.append(rates(2) / alone)
    return statistics.median(ratios), ratios


# ------------------------------------------------------------------ 4. numpy RK4 of Prestero

def coefficients(world):
    """vehicle.coefficients of the resolved YAML (name: value lines under the key)."""
    lines = world.yaml.splitlines()
    start = lines.index("  coefficients:") + 1
    out = {}
    for line in lines[start:]:
        if not line.startswith("    "):
            break
        key, value = line.split(":")
        out[key.strip()] = float(value)
    return out


def prestero_rhs(c, m, m_inv, x, thrust, rudder, stern):
    """d/dt [x y z phi theta psi u v w p q r] of Prestero's REMUS 100 (no current), the same
    terms as engine/plant/remus100_model.cc, written as a Python user would."""
    _, _, _, phi, theta, psi, u, v, w, p, q, r = x
    sphi, cphi, sth, cth = math.sin(phi), math.cos(phi), math.sin(theta), math.cos(theta)
    spsi, cpsi = math.sin(psi), math.cos(psi)
    zg, W, B = c["zg"], c["W"], c["B"]
    mzg = m * zg
    f = np.array([
        m * (v * r - w * q - zg * p * r),
        m * (w * p - u * r - zg * q * r),
        m * (u * q - v * p + zg * (p * p + q * q)),
        -(c["Izz"] - c["Iyy"]) * q * r - mzg * w * p + mzg * u * r,
        -(c["Ixx"] - c["Izz"]) * r * p + mzg * v * r - mzg * w * q,
        -(c["Iyy"] - c["Ixx"]) * p * q,
    ])
    u2 = u * u
    f += [
        c["Xuu"] * u * abs(u) + c["Xwq"] * w * q + c["Xqq"] * q * q + c["Xvr"] * v * r + c["Xrr"] * r * r,
        c["Yvv"] * v * abs(v) + c["Yrr"] * r * abs(r) + c["Yuv"] * u * v + c["Ywp"] * w * p
        + c["Yur"] * u * r + c["Ypq"] * p * q + c["Yuudr"] * u2 * rudder,
        c["Zww"] * w * abs(w) + c["Zqq"] * q * abs(q) + c["Zuw"] * u * w + c["Zuq"] * u * q
        + c["Zvp"] * v * p + c["Zrp"] * r * p + c["Zuuds"] * u2 * stern,
        c["Kpp"] * p * abs(p),
        c["Mww"] * w * abs(w) + c["Mqq"] * q * abs(q) + c["Muw"] * u * w + c["Muq"] * u * q
        + c["Mvp"] * v * p + c["Mrp"] * r * p + c["Muuds"] * u2 * stern,
        c["Nvv"] * v * abs(v) + c["Nrr"] * r * abs(r) + c["Nuv"] * u * v + c["Nwp"] * w * p
        + c["Nur"] * u * r + c["Npq"] * p * q + c["Nuudr"] * u2 * rudder,
    ]
    f += [-(W - B) * sth, (W - B) * cth * sphi, (W - B) * cth * cphi,
          -zg * W * cth * sphi, -zg * W * sth, 0.0]
    f[0] += thrust
    f[3] += c["Kprop"] * thrust / c["Xprop"]
    nu_dot = m_inv @ f
    rot = np.array([
        [cpsi * cth, cpsi * sth * sphi - spsi * cphi, cpsi * sth * cphi + spsi * sphi],
        [spsi * cth, spsi * sth * sphi + cpsi * cphi, spsi * sth * cphi - cpsi * sphi],
        [-sth, cth * sphi, cth * cphi]])
    euler_dot = [p + (q * sphi + r * cphi) * sth / cth, q * cphi - r * sphi,
                 (q * sphi + r * cphi) / cth]
    return np.concatenate([rot @ [u, v, w], euler_dot, nu_dot])


def numpy_rk4_run(world, seconds=60.0, rate=200.0):
    c = coefficients(world)
    mass = c["W"] / c["g"]
    added = np.zeros((6, 6))
    for (i, j), key in {(0, 0): "Xud", (1, 1): "Yvd", (2, 2): "Zwd", (3, 3): "Kpd", (4, 4): "Mqd",
                        (5, 5): "Nrd", (1, 5): "Yrd", (5, 1): "Nvd", (2, 4): "Zqd",
                        (4, 2): "Mwd"}.items():
        added[i, j] = -c[key]
    rigid = np.diag([mass, mass, mass, c["Ixx"], c["Iyy"], c["Izz"]])
    rigid[0, 4] = rigid[4, 0] = mass * c["zg"]
    rigid[1, 3] = rigid[3, 1] = -mass * c["zg"]
    m_inv = np.linalg.inv(rigid + added)
    x = world.initial_state.copy()
    h = 1.0 / rate
    at_20s = None
    start = time.perf_counter()
    for k in range(int(round(seconds * rate))):
        if k == int(round(20.0 * rate)):
            at_20s = x.copy()
        k1 = prestero_rhs(c, mass, m_inv, x, THRUST, 0.0, 0.0)
        k2 = prestero_rhs(c, mass, m_inv, x + 0.5 * h * k1, THRUST, 0.0, 0.0)
        k3 = prestero_rhs(c, mass, m_inv, x + 0.5 * h * k2, THRUST, 0.0, 0.0)
        k4 = prestero_rhs(c, mass, m_inv, x + h * k3, THRUST, 0.0, 0.0)
        x = x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return time.perf_counter() - start, at_20s


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--quick", action="store_true", help="fewer calls, for a smoke run")
    args = parser.parse_args()
    repeats = 2 if args.quick else args.repeats
    print(f"auvsim {auvsim.__version__}, {os.cpu_count()} cores, load average at start: {load()}")

    calls = 2000 if args.quick else 20000
    py_us, cpp_us = step_overhead(repeats, calls)
    print(f"1. step(command), {calls} control periods of remus_straight (20 substeps each), "
          f"median of {repeats}:\n   Python {py_us:.2f} us/call, C++ {cpp_us:.2f} us/call, "
          f"overhead {py_us - cpp_us:.2f} us/call")

    rtf_py, sim = python_rtf(repeats)
    rtf_cli = cli_rtf(repeats)
    print(f"2. open loop 60 s at 200 Hz / 10 Hz (remus_straight), median of {repeats}:\n"
          f"   Python loop {rtf_py:.0f}x real time, `auvsim run --no-render` {rtf_cli:.0f}x: "
          f"ratio {rtf_py / rtf_cli:.2f}")

    steps = 20 if args.quick else 100
    turns = repeats
    medians, ratio, ratios = vector_scaling(64, steps, turns)
    one, one_cpu, one_batch, one_wall = medians[1]
    two, two_cpu, two_batch, _ = medians[2]
    print(f"3. VectorEnv(64, 'avoid-static-c'), {steps} steps, {turns} turns of 1 then 2 threads:\n"
          f"   1 thread {one:.0f} env steps/s, 2 threads {two:.0f} env steps/s (medians); "
          f"2 / 1 threads per turn {' '.join(f'{r:.2f}' for r in ratios)}: median {ratio:.2f}x\n"
          f"   per CPU second (process time, all threads): 1 thread {one_cpu:.0f}, 2 threads "
          f"{two_cpu:.0f} ({two_cpu / one_cpu:.2f}: what the second thread costs in overhead);\n"
          f"   the C++ batch step alone: {one_batch:.3f} s on 1 thread, {two_batch:.3f} s on 2 "
          f"({one_batch / two_batch:.2f}x, AvoidanceEnv's observations and rewards included); "
          f"the rest of VectorEnv.step (Python: its checks, info, auto-resets) is "
          f"{100 * (1 - one_batch / one_wall):.1f} % of a 1-thread step;\n"
          f"   the wall-clock gain needs a free second core: other sessions' processes share it "
          f"(the kernel's autogroups split the cores between sessions)")
    ceiling, ceilings = two_process_ceiling(64, steps, turns)
    print(f"   the machine's ceiling, two 1-thread processes at once over one alone: per turn "
          f"{' '.join(f'{r:.2f}' for r in ceilings)}: median {ceiling:.2f}x")

    world = auvsim.load_world(STRAIGHT, {"mission.duration": 60})
    seconds = 5.0 if args.quick else 60.0
    rk4_s, x = numpy_rk4_run(world, seconds)
    rk4_s = rk4_s * 60.0 / seconds
    auvsim_s = 60.0 / rtf_py
    print(f"4. pure-numpy RK4 of Prestero's model, 60 s at 200 Hz: {rk4_s:.2f} s wall "
          f"({60.0 / rk4_s:.0f}x real time); auvsim from Python {auvsim_s * 1e3:.1f} ms: "
          f"auvsim is {rk4_s / auvsim_s:.0f}x faster")
    if x is not None:  # the open-loop vehicle is unstable in sway-yaw: compare before 30 s
        row = sim.trajectory[np.searchsorted(sim.trajectory[:, 0], 20.0)]
        print(f"   state at t = 20 s: numpy x = {x[0]:.3f} m, u = {x[6]:.4f} m/s; auvsim "
              f"x = {row[1]:.3f} m, u = {row[7]:.4f} m/s")
    print(f"load average at the end: {load()}")


if __name__ == "__main__":
    main()
