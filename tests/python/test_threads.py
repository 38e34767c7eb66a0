"""The GIL is released while C++ steps: two Python threads stepping two simulations overlap."""
import sys
import threading

import numpy as np

import auvsim
from conftest import ROOT


def test_two_threads_step_two_simulations_at_once():
    world = auvsim.load_world(ROOT / "worlds/remus_straight.yaml")
    long_run = auvsim.Simulation(world, duration=4000.0)
    short_steps = auvsim.Simulation(world, duration=4000.0)
    started, finished = threading.Event(), threading.Event()
    steps_during = []

    def stepper():
        started.wait()
        count = 0
        while not finished.is_set():
            short_steps.step(np.array([5.0, 0.0, 0.0]))
            count += 1
        steps_during.append(count)

    # No forced GIL hand-over: the other thread can run only when this one releases the GIL.
    # Were it held through advance(), the other would first run after finished.set(), step 0
    # times; released, it steps all along the call.
    interval = sys.getswitchinterval()
    sys.setswitchinterval(100.0)
    try:
        other = threading.Thread(target=stepper)
        other.start()
        started.set()
        long_run.advance(3000.0)  # one call: 30000 control periods in C++
        finished.set()
        other.join()
    finally:
        sys.setswitchinterval(interval)
    assert steps_during[0] > 10, steps_during
    assert long_run.time >= 2999.0


def test_one_simulation_stepped_from_two_threads_raises_instead_of_racing():
    world = auvsim.load_world(ROOT / "worlds/remus_straight.yaml")
    sim = auvsim.Simulation(world, duration=4000.0)
    long_call_done = threading.Event()

    def long_call():
        while True:
            try:
                sim.advance(3000.0)
                break
            except RuntimeError:  # the main thread held it just then; try again
                continue
        long_call_done.set()

    other = threading.Thread(target=long_call)
    other.start()
    refused = None
    while not long_call_done.is_set():
        try:
            sim.step(np.array([5.0, 0.0, 0.0]))
        except RuntimeError as e:
            refused = e
            break
    other.join()
    assert refused is not None and "another thread" in str(refused)
    assert "another thread" not in sim.log
