"""Make an archive that carries a pipeline script (pipeline.py) and run it.

The archive is the given one with examples/python/pipeline_script/pipeline.py added; it is
written to OUTPUT, its script's SHA-256 printed, then run here for CYCLES cycles, trusting that
hash (as `pdk run OUTPUT --trust-script SHA256` does):

    PYTHONPATH=build/python /usr/bin/python3 examples/python/pipeline_script.py \\
        build/resources/cells/demo_ground_truth.pdk /tmp/demo_script.pdk 2
"""

import pathlib
import sys
import tempfile
import zipfile

import pickingdk

SCRIPT = pathlib.Path(__file__).parent / "pipeline_script" / "pipeline.py"


def pack_with_script(archive, script, output):
    """`archive` unpacked, `script` added as pipeline.py, packed again to `output`."""
    with tempfile.TemporaryDirectory() as folder:
        with zipfile.ZipFile(archive) as source:
            source.extractall(folder)  # manifest.json is made anew by pack()
        (pathlib.Path(folder) / "pipeline.py").write_text(script.read_text())
        pickingdk.pack(folder, output)


def main(archive, output, cycles):
    pack_with_script(archive, SCRIPT, output)
    sha = pickingdk.open_archive(output).script_sha256
    print(f"{output} holds pipeline.py, SHA-256 {sha}")
    print(f"run it with: pdk run {output} --trust-script {sha} --cycles {cycles}")

    def on_event(event):
        if event["type"] == "cycle_finished":
            print(f"[{event['sim_time']:7.2f} s] cycle {event['cycle']}: {event['message']}")

    report = pickingdk.run_script(output, sha, cycles=cycles, on_event=on_event)
    print(f"{report['cycles']} cycles, {report['picks']} picked")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) > 3 else 2)
