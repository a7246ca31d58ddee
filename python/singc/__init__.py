"""singc in Python: compile a mechanism, solve its sets in the process, get numpy arrays.

    import singc
    m = singc.compile("examples/three_slider.sym")
    r = m.solve("all", sigma=0.005)
    r.lo, r.hi, r.types          # boxes x quantities, and each box's types
    r.plot(("yA", "yB"))         # matplotlib, the paper's colours

The compiler and the runtime are singc's own (the _singc extension); results read and written
here are the solvers' CSV and JSON files (docs/python.md).
"""

import math
import os
import numpy as np

from . import _paths
from . import _singc
from .result import Result, read_result

__all__ = ["compile", "Mechanism", "Result", "read_result", "CompileError"]


class CompileError(Exception):
    """A .sym or .urdf file singc cannot compile: where, and what is wrong."""

    def __init__(self, file, line, column, message, text=None):
        super().__init__(text or f"{file}:{line}:{column}: error: {message}")
        self.file = file
        self.line = line
        self.column = column
        self.message = message



class Mechanism:
    """A compiled mechanism, its model loaded into this process."""

    def __init__(self, compiled):
        self._m = compiled

    @property
    def name(self):
        return self._m.name

    @property
    def sets(self):
        """The sets solve() computes, as the solver's --help lists them."""
        return list(self._m.sets)

    @property
    def parameters(self):
        """Parameter name -> default value."""
        return dict(self._m.parameter_list)

    @property
    def quantities(self):
        """Quantity name -> {"kind", "role", "range"}: coordinates and angles (radians)."""
        return {
            name: {"kind": kind, "role": role, "range": (lo, hi)}
            for name, kind, role, lo, hi in self._m.quantity_list
        }

    def equations(self):
        """The --emit-equations text: the variables, L and every system in quadratic form."""
        return self._m.equations()

    def solve(self, set, sigma=0.1, params=None, fix=None, epsilon=None, threads=None,
              time_limit=None, progress=False, components=False, aspects_of=None,
              certify=False, certified_sigma=None):
        """Computes SET's boxes narrower than sigma; see docs/python.md.

        params: parameter name -> value; fix: quantity name -> value (radians, or a string
        with a deg suffix); threads: default every core; time_limit: seconds, stop early with
        the boxes found (Result.complete is then False, as after Ctrl-C); components: number
        the boxes' connected components (Result.component), as the solvers' --components;
        aspects_of: for the set "aspects", the set bounding them (the solvers' --aspects-of;
        Result.component is then each box's aspect, -1 for none); certify: prove which boxes
        hold one smooth sheet of the set (Result.certified, as the solvers' --certify);
        certified_sigma: keep the boxes certify proves whole up to this width, the rest split
        down to sigma (as the solvers' --certified-sigma; implies certify);
        progress: True prints a line to sys.stderr now and then, a callable is called with a
        dict per report (the keys of the solvers' --progress=json lines: phase, seconds,
        explored, solution_boxes, boxes_processed, open, seconds_left); what it raises stops
        the search and is raised.
        """
        return Result._from_solve(self._m.solve(
            set, float(sigma), dict(params or {}), dict(fix or {}),
            1e-4 if epsilon is None else float(epsilon),
            (os.cpu_count() or 1) if threads is None else int(threads),
            0.0 if time_limit is None else float(time_limit), progress, bool(components),
            aspects_of or "", bool(certify),
            0.0 if certified_sigma is None else float(certified_sigma)))

    def clearance(self, at, over=None, of=None, sigma=0.1, params=None, fix=None, epsilon=None,
                  time_limit=None):
        """The proven distance from the configuration `at` to the nearest singularity.

        at: quantity name -> value (radians, or a string with a deg suffix); over: the
        quantities the distance is measured over (default: the free inputs; the others move
        freely); of: the singularity set (default as for aspects). Returns a dict: "lower" and
        "upper" (upper - lower <= sigma; upper is inf when no singularity was proven), "nearest"
        (quantity name -> value, or None), "over" and "complete". A serial arm's C-space for
        now; ValueError otherwise. See docs/singularities.md, clearance.
        """
        return self._m.clearance(
            dict(at), list(over or []), of or "", float(sigma), dict(params or {}),
            dict(fix or {}), 1e-4 if epsilon is None else float(epsilon),
            0.0 if time_limit is None else float(time_limit))

    def path(self, frm, to, of=None, sigma=0.1, clearance=0.0, params=None, fix=None,
             epsilon=None, time_limit=None, threads=None):
        """A path of configurations from `frm` to `to` through boxes proven free of a singularity.

        frm, to: quantity name -> value (radians, or a string with a deg suffix): the C-space's
        free quantities, or other quantities that fix a configuration (their free ones found by
        Newton's method, any free ones given taken as hints); of: the singularity set (default as
        for aspects); clearance: keep every box of the path that far from every box the set may
        cross. Returns a dict: "outcome" ("found", "apart" or "incomplete"), "names",
        "waypoints" (a numpy array, a row per waypoint, a column per name; angles continuous),
        "from_region", "to_region", "proven_apart" (opposite proven signs of det M at the ends),
        "length", "boxes_crossed", "smallest_clearance". ValueError for ends that do not fix
        one configuration or may be singular, and for a C-space that is not a graph over its
        free quantities. See docs/singularities.md, path.
        """
        out = self._m.path(
            dict(frm), dict(to), of or "", float(sigma), float(clearance), dict(params or {}),
            dict(fix or {}), 1e-4 if epsilon is None else float(epsilon),
            0.0 if time_limit is None else float(time_limit), int(threads or 0))
        out["waypoints"] = np.asarray(out["waypoints"], dtype=np.float64).reshape(
            -1, len(out["names"]))
        return out

    def ik(self, pose, of=None, sigma=0.1, params=None, fix=None, epsilon=None, time_limit=None,
           threads=None):
        """Every configuration of a pose, proven, each with its aspect.

        pose: output coordinate -> value (the tip's coordinates of `output velocity(LINK.P)`, each
        one; or a 6R arm's tool frame, LINK.r11 ... LINK.r33, LINK.x, y, z, from
        compile(frames="variables")); of: the singularity set that bounds the aspects (default as for aspects); sigma:
        the aspects' paving. Returns a dict: "proven" (every configuration, each once, each
        certified), "reason" (why not), "solutions" (a list of dicts: "configuration", quantity
        name -> value; "aspect", -1 where not proven in one; "det_sign"; "certified"),
        "complete". ValueError for a pose that is not one. See docs/singularities.md, ik.
        """
        return self._m.ik(dict(pose), of or "", float(sigma), dict(params or {}), dict(fix or {}),
                          1e-4 if epsilon is None else float(epsilon),
                          0.0 if time_limit is None else float(time_limit), int(threads or 0))

    def cuspidal(self, poses=100, seed=1, of=None, sigma=0.1, params=None, fix=None, epsilon=None,
                 time_limit=None, threads=None):
        """A pose two of whose configurations share an aspect: a proof that the robot is cuspidal.

        Draws up to `poses` poses from random joint values (`seed`) and stops at the first
        witness. Returns a dict: "cuspidal", "pose", "configurations" (two dicts), "aspect",
        "names" and "path" (a numpy array, a row per waypoint, a column per name),
        "poses_tried", "poses_not_proven", "complete". No witness ("cuspidal" False) is not a
        proof of the contrary. See docs/singularities.md, cuspidal.
        """
        out = self._m.cuspidal(int(poses), int(seed), of or "", float(sigma), dict(params or {}),
                               dict(fix or {}), 1e-4 if epsilon is None else float(epsilon),
                               0.0 if time_limit is None else float(time_limit), int(threads or 0))
        out["path"] = np.asarray(out["path"], dtype=np.float64).reshape(-1, len(out["names"]))
        return out

    def __repr__(self):
        return f"<singc.Mechanism {self.name}: {', '.join(self.sets)}>"


def compile(path, fix=None, cache=True, tip=None, root=None, outputs=None, frames="composed"):
    """Compiles a .sym file into a model loaded into this process.

    fix: quantity name -> value, a slice as `singc --fix` makes (radians, or "30deg");
    cache: reuse the model built last time for an unchanged mechanism (the solvers' cache);
    tip, root, outputs: for a URDF file, its chain, as `singc --tip --root --outputs`;
    frames: "composed" or "variables", as `singc --frames` (with "variables" a 6R arm's tool
    frame is the pose of ik and cuspidal).
    Raises CompileError for a bad file, ValueError for a bad fix or frames.
    """
    path = os.fspath(path)
    if frames not in ("composed", "variables"):
        raise ValueError(f'frames={frames!r}: expected "composed" or "variables"')
    chain = None
    if tip is not None or path.endswith(".urdf"):
        if tip is None:
            raise ValueError(f"{path}: a URDF file needs tip=LINK, the link whose twist is the output")
        chain = _singc.UrdfChain(tip, root or "", list(outputs or []))
    fixes = []
    for name, value in (fix or {}).items():
        degrees = isinstance(value, str) and value.endswith("deg")
        if degrees:
            value = value[:-3]
        try:
            number = float(value)
        except ValueError:
            raise ValueError(f"fix {name}={value}: not a number") from None
        # The frontend turns degrees into radians, and refuses them for a coordinate.
        fixes.append((name, math.radians(number) if degrees else number, degrees))
    return Mechanism(_singc.compile(path, fixes, bool(cache), chain, frames == "variables",
                                    _paths.package_dir(), _singc.__file__))
