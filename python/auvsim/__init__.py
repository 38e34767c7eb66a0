"""auvsim from Python: worlds, the closed loop, the built-in controllers, rendering and
Gymnasium-style environments (auvsim.envs). API reference: python/README.md.

    import auvsim
    world = auvsim.load_world("worlds/paper/static_c.yaml", overrides={"noise.seed": 3})
    sim = auvsim.Simulation(world)
    sim.reset(seed=3)
    while not sim.done:
        sim.step(my_controller(sim.measured_state, sim.time))
    print(sim.metrics)
    sim.write_run("runs/mine")
"""
import json as _json
import os as _os
import pathlib as _pathlib

from . import _auvsim
from ._auvsim import (  # noqa: F401  (re-exported API)
    RENDER_BACKENDS,
    Controller,
    Obstacle,
    Plan,
    RenderError,
    Simulation,
    SimulationDone,
    World,
    WorldError,
    plot_runs,
    render_run,
)

__version__ = _auvsim.__version__
__all__ = [
    "World", "WorldError", "load_world", "load_world_string", "Simulation", "SimulationDone",
    "Plan", "Obstacle", "Controller", "MpcController", "GpMpcController", "OpenLoopController",
    "BuiltInController", "run", "render_run", "plot_runs", "RenderError", "VectorEnv",
    "STATE_NAMES", "RENDER_BACKENDS",
]

STATE_NAMES = ("x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r")


def _override_strings(overrides):
    """{"a.b": value} or ["a.b=value"] -> ["a.b=value"], values written as YAML (JSON is YAML)."""
    if overrides is None:
        return []
    if isinstance(overrides, str):
        raise TypeError("overrides: expected a dict {key: value} or a list of 'key=value' strings, "
                        "got a single string")
    if isinstance(overrides, dict):
        out = []
        for key, value in overrides.items():
            if hasattr(value, "tolist"):  # numpy scalars and arrays
                value = value.tolist()
            out.append(f"{key}={_json.dumps(value)}")
        return out
    return [str(o) for o in overrides]


def load_world(path, overrides=None):
    """Loads, validates and compiles a world file, as `auvsim run PATH --set k=v ...` does.

    overrides: {"dotted.key": value} or ["dotted.key=value", ...]. Raises WorldError (a
    ValueError) whose message is "file:line:col: key: expected ..., got ..." and whose
    attributes are file, line, column and key."""
    return _auvsim._load_world(_os.fspath(path), _override_strings(overrides))


def load_world_string(text, name="world.yaml", overrides=None, base_dir="."):
    """Like load_world for YAML text; includes and meshes resolve relative to base_dir, and
    messages name `name`."""
    return _auvsim._load_world_string(text, name, _override_strings(overrides),
                                      _os.fspath(base_dir))


def _as_world(world):
    if isinstance(world, World):
        return world
    if isinstance(world, (str, _os.PathLike)):
        return load_world(world)
    raise TypeError(f"expected an auvsim.World or a world file path, got {type(world).__name__}")


class MpcController(Controller):
    """The MPC of the world's controller.mpc block (Ipopt): compute(measured_state, t,
    obstacles=None, applied=None) -> (command, Plan)."""

    def __init__(self, world):
        super().__init__(_as_world(world), "mpc")


class GpMpcController(Controller):
    """GP-MPC with the world's controller.gp residual (loaded from controller.gp.model, or
    trained in-run, which takes a while)."""

    def __init__(self, world):
        super().__init__(_as_world(world), "gp_mpc")


class OpenLoopController(Controller):
    """The world's controller.schedule replayed by time."""

    def __init__(self, world):
        super().__init__(_as_world(world), "open_loop")


class BuiltInController(Controller):
    """The controller the world asks for (controller.kind)."""

    def __init__(self, world):
        world = _as_world(world)
        super().__init__(world, world.controller_kind)


def _call_controller(controller, sim):
    """One command from a user controller: an object with compute(...) like the built-in ones,
    or a callable fn(measured_state, t, obstacles) returning a command or (command, Plan)."""
    if isinstance(controller, Controller):  # a built-in one also sees the applied inputs
        out = controller.compute(sim.measured_state, sim.time, sim.obstacles,
                                 applied=sim.actuators)
    elif hasattr(controller, "compute"):
        out = controller.compute(sim.measured_state, sim.time, sim.obstacles)
    else:
        out = controller(sim.measured_state, sim.time, sim.obstacles)
    if isinstance(out, tuple) and len(out) == 2 and (out[1] is None or isinstance(out[1], Plan)):
        return out
    return out, None


def run(world, controller=None, out=None, seed=None, render=False, duration=None):
    """Runs a world to its end and writes the standard run folder into `out` (default
    runs/<world name>); returns the metrics dict (metrics.json).

    Without `controller` this is `auvsim run WORLD --out OUT --no-render` (render=True renders
    as `auvsim run` does). With `controller` — a callable fn(measured_state, t, obstacles) that
    returns a command or (command, Plan), or an object with such a compute method, e.g. a
    built-in controller — the loop runs in Python. An exception from the controller ends the run
    as a fault: the folder is written (metrics say so) and the exception is raised again.
    `seed` reseeds like `--seed` (default: the world's noise.seed)."""
    world = _as_world(world)
    if seed is not None:
        world = load_world_string(world.yaml, _pathlib.Path(world.file).name or "world.yaml",
                                  {"noise.seed": int(seed)},
                                  _pathlib.Path(world.file).parent if world.file else ".")
    out = _pathlib.Path(out) if out is not None else _pathlib.Path("runs") / world.name
    if controller is None and duration is None:
        metrics, _exit_code, _report = _auvsim._run_world(world, _os.fspath(out), bool(render))
        return metrics
    sim = Simulation(world, duration=duration)
    failure = None
    while not sim.done:
        if controller is None:
            sim.step()
            continue
        try:
            command, plan = _call_controller(controller, sim)
            sim.step(command, plan)
        except Exception as e:  # noqa: BLE001  (recorded, then raised again)
            sim.fault(f"python controller raised {type(e).__name__}: {e}")
            failure = e
            break
    metrics = sim.finish()
    sim.write_run(_os.fspath(out), render=False)
    if controller is not None:
        # The engine names the world's controller.kind; this run was driven from Python.
        metrics["controller"] = f"python:{_controller_name(controller)}"
        _rewrite_json(out / "metrics.json", metrics)
    if render:
        render_run(out)
    if failure is not None:
        raise failure
    return metrics


def _controller_name(controller):
    if isinstance(controller, Controller):
        return controller.kind
    return getattr(controller, "__qualname__", None) or type(controller).__name__


def _rewrite_json(path, value):
    """Replaces a file atomically (temporary name, then rename), as the engine writes."""
    temporary = path.with_name(path.name + ".tmp")
    temporary.write_text(_json.dumps(value, indent=2) + "\n")
    _os.replace(temporary, path)


from . import envs  # noqa: E402,F401  (auvsim.envs; needs the names above)
from .envs import VectorEnv  # noqa: E402
