#!/usr/bin/env python3
"""Independent reference for graspsim's grasp qualities: the L1 epsilon and volume of 6-D wrench
sets with qhull through SciPy (scipy.spatial.ConvexHull).

Input (stdin or the file given): blocks "set NAME N" followed by N lines of 6 numbers.
Output: one line per set, "NAME EPSILON VOLUME" or "NAME degenerate" when qhull finds no 6-D hull.
EPSILON is min over facets of -offset (qhull: normal . x + offset <= 0 inside), negative when the
origin is outside.
"""
import sys

import numpy as np
from scipy.spatial import ConvexHull
from scipy.spatial import QhullError


def main():
    src = open(sys.argv[1]) if len(sys.argv) > 1 else sys.stdin
    lines = src.read().split("\n")
    i = 0
    out = []
    while i < len(lines):
        head = lines[i].split()
        i += 1
        if not head:
            continue
        _, name, n = head
        n = int(n)
        pts = np.array([[float(v) for v in lines[i + k].split()] for k in range(n)])
        i += n
        try:
            hull = ConvexHull(pts)
        except (QhullError, ValueError):
            out.append(f"{name} degenerate")
            continue
        eps = float(np.min(-hull.equations[:, -1]))
        out.append(f"{name} {eps!r} {float(hull.volume)!r}")
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
