"""Evaluate PPFLocalization over one parameter on a generated dataset and plot it with matplotlib.

A small BOP-style dataset is rendered from the archive's virtual camera, PPFLocalization runs on
every frame for each value of the parameter, and recall, precision and time per frame are drawn
into a PNG (matplotlib's Agg backend: no display needed).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/sweep_plot.py \\
        build/resources/cells/demo.pdk /tmp/ppf_sweep [FRAMES]
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)

import pickingdk  # noqa: E402

PARAM, START, STOP, STEP = "sampling_factor", 10, 30, 10  # % of the scene's points voted from


def main(archive, output, frames):
    output = pathlib.Path(output)
    output.mkdir(parents=True, exist_ok=True)
    dataset = output / "dataset"
    made = pickingdk.studies.dataset(archive, dataset, frames=frames, seed=5, parts_min=3,
                                     parts_max=6)
    rendered = len(made["image"])
    print(f"{rendered} frames rendered into {dataset}")
    sweep = pickingdk.studies.sweep(dataset, "PPFLocalization", PARAM, START, STOP, STEP,
                                    archive=archive)
    for row in zip(sweep["value"], sweep["recall"], sweep["precision"], sweep["mean_seconds"]):
        print(f"{PARAM} {row[0]:g} {sweep['unit']}: recall {row[1]:.3f}, precision {row[2]:.3f}, "
              f"{row[3]:.2f} s per frame")

    figure, quality = plt.subplots(figsize=(7, 4))
    quality.plot(sweep["value"], sweep["recall"], "o-", label="recall")
    quality.plot(sweep["value"], sweep["precision"], "s-", label="precision")
    quality.set_xlabel(f"{PARAM} ({sweep['unit']})")
    quality.set_ylim(0, 1.05)
    quality.legend(loc="lower left")
    seconds = quality.twinx()
    seconds.plot(sweep["value"], sweep["mean_seconds"], "^--", color="gray")
    seconds.set_ylabel("seconds per frame", color="gray")
    quality.set_title(f"PPFLocalization over {PARAM}, {rendered} frames")
    figure.tight_layout()
    png = output / f"sweep_PPFLocalization_{PARAM}.png"
    figure.savefig(png, dpi=100)
    (output / f"sweep_PPFLocalization_{PARAM}.csv").write_text(sweep["csv"])
    print(f"plot written to {png}")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) > 3 else 2)
