"""Every bad input raises the documented Python exception (and the simulation is unchanged)."""
import math

import numpy as np
import pytest

import auvsim
from conftest import STATIC_C


def fresh():
    return auvsim.Simulation(auvsim.load_world(STATIC_C, {"mission.duration": 1}))


def finished():
    sim = auvsim.Simulation(auvsim.load_world(STATIC_C, {"mission.duration": 0.2}))
    while not sim.done:
        sim.step([1.0, 0.0, 0.0])
    return sim


def mpc():
    return auvsim.MpcController(auvsim.load_world(STATIC_C))


CASES = [
    # (name, make the object, the call, exception, message pattern)
    ("command too short", fresh, lambda s: s.step([1.0, 0.0]), ValueError, r"shape \(3,\), got shape \(2,\)"),
    ("command too long", fresh, lambda s: s.step(np.zeros(4)), ValueError, r"got shape \(4,\)"),
    ("command 2-D", fresh, lambda s: s.step(np.zeros((1, 3))), ValueError, r"got shape \(1, 3\)"),
    ("command scalar", fresh, lambda s: s.step(1.0), ValueError, r"got shape \(\)"),
    ("command NaN", fresh, lambda s: s.step([math.nan, 0, 0]), ValueError, r"command\[0\] is nan"),
    ("command inf", fresh, lambda s: s.step([1, math.inf, 0]), ValueError, r"command\[1\] is inf"),
    ("command text", fresh, lambda s: s.step("fast"), (TypeError, ValueError), r"command"),
    ("command None-filled", fresh, lambda s: s.step([None, 0, 0]), (TypeError, ValueError), r""),
    ("step after done", finished, lambda s: s.step([1, 0, 0]), auvsim.SimulationDone, r"run is over \(duration"),
    ("built-in step after done", finished, lambda s: s.step(), auvsim.SimulationDone, r"reset\(\)"),
    ("advance after done", finished, lambda s: s.advance(1.0), auvsim.SimulationDone, r"run is over"),
    ("advance negative", fresh, lambda s: s.advance(-1.0), ValueError, r">= 0"),
    ("advance NaN", fresh, lambda s: s.advance(math.nan), ValueError, r"finite"),
    ("render too small", fresh, lambda s: s.render(width=1, height=1), ValueError, r"outside 2\.\.8192"),
    ("render unknown camera", fresh, lambda s: s.render(width=8, height=8, camera="side"), ValueError, r"side"),
    ("plan of a wrong shape", fresh, lambda s: auvsim.Plan([1, 0, 0], positions=[1, 2]), ValueError, r"\(stages, 3\)"),
    ("measured state too short", mpc, lambda c: c.compute(np.zeros(6), 0.0), ValueError, r"shape \(12,\)"),
    ("measured state NaN", mpc, lambda c: c.compute(np.full(12, math.nan), 0.0), ValueError, r"non-finite"),
    ("applied of a wrong size", mpc, lambda c: c.compute(np.zeros(12), 0.0, applied=[1.0]), ValueError, r"compute\(applied\)"),
    ("duration negative", lambda: None, lambda _: auvsim.Simulation(auvsim.load_world(STATIC_C), duration=-1), ValueError, r"positive"),
    ("not a world", lambda: None, lambda _: auvsim.Simulation("worlds/paper/static_c.yaml"), TypeError, r""),
    ("overrides as one string", lambda: None, lambda _: auvsim.load_world(STATIC_C, "noise.seed=1"), TypeError, r"single string"),
    ("override of an unknown key", lambda: None, lambda _: auvsim.load_world(STATIC_C, {"mission.durationn": 1}), auvsim.WorldError, r"durationn"),
]


@pytest.mark.parametrize("name,make,call,error,pattern", CASES, ids=[c[0] for c in CASES])
def test_bad_input_raises(name, make, call, error, pattern):
    target = make()
    before = target.time if isinstance(target, auvsim.Simulation) else None
    with pytest.raises(error, match=pattern):
        call(target)
    if before is not None:
        assert target.time == before  # nothing changed


def test_a_simulation_still_steps_after_a_rejected_command():
    sim = fresh()
    with pytest.raises(ValueError):
        sim.step([math.nan, 0, 0])
    sim.step([1.0, 0.0, 0.0])
    assert sim.time == pytest.approx(0.1)
