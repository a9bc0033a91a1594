"""Run the demo cell's pipeline for a few cycles and print what happens; Ctrl-C halts the robot
and stops cleanly.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/run_cycles.py \
        build/resources/cells/demo_ground_truth.pdk 3
"""

import sys

import pickingdk


def main(archive_path, cycles):
    archive = pickingdk.open_archive(archive_path)
    problems = archive.validate()
    if problems:
        sys.exit("\n".join(f"{path}: {message}" for path, message in problems))
    runner = pickingdk.Runner(archive)

    def on_event(event):
        if event["type"] in ("cycle_started", "grasp_chosen", "cycle_finished", "fault"):
            print(f"[{event['sim_time']:7.2f} s] cycle {event['cycle']}: {event['type']} "
                  f"{event['message']}")

    try:
        report = runner.run(cycles=cycles, on_event=on_event)
    except KeyboardInterrupt:
        print(f"interrupted: the robot is halted, the runner is {runner.state}")
        return
    print(f"{len(report['cycles'])} cycles, {report['picks']} picked, {report['end_reason']}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/resources/cells/demo_ground_truth.pdk",
         int(sys.argv[2]) if len(sys.argv) > 2 else 3)
