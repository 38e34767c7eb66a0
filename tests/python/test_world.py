"""Worlds from Python: the CLI's loader, its overrides and its strict errors."""
import pytest

import auvsim
from conftest import ROOT, STATIC_C


def test_load_world_reads_the_file_with_its_includes():
    world = auvsim.load_world(STATIC_C)
    assert world.name == "static_c"
    assert world.controller_kind == "mpc"
    assert world.num_inputs == 3
    assert world.input_names == ["thrust", "rudder", "stern"]
    assert len(world.obstacles) == 3 and world.obstacles[0]["kind"] == "cylinder"
    assert list(world.goal) == [49.0, 40.0, 5.0]
    assert world.input_high[0] == pytest.approx(4.4)  # horizontal.base.yaml's thrust limit


@pytest.mark.parametrize("overrides", [{"noise.seed": 3, "mission.duration": 8.5},
                                       ["noise.seed=3", "mission.duration=8.5"]])
def test_overrides_as_dict_or_strings(overrides):
    world = auvsim.load_world(STATIC_C, overrides)
    assert world.seed == 3 and world.duration == 8.5


def test_resolved_yaml_loads_back_to_the_same_world():
    world = auvsim.load_world(STATIC_C, {"mission.duration": 8})
    again = auvsim.load_world_string(world.yaml, "static_c.yaml", base_dir=STATIC_C.parent)
    def keys(text):  # the header comments name where it came from; the keys must agree
        return [line for line in text.splitlines() if not line.lstrip().startswith("#")]
    assert keys(again.yaml) == keys(world.yaml)
    assert again.duration == 8


def test_world_error_carries_file_line_column_and_key():
    text = "mission:\n  duration: 10\n  durration: 5\n"
    with pytest.raises(auvsim.WorldError) as caught:
        auvsim.load_world_string(text, "mine.yaml")
    message = str(caught.value)
    assert message.startswith("mine.yaml:3:")
    assert "durration" in message
    error = caught.value
    assert (error.file, error.line) == ("mine.yaml", 3) and error.column > 0
    assert "durration" in error.key
    assert isinstance(error, ValueError)


def test_world_error_for_a_bad_value_says_expected_and_got():
    with pytest.raises(auvsim.WorldError, match=r"mission\.duration.*expected.*got"):
        auvsim.load_world(STATIC_C, {"mission.duration": -1})


def test_world_error_for_a_missing_file():
    with pytest.raises(auvsim.WorldError, match="no_such_world.yaml"):
        auvsim.load_world(ROOT / "worlds/no_such_world.yaml")


def test_reference_positions_are_vectorised():
    world = auvsim.load_world(ROOT / "worlds/paper/track_spiral_feasible.yaml")
    assert world.has_reference
    one = world.reference_position(2.0)
    many = world.reference_position([0.0, 2.0])
    assert one.shape == (3,) and many.shape == (2, 3)
    assert list(many[1]) == list(one)
