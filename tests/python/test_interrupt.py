"""Ctrl-C reaches Python during long C++ calls: advance() stops between two periods, run()
stops as `auvsim run` does on SIGINT (files written, completed: false). Both raise
KeyboardInterrupt."""
import json
import os
import signal
import threading

import pytest

import auvsim
from conftest import ROOT


def interrupt_soon():
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_stops_a_long_advance():
    world = auvsim.load_world(ROOT / "worlds/remus_straight.yaml")
    sim = auvsim.Simulation(world, duration=1e6)  # minutes of C++ if nothing stopped it
    timer = interrupt_soon()
    with pytest.raises(KeyboardInterrupt):
        sim.advance(1e6 - 1)
    timer.join()
    assert 0 < sim.time < 1e5 and not sim.done
    sim.step([3.86, 0.0, 0.0])  # still usable


def test_ctrl_c_stops_run_and_keeps_its_files(tmp_path):
    world = auvsim.load_world(ROOT / "worlds/remus_straight.yaml", {"mission.duration": 1e6})
    timer = interrupt_soon()
    with pytest.raises(KeyboardInterrupt):
        auvsim.run(world, out=tmp_path)
    timer.join()
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["completed"] is False and metrics["stop_reason"] == "interrupted"
    assert (tmp_path / "trajectory.csv").exists()
