"""Pipeline scripts: an archive's pipeline.py runs only when its SHA-256 is trusted, and then
drives the archive's own services with the runner's steps (pdk run and pickingdk.run_script)."""

import hashlib
import os
import pathlib
import subprocess
import sys

import pytest

import pickingdk

EXAMPLES = pathlib.Path(__file__).parents[2] / "examples" / "python"
sys.path.insert(0, str(EXAMPLES))
from pipeline_script import SCRIPT, pack_with_script  # noqa: E402  (the example's own packing)

SHA = hashlib.sha256(SCRIPT.read_bytes()).hexdigest()


def _pdk(*args):
    cli = os.environ.get("PDK_CLI")
    if not cli:
        pytest.fail("PDK_CLI is not set: run these tests through ctest, which sets it")
    return subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=280)


@pytest.fixture(scope="module")
def script_archive(ground_truth_archive, tmp_path_factory):
    output = tmp_path_factory.mktemp("script") / "demo_script.pdk"
    pack_with_script(ground_truth_archive, SCRIPT, output)
    return output


def _with_script(base, tmp_path, text, name="custom.pdk"):
    script = tmp_path / "pipeline.py"
    script.write_text(text)
    output = tmp_path / name
    pack_with_script(base, script, output)
    return output


def test_validate_says_that_an_archive_holds_code(script_archive, ground_truth_archive):
    done = _pdk("validate", "--archive-only", script_archive)
    assert done.returncode == 0, done.stderr
    assert (f"code: {script_archive} holds a pipeline script, pipeline.py (SHA-256 {SHA})"
            in done.stdout)
    assert f"--trust-script {SHA}" in done.stdout
    plain = _pdk("validate", "--archive-only", ground_truth_archive)
    assert plain.returncode == 0 and "code:" not in plain.stdout
    archive = pickingdk.open_archive(script_archive)
    assert archive.script_sha256 == SHA and archive.script == SCRIPT.read_text()
    assert pickingdk.open_archive(ground_truth_archive).script_sha256 is None


def test_an_untrusted_script_is_refused_naming_file_hash_and_flag(script_archive):
    done = _pdk("run", script_archive, "--cycles", "1")
    assert done.returncode == 1
    assert f"holds a pipeline script, pipeline.py (SHA-256 {SHA})" in done.stderr
    assert f"pass --trust-script {SHA}" in done.stderr
    assert "cycle 1" not in done.stdout


def test_a_tampered_script_is_refused(ground_truth_archive, tmp_path):
    tampered = _with_script(ground_truth_archive, tmp_path,
                            SCRIPT.read_text() + "\nimport os  # added later\n")
    new_sha = pickingdk.open_archive(tampered).script_sha256
    assert new_sha != SHA
    done = _pdk("run", tampered, "--trust-script", SHA, "--cycles", "1")
    assert done.returncode == 1
    assert f"has SHA-256 {new_sha}, not the trusted {SHA}" in done.stderr
    assert "cycle 1" not in done.stdout


def test_a_trusted_script_runs_cycles_on_the_demo_cell(script_archive):
    done = _pdk("run", script_archive, "--trust-script", SHA, "--cycles", "2")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "cycle 1: picked: part" in done.stdout and "cycle 2: picked: part" in done.stdout
    assert "summary: 2 picked, 2 cycles (pipeline script)" in done.stdout


def test_trusting_an_archive_without_a_script_is_refused(ground_truth_archive):
    done = _pdk("run", ground_truth_archive, "--trust-script", "ab" * 32, "--cycles", "1")
    assert done.returncode == 1 and "holds no pipeline script" in done.stderr


def test_a_script_that_raises_is_reported_with_its_line(ground_truth_archive, tmp_path):
    archive = _with_script(ground_truth_archive, tmp_path,
                           "def run(cell, cycles):\n"
                           "    cell.begin_cycle()\n"
                           "    raise RuntimeError('the gripper cable is unplugged')\n")
    sha = pickingdk.open_archive(archive).script_sha256
    done = _pdk("run", archive, "--trust-script", sha)
    assert done.returncode == 1
    assert 'pipeline.py", line 3, in run' in done.stderr
    assert "RuntimeError: the gripper cable is unplugged" in done.stderr
    assert "Fix pipeline.py" in done.stderr


def test_a_script_that_does_not_parse_is_reported_with_its_line(ground_truth_archive, tmp_path):
    archive = _with_script(ground_truth_archive, tmp_path,
                           "def run(cell, cycles):\n    cell.begin_cycle(\n")
    done = _pdk("run", archive, "--trust-script", pickingdk.open_archive(archive).script_sha256)
    assert done.returncode == 1
    assert 'pipeline.py", line 2' in done.stderr and "SyntaxError" in done.stderr
    assert "Fix pipeline.py" in done.stderr


def test_run_script_from_python_checks_the_trust_and_the_script(script_archive,
                                                                ground_truth_archive, tmp_path):
    with pytest.raises(pickingdk.InvalidInputError, match=f"trusted_sha256={SHA}"):
        pickingdk.run_script(script_archive, None)
    events = []
    report = pickingdk.run_script(script_archive, SHA.upper(), cycles=1, on_event=events.append)
    assert report["cycles"] == 1 and report["picks"] == 1 and report["outcomes"] == ["picked"]
    kinds = [e["type"] for e in events]
    for kind in ("cycle_started", "frame_captured", "poses_found", "grasp_chosen",
                 "step_executed", "cycle_finished"):
        assert kind in kinds
    no_run = _with_script(ground_truth_archive, tmp_path, "print('hello')\n", "no_run.pdk")
    with pytest.raises(pickingdk.InvalidInputError, match=r"defines no run\(cell, cycles\)"):
        pickingdk.run_script(no_run, pickingdk.open_archive(no_run).script_sha256)


TRUTH_SCRIPT = '''
import pickingdk

class ScriptTruthLocalizer(pickingdk.Localization):
    """The simulated parts' true poses: a localizer the script brings along."""
    def localize(self, frame):
        return [{"id": t["id"], "pose": t["pose"], "score": t["visible_fraction"]}
                for t in frame.ground_truth if t["visible_fraction"] > 0.5]

# At the top level, before the cell is made: pipeline.json may bind the script's own services.
pickingdk.register_localization("ScriptTruthLocalizer", ScriptTruthLocalizer)

def run(cell, cycles):
    cell.begin_cycle()
    frame = cell.capture()
    poses = cell.localize(frame)
    for step in cell.plan(cell.grasp(frame, poses)[0]):
        cell.move(step)
        cell.tool(step)
    cell.end_cycle("picked", f"part {step.object_id} of {len(poses)} found in Python")
'''


def test_a_script_registers_a_python_service_that_pipeline_json_binds(ground_truth_archive,
                                                                       tmp_path):
    # pack() checks pipeline.json's bindings against this process's registry, as pdk pack does.
    pickingdk.register_localization("ScriptTruthLocalizer", lambda: None)
    folder = tmp_path / "cell"
    archive = pickingdk.open_archive(ground_truth_archive)
    pipeline = archive.pipeline
    pipeline["services"]["localization"] = {"plugin": "ScriptTruthLocalizer", "params": {}}
    archive.pipeline = pipeline
    archive.save(tmp_path / "bound.pdk")
    output = _with_script(tmp_path / "bound.pdk", folder.parent, TRUTH_SCRIPT, "truth.pdk")
    sha = pickingdk.open_archive(output).script_sha256
    done = _pdk("run", output, "--trust-script", sha)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "found in Python" in done.stdout and "summary: 1 picked" in done.stdout


def test_ctrl_c_ends_a_script_and_halts_the_cell(ground_truth_archive, tmp_path):
    import signal
    archive = _with_script(ground_truth_archive, tmp_path,
                           "import time\n"
                           "def run(cell, cycles):\n"
                           "    cell.begin_cycle()\n"
                           "    print('script started', flush=True)\n"
                           "    while True:\n"
                           "        time.sleep(0.05)\n")
    sha = pickingdk.open_archive(archive).script_sha256
    # A session of its own: the signal goes to pdk and the script's process, as Ctrl-C does.
    process = subprocess.Popen([os.environ["PDK_CLI"], "run", str(archive), "--trust-script", sha],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               start_new_session=True)
    try:
        for line in process.stdout:
            if "script started" in line:
                break
        os.killpg(process.pid, signal.SIGINT)
        out, err = process.communicate(timeout=60)
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
    assert process.returncode == 1, err
    assert "pdk: interrupted: the robot and the tool were halted" in err
