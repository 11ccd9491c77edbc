#!/usr/bin/env python3
"""Lays images of one size side by side, each labelled with its view's name (from the file name
view-NAME.png), into one PNG: the README's G-buffer strip.

    screenshot_strip.py OUT.png IMAGE.png [IMAGE.png ...]
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    out, paths = pathlib.Path(sys.argv[1]), [pathlib.Path(p) for p in sys.argv[2:]]
    images = [mpimg.imread(p) for p in paths]
    height, width = images[0].shape[:2]
    if any(image.shape[:2] != (height, width) for image in images):
        print("screenshot_strip: the images differ in size", file=sys.stderr)
        sys.exit(2)
    label_px = 22
    dpi = 100
    fig = plt.figure(figsize=(width * len(images) / dpi, (height + label_px) / dpi), dpi=dpi)
    for i, (path, image) in enumerate(zip(paths, images)):
        ax = fig.add_axes([i / len(images), 0, 1 / len(images), height / (height + label_px)])
        ax.imshow(image, interpolation="nearest")
        ax.set_axis_off()
        name = path.stem.removeprefix("view-")
        fig.text((i + 0.5) / len(images), 1 - 0.5 * label_px / (height + label_px), name, ha="center", va="center",
                 fontsize=11)
    fig.savefig(out, dpi=dpi, facecolor="white")
    plt.close(fig)


if __name__ == "__main__":
    main()
