#!/usr/bin/env python3
"""Compares solver results (CSV or JSON) for docs/results.md: how many boxes of A lie near a box of B.

    bench/compare_sets.py A.csv B.csv [--tolerance T] [--variables tA,tB,...]
    bench/compare_sets.py A.csv --clusters [--tolerance T]
    bench/compare_sets.py A.csv B.csv --far FAR.csv   # also write A's boxes far from B

Near means the centres are within T (default 0.02) on every listed variable (default: every
angle and coordinate column the files share); angles are compared on the circle. --clusters
counts the groups of A's boxes that chain together at that distance (isolated points, curves).
"""
import argparse
import csv
import json
import math
from collections import defaultdict


def is_json(text):
    """Whether a solver result is JSON rather than CSV (told by the first character)."""
    return text.lstrip().startswith("{")


def read_centres(path, variables=None):
    """The box centres of a solver result, CSV or JSON."""
    with open(path, newline="") as f:
        text = f.read()
    if is_json(text):
        document = json.loads(text)
        names = [c for c in document["columns"] if c != "types"]
        if variables:
            names = [n for n in names if n in variables]
        centres = [[0.5 * (box[n][0] + box[n][1]) for n in names] for box in document["boxes"]]
        return names, centres
    rows = list(csv.reader(text.splitlines()))
    header = rows[0]
    names = [c[:-3] for c in header if c.endswith(".lo")]
    if variables:
        names = [n for n in names if n in variables]
    index = {n: header.index(n + ".lo") for n in names}
    centres = []
    for row in rows[1:]:
        centres.append([0.5 * (float(row[index[n]]) + float(row[index[n] + 1])) for n in names])
    return names, centres


def is_angle(name):
    return not (name.endswith(".x") or name.endswith(".y") or name in ("x", "y", "P"))


def distance(a, b, angles):
    d = 0.0
    for u, v, angle in zip(a, b, angles):
        diff = abs(u - v)
        if angle:
            diff = abs(math.remainder(u - v, 2 * math.pi))
        d = max(d, diff)
    return d


class Grid:
    """Centres bucketed on their first three variables (cells as wide as the tolerance), so that
    a lookup scans the 27 cells around a centre: one variable alone left thousands of boxes per
    cell on the Stewart-Gough slice's surface."""

    dims = 3

    def __init__(self, centres, tolerance, angles):
        self.tolerance = tolerance
        self.angles = angles[: self.dims]
        self.buckets = defaultdict(list)
        for i, c in enumerate(centres):
            self.buckets[self.key(c)].append(i)

    def cell(self, v, angle):
        if angle:
            v = math.remainder(v, 2 * math.pi)
        return math.floor(v / self.tolerance)

    def key(self, c):
        return tuple(self.cell(v, a) for v, a in zip(c, self.angles))

    def neighbours(self, k, angle):
        """The cells next to cell k of one variable; an angle's wrap round the circle too."""
        wrap = int(math.ceil(2 * math.pi / self.tolerance)) if angle else None
        for d in (-1, 0, 1):
            yield k + d
            if wrap:
                yield k + d + wrap
                yield k + d - wrap

    def candidates(self, c):
        cells = [()]
        for v, a in zip(c, self.angles):
            cells = [cell + (n,) for cell in cells for n in self.neighbours(self.cell(v, a), a)]
        for cell in cells:
            yield from self.buckets.get(cell, [])


def write_far(source, path, is_near):
    """The boxes of `source` that are not near, to `path` in the format of `source`."""
    with open(source, newline="") as f:
        text = f.read()
    if is_json(text):
        document = json.loads(text)
        document["boxes"] = [box for box, close in zip(document["boxes"], is_near) if not close]
        with open(path, "w") as f:
            json.dump(document, f)
        return
    rows = list(csv.reader(text.splitlines()))
    with open(path, "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(rows[0])
        for row, close in zip(rows[1:], is_near):
            if not close:
                out.writerow(row)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("a")
    parser.add_argument("b", nargs="?")
    parser.add_argument("--tolerance", type=float, default=0.02)
    parser.add_argument("--variables")
    parser.add_argument("--clusters", action="store_true")
    parser.add_argument("--far", help="write the rows of A whose boxes are not near B here")
    args = parser.parse_args()
    wanted = set(args.variables.split(",")) if args.variables else None
    names, a = read_centres(args.a, wanted)
    if args.b:
        shared = set(names) & set(read_centres(args.b, wanted)[0])
        names, a = read_centres(args.a, shared)
        names_b, b = read_centres(args.b, shared)
        assert names == names_b, "the files list their columns in different orders"
    angles = [is_angle(n) for n in names]
    if args.clusters:
        grid = Grid(a, args.tolerance, angles)
        group = list(range(len(a)))

        def find(i):
            while group[i] != i:
                group[i] = group[group[i]]
                i = group[i]
            return i

        for i, c in enumerate(a):
            for j in grid.candidates(c):
                if j > i and distance(c, a[j], angles) <= args.tolerance:
                    group[find(i)] = find(j)
        print(f"{len(a)} boxes in {len({find(i) for i in range(len(a))})} clusters "
              f"(tolerance {args.tolerance})")
        return
    grid = Grid(b, args.tolerance, angles)
    is_near = [any(distance(c, b[j], angles) <= args.tolerance for j in grid.candidates(c))
               for c in a]
    near = sum(is_near)
    if args.far:
        write_far(args.a, args.far, is_near)
    print(f"{near} of {len(a)} boxes of {args.a} are within {args.tolerance} of a box of "
          f"{args.b} (variables {','.join(names)})")


if __name__ == "__main__":
    main()
