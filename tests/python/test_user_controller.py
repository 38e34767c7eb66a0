"""A user's own controller from Python: a depth-and-heading PD reaches the goal."""
import math

import numpy as np

import auvsim


def pd_controller(goal):
    """Steer at the goal, hold its depth: 15 lines of numpy."""
    def control(state, t, obstacles):
        x, y, z, phi, theta, psi, u, v, w, p, q, r = state
        bearing = math.atan2(goal[1] - y, goal[0] - x)
        heading_error = math.atan2(math.sin(bearing - psi), math.cos(bearing - psi))
        rudder = -(1.2 * heading_error - 0.8 * r)
        pitch_wanted = np.clip(-0.3 * (goal[2] - z), -0.3, 0.3)
        stern = 1.5 * (theta - pitch_wanted) + 0.8 * q
        return np.array([3.0, rudder, stern])
    return control


def test_pd_controller_reaches_the_goal_in_an_obstacle_free_world(obstacle_free_world, tmp_path):
    world = obstacle_free_world
    metrics = auvsim.run(world, controller=pd_controller(world.goal), out=tmp_path)
    assert metrics["goal_reached"] is True, metrics
    assert metrics["controller"] == "python:pd_controller.<locals>.control"
    assert metrics["collisions"] == 0
    assert metrics["final_goal_distance_m"] <= 1.0
    assert (tmp_path / "trajectory.csv").exists()


def test_a_controller_that_raises_ends_the_run_as_a_fault(obstacle_free_world, tmp_path):
    def broken(state, t, obstacles):
        if t > 0.25:
            raise RuntimeError("sensor lost")
        return np.array([1.0, 0.0, 0.0])
    try:
        auvsim.run(obstacle_free_world, controller=broken, out=tmp_path)
    except RuntimeError as e:
        assert "sensor lost" in str(e)
    else:
        raise AssertionError("the controller's exception was swallowed")
    import json
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["stop_reason"] == "fault" and metrics["completed"] is False
    assert metrics["controller"].startswith("python:")
    assert "sensor lost" in (tmp_path / "run.log").read_text()
