"""The built-in controllers as objects, and auvsim.run's controller and seed arguments."""
import numpy as np
import pytest

import auvsim
from conftest import ROOT, STATIC_C


def test_open_loop_controller_replays_the_schedule():
    world = auvsim.load_world(ROOT / "worlds/remus_openloop_turn.yaml")
    controller = auvsim.OpenLoopController(world)
    assert isinstance(controller, auvsim.Controller) and controller.kind == "open_loop"
    command, plan = controller.compute(world.initial_state, 0.0)
    assert command.shape == (3,) and plan.positions.shape == (0, 3)


def test_mpc_controller_on_its_own_plans_around_the_worlds_obstacles():
    world = auvsim.load_world(STATIC_C)
    mpc = auvsim.MpcController(world)
    command, plan = mpc.compute(world.initial_state, 0.0)
    assert command.shape == (3,) and np.all(np.isfinite(command))
    assert plan.positions.shape == (16, 3) and not plan.solve_failed
    assert plan.positions[0] == pytest.approx(world.initial_state[:3])
    assert mpc.metrics()["mpc"]["solves"] == 1


def test_an_mpc_for_a_world_without_mpc_weights_says_what_is_missing():
    world = auvsim.load_world(ROOT / "worlds/remus_straight.yaml")
    with pytest.raises(RuntimeError, match=r"controller\.mpc\.Q"):
        auvsim.MpcController(world)


def test_gp_mpc_controller_trains_its_residual_and_reports_it():
    world = auvsim.load_world(ROOT / "worlds/gp/static_c_gp_mpc.yaml", {
        "controller.gp.training_points": 40, "controller.gp.inducing_points": 10,
        "controller.gp.restarts": 1, "controller.gp.excitation_duration": 8})
    gp = auvsim.GpMpcController(world)
    command, plan = gp.compute(world.initial_state, 0.0)
    assert command.shape == (3,) and plan.positions.shape[1] == 3
    assert "gp" in gp.metrics()


def test_a_controller_that_cannot_be_built_raises():
    world = auvsim.load_world(ROOT / "worlds/remus_straight.yaml")
    with pytest.raises(RuntimeError):
        auvsim.Controller(world, "no_such_kind")


def test_run_with_a_seed_reseeds_as_the_cli_does(tmp_path):
    world = auvsim.load_world(STATIC_C, {"mission.duration": 0.5})
    def cruise(state, t, obstacles):  # steers on the measured heading, so noise matters
        return np.array([2.0, -0.5 * state[5], 0.0])
    a = auvsim.run(world, controller=cruise, out=tmp_path / "a", seed=5)
    auvsim.run(world, controller=cruise, out=tmp_path / "b", seed=5)
    c = auvsim.run(world, controller=cruise, out=tmp_path / "c", seed=6)
    assert a["seed"] == 5 and c["seed"] == 6
    trajectory = lambda name: (tmp_path / name / "trajectory.csv").read_bytes()
    assert trajectory("a") == trajectory("b") != trajectory("c")
