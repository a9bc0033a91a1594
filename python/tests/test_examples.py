"""The scripts of examples/python run as documented."""

import pathlib
import subprocess
import sys

EXAMPLES = pathlib.Path(__file__).parents[2] / "examples" / "python"


def _run(script, *args):
    done = subprocess.run([sys.executable, str(EXAMPLES / script), *map(str, args)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_localize_virtual_frame(demo_archive):
    out = _run("localize_virtual_frame.py", demo_archive)
    assert "parts found" in out and "from the nearest true part" in out


def test_run_cycles(ground_truth_archive):
    out = _run("run_cycles.py", ground_truth_archive, 1)
    assert "1 cycles, 1 picked" in out
