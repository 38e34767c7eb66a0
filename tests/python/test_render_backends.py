"""sim.render() and auvsim.render_run follow render.backend like `auvsim run`: auto prefers EGL and
falls back to OSMesa; each backend draws the same picture (both are llvmpipe)."""
import numpy as np
import pytest

import auvsim
from conftest import STATIC_C

CRUISE = np.array([2.0, 0.0, 0.0])  # thrust N, rudder, stern


def stepped_sim(**overrides):
    sim = auvsim.Simulation(auvsim.load_world(STATIC_C, {"mission.duration": 3, **overrides}))
    for _ in range(5):
        sim.step(CRUISE)
    return sim


def yellow_pixels(frame):
    r, g, b = (frame[..., k].astype(int) for k in range(3))
    return int(np.count_nonzero((r > 90) & (g > 70) & (b < g // 2 + 20)))


def test_backends_are_egl_and_osmesa():
    assert list(auvsim.RENDER_BACKENDS) == ["egl", "osmesa"]


@pytest.mark.parametrize("backend", auvsim.RENDER_BACKENDS)
def test_sim_render_draws_the_vehicle_on_each_backend(backend):
    sim = stepped_sim()
    frame = sim.render(width=160, height=120, camera="chase", backend=backend)
    assert sim.render_backend == backend
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    assert frame.std() > 5  # a picture, not a blank
    # The hull, which the chase camera keeps below the centre (the overlay, whose attitude
    # indicator has a yellow symbol too, ends above row 60 at this size): 73 pixels here.
    assert yellow_pixels(frame[60:]) > 40


def test_backends_draw_the_same_frame():
    frames = [stepped_sim().render(width=160, height=120, camera="chase", backend=b)
              for b in auvsim.RENDER_BACKENDS]
    delta = np.abs(frames[0].astype(int) - frames[1].astype(int)).max(axis=2)
    assert np.count_nonzero(delta > 6) <= 0.01 * delta.size  # the golden-image tolerance


@pytest.mark.parametrize("setting, used", [("auto", "egl"), ("egl", "egl"), ("osmesa", "osmesa")])
def test_sim_render_follows_the_worlds_backend(setting, used):
    sim = stepped_sim(**{"render.backend": setting})
    assert sim.render_backend is None
    sim.render(width=32, height=24)
    assert sim.render_backend == used


def test_sim_render_switches_backend_when_asked():
    sim = stepped_sim(**{"render.backend": "osmesa"})
    sim.render(width=32, height=24)
    sim.render(width=32, height=24, backend="egl")
    assert sim.render_backend == "egl"


def test_sim_render_rejects_an_unknown_backend():
    with pytest.raises(auvsim.RenderError, match=r"unknown GL backend 'vulkan'.*egl, osmesa"):
        stepped_sim().render(width=32, height=24, backend="vulkan")


@pytest.mark.parametrize("setting, override, used",
                         [("osmesa", None, "osmesa"), ("auto", None, "egl"),
                          ("egl", "osmesa", "osmesa")])
def test_render_run_follows_the_worlds_backend_or_the_override(tmp_path, setting, override, used):
    world = auvsim.load_world(STATIC_C, {"mission.duration": 0.2, "render.width": 32,
                                         "render.height": 24, "render.fps": 10,
                                         "render.frames": True, "render.backend": setting})
    auvsim.run(world, controller=lambda s, t, o: CRUISE, out=tmp_path)
    report = auvsim.render_run(tmp_path, video=False, plots=False, backend=override)
    assert report["gl_backend"] == used
    assert report["frames"] == 3 and (tmp_path / "frames/frame_00002.png").exists()
