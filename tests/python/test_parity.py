"""The built-in MPC driven from Python writes the same trajectory.csv, byte for byte, as
`auvsim run WORLD --no-render` for the same world and seed."""
import auvsim
import numpy as np
from conftest import STATIC_C, run_cli

OVERRIDES = {"mission.duration": 8}


def cli_trajectory(cli, tmp_path):
    out = tmp_path / "cli"
    result = run_cli(cli, STATIC_C, out, "mission.duration=8")
    assert result.returncode in (0, 1), result.stderr  # 1: an expectation (goal) not met in 8 s
    return (out / "trajectory.csv").read_bytes()


def test_run_with_the_worlds_controller_matches_the_cli(cli, tmp_path):
    expected = cli_trajectory(cli, tmp_path)
    metrics = auvsim.run(auvsim.load_world(STATIC_C, OVERRIDES), out=tmp_path / "py")
    assert (tmp_path / "py/trajectory.csv").read_bytes() == expected
    assert (tmp_path / "py/plan.csv").read_bytes() == (tmp_path / "cli/plan.csv").read_bytes()
    assert metrics["sim_time_s"] == 8.0


def test_python_loop_calling_mpc_compute_matches_the_cli(cli, tmp_path):
    expected = cli_trajectory(cli, tmp_path)
    world = auvsim.load_world(STATIC_C, OVERRIDES)
    mpc = auvsim.MpcController(world)
    sim = auvsim.Simulation(world)
    while not sim.done:
        command, plan = mpc.compute(sim.measured_state, sim.time, sim.obstacles,
                                    applied=sim.actuators)
        sim.step(command, plan)
    sim.write_run(tmp_path / "loop")
    assert (tmp_path / "loop/trajectory.csv").read_bytes() == expected
    assert (tmp_path / "loop/constraints.csv").read_bytes() == \
        (tmp_path / "cli/constraints.csv").read_bytes()
    assert mpc.metrics()["mpc"]["solves"] == 80
    # solves.csv: the same steps and iterations as the CLI's (wall times differ run to run).
    loop_solves = np.loadtxt(tmp_path / "loop/solves.csv", delimiter=",", skiprows=1)
    cli_solves = np.loadtxt(tmp_path / "cli/solves.csv", delimiter=",", skiprows=1)
    assert loop_solves.shape == (80, 5)
    assert np.array_equal(loop_solves[:, [0, 2, 3, 4]], cli_solves[:, [0, 2, 3, 4]])


def test_run_with_a_controller_object_matches_too(cli, tmp_path):
    expected = cli_trajectory(cli, tmp_path)
    world = auvsim.load_world(STATIC_C, OVERRIDES)
    auvsim.run(world, controller=auvsim.MpcController(world), out=tmp_path / "obj")
    assert (tmp_path / "obj/trajectory.csv").read_bytes() == expected
