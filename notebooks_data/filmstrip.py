"""Filmstrip of a recorded trial (the paper's Figure 8): frames rendered by `causact filmstrip`,
tiled in one image, each titled with its time.

Usage: /usr/bin/python3 filmstrip.py FRAMES_JSON OUT_PNG
FRAMES_JSON: {"title": ..., "frames": [{"png": path, "t_s": time}, ...]}
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main(frames_path, out_path):
    with open(frames_path) as f:
        spec = json.load(f)
    frames = spec["frames"]
    cols = min(len(frames), 4)
    rows = math.ceil(len(frames) / cols)
    first = mpimg.imread(frames[0]["png"])
    h, w = first.shape[:2]
    fig, axes = plt.subplots(rows, cols, figsize=(cols * w / 100, rows * h / 100 + 0.6),
                             squeeze=False)
    for k, a in enumerate(axes.flat):
        a.axis("off")
        if k < len(frames):
            a.imshow(mpimg.imread(frames[k]["png"]))
            a.set_title(f"t = {frames[k]['t_s']:.2f} s", fontsize=10)
    fig.suptitle(spec["title"])
    fig.tight_layout()
    fig.savefig(out_path, dpi=100)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
