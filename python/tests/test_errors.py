"""One exception class per engine error code, each carrying the engine's message."""

import pathlib

import numpy as np
import pytest

import pickingdk

CODES = ["invalid_input", "invalid_parameter", "not_found", "timeout", "aborted",
         "hardware_fault", "not_connected", "unreachable", "collision", "planning_failed",
         "lost_part", "format_error", "limit_exceeded", "abi_mismatch", "duplicate_name",
         "plugin_error", "unsupported", "internal"]


def test_every_code_has_its_own_class():
    classes = pickingdk.error_classes
    assert sorted(classes) == sorted(CODES)
    assert len(set(classes.values())) == len(CODES)
    for code, cls in classes.items():
        assert issubclass(cls, pickingdk.Error)
        assert cls.code == code  # also on an exception raised from Python code


@pytest.mark.parametrize("code", CODES)
def test_every_code_raises_its_exception(code):
    with pytest.raises(pickingdk.error_classes[code]) as caught:
        pickingdk.raise_engine_error(code, f"what went wrong ({code})")
    assert caught.value.code == code
    assert caught.value.message == f"what went wrong ({code})"
    assert isinstance(caught.value, pickingdk.Error)


def test_builtin_meanings_are_kept():
    with pytest.raises(TimeoutError):
        pickingdk.raise_engine_error("timeout", "no frame within 2 s")
    with pytest.raises(ValueError):
        pickingdk.raise_engine_error("invalid_parameter", "bad")


def test_an_unknown_implementation_is_not_found():
    with pytest.raises(pickingdk.NotFoundError) as caught:
        pickingdk.create("localization", "NoSuchLocalizer")
    assert "NoSuchLocalizer" in caught.value.message
    assert "PPFLocalization" in caught.value.message  # names what is loaded


def test_bad_parameters_list_every_problem_with_its_path():
    with pytest.raises(pickingdk.InvalidParameterError) as caught:
        pickingdk.create("localization", "VirtualLocalization",
                         {"miss_rate": 2, "position_noise": -1})
    paths = {path for path, _ in caught.value.issues}
    assert paths == {"localization.miss_rate", "localization.position_noise"}
    assert "localization.miss_rate" in caught.value.message


def test_engine_errors_from_real_calls(tmp_path):
    with pytest.raises(pickingdk.NotFoundError):
        pickingdk.open_archive(tmp_path / "missing.pdk")
    not_an_archive = tmp_path / "text.pdk"
    not_an_archive.write_text("not a zip")
    with pytest.raises(pickingdk.FormatError):
        pickingdk.open_archive(not_an_archive)
    with pytest.raises(pickingdk.InvalidInputError):
        pickingdk.Frame.from_points(np.zeros((5, 2), np.float32))
    with pytest.raises(pickingdk.InvalidInputError):  # not a rigid transform
        pickingdk.Frame.from_points(np.zeros((5, 3)), world_from_camera=np.ones((4, 4)))


def test_services_refuse_what_they_cannot_do(demo_archive):
    archive = pickingdk.open_archive(demo_archive)
    localizer = pickingdk.create("localization", "VirtualLocalization", archive=archive,
                                 connect=False)
    with pytest.raises(pickingdk.UnsupportedError):
        localizer.capture3d()
    with pytest.raises(pickingdk.NotConnectedError):
        localizer.localize(pickingdk.Frame.from_points(np.zeros((3, 3), np.float32)))
