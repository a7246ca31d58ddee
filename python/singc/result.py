"""A run's boxes as numpy arrays, read from and written to the solvers' CSV and JSON files,
and drawn with matplotlib in the paper's colours (as singplot draws them)."""

import csv
import json
import math
import os
import subprocess

import numpy as np

from . import _paths
from . import _singc

# The paper's colours (docs/plotting.md); a box takes its most specific type's.
COLOURS = {
    "cspace": "#1f59d9", "forward": "#999999", "inverse": "#999999", "IO": "#21a138",
    "RI": "#21a138", "II": "#d91a1a", "RO": "#d91a1a", "RPM": "#ff8c00", "IIM": "#000000",
    "workspace": "#733399",
}
_SPECIFIC = ["cspace", "forward", "inverse", "IO", "RI", "II", "RO", "RPM", "IIM", "workspace"]


def _deciding(types):
    known = [t for t in types if t in _SPECIFIC]
    return max(known, key=_SPECIFIC.index) if known else (types[0] if types else "")


class Result:
    """The boxes of one run: `lo` and `hi` are boxes x quantities (float64; angles in radians,
    `hi` beyond pi where a box straddles it, as in the CSV), `types` each box's tuple of types,
    `names` the quantities, `complete` False for a run stopped early (a time limit, Ctrl-C),
    `summary` {"boxes", "processed", "lps", "seconds", "explored"} (explored: the share of the
    search space done, 1 for a complete run)."""

    def __init__(self, names, lo, hi, types, complete=True, summary=None, mechanism="",
                 set="", sigma=0.0, parameters=None, fixed=None, component=None,
                 certified=None):
        self.names = list(names)
        self.lo = np.asarray(lo, dtype=np.float64).reshape(len(types), len(self.names))
        self.hi = np.asarray(hi, dtype=np.float64).reshape(len(types), len(self.names))
        self.types = [tuple(t) for t in types]
        self.complete = bool(complete)
        self.summary = dict(summary or {"boxes": len(self.types)})
        self.mechanism = mechanism
        self.set = set
        self.sigma = sigma
        self.parameters = dict(parameters or {})
        self.fixed = dict(fixed or {})
        # Each box's connected component (solve(components=True), --components), or None.
        self.component = None if component is None else np.asarray(component, dtype=np.int64)
        # Each box's certificate (the solvers' --certify), or None.
        self.certified = None if certified is None else np.asarray(certified, dtype=bool)

    @classmethod
    def _from_solve(cls, d):
        return cls(d["names"], d["lo"], d["hi"], d["types"], d["complete"], d["summary"],
                   d["mechanism"], d["set"], d["sigma"], d["parameters"], d["fixed"],
                   d.get("components"), d.get("certified"))

    def __len__(self):
        return len(self.types)

    def __repr__(self):
        state = "complete" if self.complete else "incomplete"
        return f"<singc.Result {self.mechanism} {self.set}: {len(self)} boxes, {state}>"

    def column(self, name):
        """The index of quantity NAME in lo and hi."""
        try:
            return self.names.index(name)
        except ValueError:
            raise KeyError(f"no quantity '{name}' (quantities: {', '.join(self.names)})") from None

    # --- files -------------------------------------------------------------------------------

    def to_csv(self, path):
        """Writes the solvers' CSV: `types,Q.lo,Q.hi,...`, a box per row, types joined by ';'."""
        with open(path, "w", newline="") as out:
            header = ["types"] + (["certified"] if self.certified is not None else []) + [
                f"{n}.{end}" for n in self.names for end in ("lo", "hi")]
            if self.component is not None:
                header.append("component")
            out.write(",".join(header) + "\n")
            for k, (types, lo, hi) in enumerate(zip(self.types, self.lo, self.hi)):
                cells = [";".join(types)]
                if self.certified is not None:
                    cells.append("1" if self.certified[k] else "0")
                for a, b in zip(lo, hi):
                    cells += [_singc.format_number(float(a)), _singc.format_number(float(b))]
                if self.component is not None:
                    cells.append(str(int(self.component[k])))
                out.write(",".join(cells) + "\n")

    def to_json(self, path):
        """Writes the solvers' JSON: the run, the boxes, the summary, `complete`."""
        boxes = []
        for k, (types, lo, hi) in enumerate(zip(self.types, self.lo, self.hi)):
            box = {"types": list(types)}
            if self.certified is not None:
                box["certified"] = bool(self.certified[k])
            for n, a, b in zip(self.names, lo, hi):
                box[n] = [_finite_or_none(a), _finite_or_none(b)]
            if self.component is not None:
                box["component"] = int(self.component[k])
            boxes.append(box)
        s = self.summary
        document = {
            "mechanism": self.mechanism, "set": self.set, "sigma": self.sigma,
            "parameters": self.parameters, "fixed": self.fixed,
            "columns": ["types"] + self.names, "boxes": boxes,
            "summary": {"solution_boxes": s.get("boxes", len(self)),
                        "boxes_processed": s.get("processed", 0),
                        "lps_solved": s.get("lps", 0), "seconds": s.get("seconds", 0.0)},
            "complete": self.complete,
        }
        with open(path, "w") as out:
            json.dump(document, out)
            out.write("\n")

    # --- pictures ----------------------------------------------------------------------------

    def plot(self, axes, ax=None, **style):
        """Draws the boxes projected on two quantities, `axes` = (NAME, NAME), as filled
        rectangles in the paper's colours (a box of several types takes its most specific
        type's), on the matplotlib Axes `ax` (default: a new figure's). `style` goes to each
        rectangle (edgecolor, alpha, ...). Returns the Axes; its patches are the boxes, in
        order, with an angle box straddling pi drawn as two."""
        import matplotlib.pyplot as plt
        from matplotlib.patches import Rectangle

        if len(axes) != 2:
            raise ValueError("plot draws two axes: axes=(NAME, NAME)")
        x, y = self.column(axes[0]), self.column(axes[1])
        if ax is None:
            _, ax = plt.subplots()
        angles = {self.names[k] for k in (x, y) if np.any(self.hi[:, k] > math.pi)}
        seen = {}
        for types, lo, hi in zip(self.types, self.lo, self.hi):
            deciding = _deciding(types)
            colour = style.get("facecolor", COLOURS.get(deciding, "#999999"))
            options = {k: v for k, v in style.items() if k != "facecolor"}
            options.setdefault("linewidth", 0)
            for (x0, x1) in _pieces(lo[x], hi[x], self.names[x] in angles):
                for (y0, y1) in _pieces(lo[y], hi[y], self.names[y] in angles):
                    label = None if deciding in seen else deciding
                    seen[deciding] = True
                    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor=colour,
                                           label=label, **options))
        if len(self):
            ax.autoscale_view()
        ax.set_xlabel(axes[0])
        ax.set_ylabel(axes[1])
        ax.set_title(f"{self.mechanism}: {self.set}")
        return ax

    def page(self, axes, **options):
        """The interactive page of the boxes on two or three quantities, as HTML text (what
        singplot --html writes): lit 3-D boxes to turn, zoom and click, three.js inlined, no
        network. `options`: colors={TYPE: "#rrggbb"}, view=(AZIMUTH, ELEVATION), title=..."""
        import tempfile
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "page.html")
            self._write_page(axes, path, **options)
            with open(path, encoding="utf-8") as f:
                return f.read()

    def show(self, axes, path=None, open_browser=True, **options):
        """Writes the interactive page (see page) to `path` (default: a new file in the temporary
        folder) and opens it in the web browser; returns its path. In a notebook, show it with
        IPython.display.IFrame(r.show(axes, open_browser=False), 900, 600)."""
        import pathlib
        import tempfile
        import webbrowser
        made = path is None
        if made:
            handle, path = tempfile.mkstemp(prefix=f"singc_{self.set or 'result'}_", suffix=".html")
            os.close(handle)
        try:
            self._write_page(axes, path, **options)
        except Exception:
            if made:
                os.remove(path)
            raise
        if open_browser:
            webbrowser.open(pathlib.Path(path).resolve().as_uri())
        return path

    def _write_page(self, axes, path, colors=None, view=None, title=None):
        import tempfile
        if len(axes) not in (2, 3):
            raise ValueError("a page shows two or three axes: axes=(NAME, NAME[, NAME])")
        for name in axes:
            self.column(name)
        program = _paths.singplot()
        if program is None:
            raise RuntimeError("singplot draws the page, and none was found: build singc's "
                               "tools, or set SINGPLOT to its path")
        with tempfile.TemporaryDirectory() as folder:
            # The page names the file a clicked box comes from: the run's, not a temporary one.
            boxes = os.path.join(folder, f"{self.mechanism or 'result'}_{self.set or 'boxes'}.csv")
            self.to_csv(boxes)
            command = [program, boxes, "--axes", ",".join(axes), "--html", path, "--title",
                       title or f"{self.mechanism or 'result'}: {self.set}".rstrip(": ")]
            for kind, colour in (colors or {}).items():
                command += ["--color", f"{kind}={colour}"]
            if view is not None:
                command += ["--view", f"{view[0]},{view[1]}"]
            run = subprocess.run(command, capture_output=True, text=True)
        if run.returncode != 0:
            raise RuntimeError(f"singplot failed: {run.stderr.strip()}")


def _pieces(lo, hi, angle):
    """An angle side beyond pi as two pieces in [-pi, pi], as singplot draws it."""
    if not angle or hi <= math.pi:
        return [(lo, hi)]
    if hi - lo >= 2 * math.pi:
        return [(-math.pi, math.pi)]
    return [(lo, math.pi), (-math.pi, hi - 2 * math.pi)]


def _finite_or_none(v):
    v = float(v)
    return v if math.isfinite(v) else None


def _number(v):
    return math.nan if v is None else float(v)


def read_result(path):
    """Reads a result file a solver (or Result.to_csv, to_json) wrote, CSV or JSON, told by
    its content."""
    with open(path) as f:
        text = f.read()
    if text.lstrip().startswith("{"):
        return _read_json(text, path)
    return _read_csv(text, path)


def _read_json(text, path):
    try:
        d = json.loads(text)
        names = d["columns"][1:]
        names = [n for n in names if n != "variables"]
        lo = [[_number(b[n][0]) for n in names] for b in d["boxes"]]
        hi = [[_number(b[n][1]) for n in names] for b in d["boxes"]]
        types = [tuple(b["types"]) for b in d["boxes"]]
        component = [b["component"] for b in d["boxes"]] if d["boxes"] and all(
            "component" in b for b in d["boxes"]) else None
        certified = [b["certified"] for b in d["boxes"]] if d["boxes"] and all(
            "certified" in b for b in d["boxes"]) else None
        s = d.get("summary", {})
        summary = {"boxes": s.get("solution_boxes", len(types)),
                   "processed": s.get("boxes_processed", 0), "lps": s.get("lps_solved", 0),
                   "seconds": s.get("seconds", 0.0)}
        return Result(names, lo, hi, types, d.get("complete", True), summary,
                      d.get("mechanism", ""), d.get("set", ""), d.get("sigma", 0.0),
                      d.get("parameters"), d.get("fixed"), component, certified)
    except (KeyError, IndexError, TypeError, ValueError) as e:
        raise ValueError(f"{path}: not a singc JSON result ({e})") from None


def _read_csv(text, path):
    rows = list(csv.reader(text.splitlines()))
    if not rows or not rows[0] or rows[0][0] != "types":
        raise ValueError(f"{path}:1: not a singc CSV result (expected 'types,NAME.lo,NAME.hi,...')")
    header = rows[0]
    # A solver's --components adds a last column, `component`.
    with_components = header[-1] == "component"
    component = None
    if with_components:
        try:
            component = [int(row[-1]) for row in rows[1:]]
        except (ValueError, IndexError):
            raise ValueError(f"{path}: a component that is not a number") from None
        rows = [row[:-1] for row in rows]
        header = rows[0]
    # --certify adds a column `certified` (1 or 0) after `types`.
    certified = None
    if len(header) > 1 and header[1] == "certified":
        try:
            certified = [{"1": True, "0": False}[row[1]] for row in rows[1:]]
        except (KeyError, IndexError):
            raise ValueError(f"{path}: a certified field that is not 1 or 0") from None
        rows = [row[:1] + row[2:] for row in rows]
        header = rows[0]
    names = [header[k][:-3] for k in range(1, len(header), 2)]
    if len(header) % 2 != 1:
        raise ValueError(f"{path}:1: not a singc CSV result (expected 'types,NAME.lo,NAME.hi,...')")
    lo, hi, types = [], [], []
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise ValueError(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
        try:
            values = [float(v) for v in row[1:]]
        except ValueError:
            raise ValueError(f"{path}:{line}: a field that is not a number") from None
        lo.append(values[0::2])
        hi.append(values[1::2])
        types.append(tuple(row[0].split(";")) if row[0] else ())
    sets = {t for ts in types for t in ts}
    return Result(names, lo, hi, types, True, {"boxes": len(types)},
                  set=types[0][0] if len(sets) == 1 and types else "", component=component,
                  certified=certified)
