"""The pipeline runner from Python: events to a callback, stop, pause, emergency stop, Ctrl-C."""

import signal
import threading
import time

import pytest

import pickingdk


def _runner(archive_path, real_time_factor=0.0, part_count=3):
    archive = pickingdk.open_archive(archive_path)
    pipeline = archive.pipeline
    for camera in ("capture3d", "capture2d"):  # one device serves both
        pipeline["services"][camera]["params"].update(part_count=part_count, resolution_scale=0.5)
    pipeline["services"]["robot_control"]["params"]["real_time_factor"] = real_time_factor
    archive.pipeline = pipeline
    return pickingdk.Runner(archive)


def _halted(runner):
    """The robot stands still: its joints do not change over a tenth of a second."""
    before = runner.robot_joints()
    time.sleep(0.1)
    return before and runner.robot_joints() == before


def test_a_run_reports_its_events_to_python(ground_truth_archive):
    runner = _runner(ground_truth_archive)
    events = []
    report = runner.run(cycles=1, on_event=events.append)
    kinds = [e["type"] for e in events]
    assert kinds[0] == "state_changed" and events[0]["state"] == "running"
    for kind in ("cycle_started", "frame_captured", "poses_found", "grasp_chosen",
                 "trajectory_planned", "step_executed", "cycle_finished"):
        assert kind in kinds, kinds
    frame = next(e["frame"] for e in events if e["type"] == "frame_captured")
    assert frame.points.ndim == 3 and frame.points.base is frame
    poses = next(e["poses"] for e in events if e["type"] == "poses_found")
    assert poses and poses[0]["pose"].shape == (4, 4)
    assert len(report["cycles"]) == 1, report
    assert runner.state == "idle"


def test_stop_during_a_run_leaves_the_runner_idle_and_the_robot_halted(ground_truth_archive):
    runner = _runner(ground_truth_archive)
    seen = []

    def on_event(event):
        seen.append(event["type"])
        if event["type"] == "step_executed" and seen.count("step_executed") == 1:
            runner.stop()  # cycle stop: this cycle ends, no other starts

    report = runner.run(cycles=0, on_event=on_event)
    assert seen.count("cycle_started") == 1
    assert len(report["cycles"]) == 1
    assert runner.state == "idle"
    assert _halted(runner)


def test_emergency_stop_from_another_thread_halts_the_robot(ground_truth_archive):
    runner = _runner(ground_truth_archive, real_time_factor=1.0)
    moving = threading.Event()

    def on_event(event):
        if event["type"] == "trajectory_planned":
            moving.set()

    def stop_while_moving():
        if moving.wait(30):
            time.sleep(0.2)
            runner.emergency_stop()

    stopper = threading.Thread(target=stop_while_moving)
    stopper.start()
    runner.run(cycles=0, on_event=on_event)  # the GIL is free while it runs
    stopper.join()
    assert runner.state == "faulted"
    assert _halted(runner)
    runner.reset()
    assert runner.state == "idle"


def test_ctrl_c_stops_the_run_and_halts_the_robot(ground_truth_archive):
    runner = _runner(ground_truth_archive, real_time_factor=1.0)

    def on_event(event):
        if event["type"] == "trajectory_planned":
            signal.raise_signal(signal.SIGINT)  # what Ctrl-C sends

    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        runner.run(cycles=0, on_event=on_event)
    assert time.monotonic() - started < 30
    assert runner.state == "idle"
    assert _halted(runner)
    # Python's own Ctrl-C handling is back once the run ended.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_pause_holds_the_run_until_resumed(ground_truth_archive):
    runner = _runner(ground_truth_archive)
    states = []
    paused_once = []

    def on_event(event):
        if event["type"] == "state_changed":
            states.append(event["state"])
        if event["type"] == "step_executed" and not paused_once:
            paused_once.append(True)
            runner.pause()  # takes effect at the next step boundary
            threading.Timer(0.3, runner.resume).start()  # from another thread, GIL free

    report = runner.run(cycles=1, on_event=on_event)
    assert "paused" in states, states
    assert len(report["cycles"]) == 1
    assert runner.state == "idle"


def test_an_exception_in_the_callback_stops_the_run_and_is_raised(ground_truth_archive):
    runner = _runner(ground_truth_archive)

    def on_event(event):
        if event["type"] == "cycle_started":
            raise RuntimeError("callback failed")

    with pytest.raises(RuntimeError, match="callback failed"):
        runner.run(cycles=0, on_event=on_event)
    assert runner.state == "idle"
