"""auvsim.Simulation: stepping, queries, determinism, metrics and the run folder."""
import json
import pathlib

import numpy as np
import pytest

import auvsim
from conftest import STATIC_C

CRUISE = np.array([2.0, 0.0, 0.0])  # thrust N, rudder, stern


def short_world(**extra):
    return auvsim.load_world(STATIC_C, {"mission.duration": 3, **extra})


def run_commands(sim, seed, steps=10):
    sim.reset(seed)
    states = []
    for _ in range(steps):
        sim.step(CRUISE)
        states.append(sim.measured_state.copy())
    return np.array(states)


def test_step_advances_one_control_period_and_states_are_12_numbers():
    sim = auvsim.Simulation(short_world())
    obs = sim.reset(seed=3)
    assert obs.shape == (12,) and obs.dtype == np.float64
    assert sim.time == 0.0
    sim.step(CRUISE)
    assert sim.time == pytest.approx(0.1)
    assert sim.state.shape == (12,) and sim.measured_state.shape == (12,)
    # trajectory.csv's order: x y z phi theta psi u v w p q r; 5 m deep, going ahead
    assert sim.state[2] == pytest.approx(5.0, abs=0.05)
    assert sim.state[6] > 1.0
    assert list(sim.actuators) == pytest.approx([2.0, 0.0, 0.0])


def test_state_is_a_read_only_live_view():
    sim = auvsim.Simulation(short_world())
    view = sim.state
    x0 = view[0]
    with pytest.raises(ValueError):
        view[0] = 1.0
    sim.step(CRUISE)
    assert view[0] > x0  # follows the simulation without a new query


def test_reset_with_the_same_seed_repeats_and_other_seeds_differ():
    sim = auvsim.Simulation(short_world())
    a = run_commands(sim, 7)
    b = run_commands(sim, 7)
    c = run_commands(sim, 8)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


def test_advance_uses_the_worlds_controller_and_records_its_plan():
    sim = auvsim.Simulation(short_world())
    assert sim.last_plan is None
    sim.advance(0.5)
    assert sim.time == pytest.approx(0.5)
    plan = sim.last_plan
    assert plan.positions.shape == (16, 3)  # horizon 15: stages 0..15
    assert plan.command.shape == (3,)
    assert isinstance(plan.constraints, list)
    assert set(plan.constraints[0]) == {"obstacle", "shape", "center", "radii", "orientation"}
    assert list(plan.constraints[0]["orientation"]) == [1.0, 0.0, 0.0, 0.0]  # a world ellipsoid


def test_obstacles_clearance_and_flags():
    sim = auvsim.Simulation(short_world())
    obstacles = sim.obstacles
    assert [o.id for o in obstacles] == [0, 1, 2]
    assert obstacles[0].kind == "cylinder"
    assert list(obstacles[0].position) == [39.0, 35.5, 5.0]
    sim.step(CRUISE)
    assert 0.0 < sim.clearance < 30.0
    assert not sim.collided and not sim.goal_reached and not sim.done


def test_run_ends_at_the_duration_with_metrics_as_metrics_json(tmp_path):
    sim = auvsim.Simulation(short_world())
    while not sim.done:
        sim.step(CRUISE)
    assert sim.stop_reason == "duration"
    assert sim.time == pytest.approx(3.0)
    metrics = sim.metrics
    sim.write_run(tmp_path)
    written = json.loads((tmp_path / "metrics.json").read_text())
    volatile = {"wall_time_s", "real_time_factor"}
    assert {k: v for k, v in metrics.items() if k not in volatile} == \
        {k: v for k, v in written.items() if k not in volatile}
    assert metrics["collisions"] == 0 and metrics["sim_time_s"] == pytest.approx(3.0)
    for name in ["trajectory.csv", "plan.csv", "constraints.csv", "metrics.json",
                 "world.resolved.yaml", "run.log"]:
        assert (tmp_path / name).exists(), name
    rows = np.loadtxt(tmp_path / "trajectory.csv", delimiter=",", skiprows=1)
    assert np.allclose(rows, sim.trajectory)
    assert sim.trajectory_columns[:13] == ["t", *auvsim.STATE_NAMES]


def test_duration_and_goal_options():
    sim = auvsim.Simulation(auvsim.load_world(STATIC_C), duration=0.3)
    while not sim.done:
        sim.step(CRUISE)
    assert sim.time == pytest.approx(0.3)


def test_user_plan_is_recorded(tmp_path):
    sim = auvsim.Simulation(short_world())
    plan = auvsim.Plan(CRUISE, positions=[[0, 0, 5], [1, 0, 5]])
    sim.step(CRUISE, plan)
    sim.write_run(tmp_path)
    lines = (tmp_path / "plan.csv").read_text().splitlines()
    assert lines[0] == "t,stage,x,y,z" and lines[1:] == ["0,0,0,0,5", "0,1,1,0,5"]


def test_render_returns_an_rgb_frame_of_the_world():
    sim = auvsim.Simulation(short_world())
    sim.step(CRUISE)
    frame = sim.render(width=160, height=120)
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    assert frame.std() > 5  # a picture, not a blank


def test_render_run_rerenders_a_run_folder(tmp_path):
    world = auvsim.load_world(STATIC_C, {"mission.duration": 0.5, "render.width": 64,
                                         "render.height": 48, "render.fps": 30,
                                         "render.frames": True})
    metrics = auvsim.run(world, controller=lambda s, t, o: CRUISE, out=tmp_path)
    assert metrics["sim_time_s"] == pytest.approx(0.5)
    report = auvsim.render_run(tmp_path, video=False)
    assert report["frames"] == 16  # 0.5 s at 30 fps: floor(15) + 1
    assert (tmp_path / "frames/frame_00015.png").exists()


def test_write_run_with_render_writes_video_and_plots(tmp_path):
    sim = auvsim.Simulation(auvsim.load_world(STATIC_C, {"mission.duration": 0.5}))
    while not sim.done:
        sim.step(CRUISE)
    report = sim.write_run(tmp_path, render=True)
    assert report["frames"] == 11  # headless_outputs.yaml: 20 fps, 0.5 s
    assert report["plots"] and all(pathlib.Path(p).exists() for p in report["plots"])
    assert report["video"] is None or pathlib.Path(report["video"]).exists()
    assert (tmp_path / "metrics.json").exists()
