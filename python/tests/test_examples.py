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


def test_numpy_localization_in_the_demo_pipeline(ground_truth_archive):
    out = _run("numpy_localization.py", ground_truth_archive, 1)
    assert "parts fitted" in out and "1 cycles, 1 picked" in out


def test_sweep_plot(demo_archive, tmp_path):
    out = _run("sweep_plot.py", demo_archive, tmp_path, 1)
    png = tmp_path / "sweep_PPFLocalization_sampling_factor.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "sweep_PPFLocalization_sampling_factor.csv").read_text().count("\n") == 4
    assert "sampling_factor 30 %: recall" in out


def test_pipeline_script(ground_truth_archive, tmp_path):
    output = tmp_path / "demo_script.pdk"
    out = _run("pipeline_script.py", ground_truth_archive, output, 1)
    assert f"run it with: pdk run {output} --trust-script " in out
    assert "1 cycles, 1 picked" in out
