"""Shared fixtures: the demo archives the build packs (ctest passes their paths)."""

import os
import pathlib

import pytest

try:
    import pickingdk  # noqa: F401  (the module under test, from the build tree)
except ImportError as error:
    raise pytest.UsageError(
        f"cannot import pickingdk ({error}): build the pickingdk target and run with "
        "PYTHONPATH=<build>/python /usr/bin/python3, or through ctest -R python_") from error


def _archive(variable):
    value = os.environ.get(variable)
    if not value:
        pytest.fail(f"{variable} is not set: run these tests through ctest "
                    "(ctest --test-dir build -R python_), which sets it")
    path = pathlib.Path(value)
    if not path.is_file():
        pytest.fail(f"{path} does not exist: build the pdk_demo_archive target first")
    return path


@pytest.fixture(scope="session")
def demo_archive():
    """The demo cell with perception (VirtualCapture, PPFLocalization, ...)."""
    return _archive("PDK_DEMO_ARCHIVE")


@pytest.fixture(scope="session")
def ground_truth_archive():
    """The demo cell told where the parts are (VirtualLocalization, VirtualGrasping)."""
    return _archive("PDK_DEMO_GROUND_TRUTH_ARCHIVE")
