"""The tutorial of docs/python.md as a script: the 3-slider's `all`, then the 2-DOF
manipulator's RI, plotted. Run from the repository after the build:

    PYTHONPATH=build/python /usr/bin/python3 examples/python/quickstart.py

It writes three_slider_all.csv and planar_2dof_ri.png in the current directory.
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")  # a file, not a window: remove this line in a notebook
import matplotlib.pyplot as plt  # noqa: E402

import singc  # noqa: E402

examples = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")

# Compile: the frontend and codegen as `singc FILE`; the model is loaded into this process.
slider = singc.compile(os.path.join(examples, "three_slider.sym"))
print(slider)
print("parameters:", slider.parameters)

# Every singular configuration once, with all its types.
singular = slider.solve("all", sigma=0.005)
print(singular, singular.summary)
for types, lo, hi in zip(singular.types, singular.lo, singular.hi):
    middle = (lo + hi) / 2
    print(";".join(types), dict(zip(singular.names, middle.round(3))))
singular.to_csv("three_slider_all.csv")

# Another length moves the singularities; no new compile.
moved = slider.solve("all", sigma=0.005, params={"L2": 0.8})
print("with L2 = 0.8:", len(moved), "singular boxes")

# The 2-DOF manipulator's redundant-input curve on the end effector's plane.
arm = singc.compile(os.path.join(examples, "planar_2dof.sym"))
ri = arm.solve("RI", sigma=0.05)
print(ri, ri.summary)
ax = ri.plot(("x", "y"))
ax.set_aspect("equal")
plt.savefig("planar_2dof_ri.png", dpi=120)
sys.exit(0 if ri.complete else 1)
