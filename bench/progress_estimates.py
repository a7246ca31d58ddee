#!/usr/bin/python3
"""Which estimate of the time left predicts a run's end best (docs/progress.md).

Runs solvers with --progress=json at a fine interval, keeps each run's (seconds, explored)
samples, and replays candidate estimators over them: at 10 %, 50 % and 90 % of each run's
wall time, the time left each one predicts against the time the run really had left.

  bench/progress_estimates.py [--build DIR] [--threads N] [--quick]

Needs a built tree (cmake --build build, Release). Takes about five minutes on 2 cores
(--quick: the two shortest runs).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

# example, set, options: runs of a few seconds to a minute on 2 cores, curves, surfaces,
# points and a spatial slice.
RUNS = [
    ("planar_2dof", "RI", ["--sigma", "0.01"]),
    ("planar_2dof", "IO", ["--sigma", "0.01"]),
    ("planar_2dof", "cspace", ["--sigma", "0.05"]),
    ("three_slider", "cspace", ["--sigma", "0.0001"]),
    ("rssr", "cspace", ["--sigma", "0.00005"]),
    ("arm3R", "cspace", ["--sigma", "0.08"]),
    ("stewart_gough_links", "cspace",
     ["--sigma", "0.3", "--fix", "phi=2deg", "--fix", "theta=30deg", "--fix", "psi=87deg",
      "--fix", "x=10", "--fix", "y=5"]),
]


def global_rate(samples, k):
    """Left = elapsed * (1 - s) / s: the rate of the whole run so far."""
    t, s = samples[k]
    return None if s <= 0 else t * (1 - s) / s


def recent_rate(fraction):
    """Left = (1 - s) / rate over the samples of the last `fraction` of the elapsed time."""
    def estimate(samples, k):
        t, s = samples[k]
        j = k
        while j > 0 and samples[j - 1][0] >= (1 - fraction) * t:
            j -= 1
        if j == k:
            j = max(0, k - 1)
        t0, s0 = samples[j]
        if t <= t0 or s <= s0:
            return None
        return (1 - s) * (t - t0) / (s - s0)
    estimate.__doc__ = f"the rate over the last {fraction:.0%} of the elapsed time"
    return estimate


def smoothed_rate(alpha):
    """Left = (1 - s) / rate, the rate exponentially smoothed over the samples."""
    def estimate(samples, k):
        rate = None
        for j in range(1, k + 1):
            dt = samples[j][0] - samples[j - 1][0]
            if dt <= 0:
                continue
            r = (samples[j][1] - samples[j - 1][1]) / dt
            rate = r if rate is None else alpha * r + (1 - alpha) * rate
        if not rate or rate <= 0:
            return None
        return (1 - samples[k][1]) / rate
    return estimate


def blend(first, second):
    """The geometric mean of two estimates."""
    def estimate(samples, k):
        a, b = first(samples, k), second(samples, k)
        if a is None or b is None or a <= 0 or b <= 0:
            return a if b is None else b
        return (a * b) ** 0.5
    return estimate


ESTIMATORS = {
    "global": global_rate,
    "recent 50%": recent_rate(0.5),
    "recent 25%": recent_rate(0.25),
    "recent 10%": recent_rate(0.1),
    "smoothed 0.05": smoothed_rate(0.05),
    "global x recent 50%": blend(global_rate, recent_rate(0.5)),
}


def run(build, threads, example, set_name, options, work):
    solver = os.path.join(work, example)
    if not os.path.exists(solver):
        subprocess.run([os.path.join(build, "tools", "singc"), f"examples/{example}.sym", "-o",
                        solver], check=True, stderr=subprocess.DEVNULL)
    command = [solver, set_name, *options, "--threads", str(threads), "--progress=json",
               "--progress-interval", "0.05", "--out", os.path.join(work, "out.csv")]
    done = subprocess.run(command, stderr=subprocess.PIPE, text=True, check=True)
    samples = []
    for line in done.stderr.splitlines():
        if line.startswith("{"):
            p = json.loads(line)
            samples.append((p["seconds"], p["explored"]))
    return samples


def evaluate(samples, estimator):
    """The relative error of the time left (predicted / true - 1) at 10, 50 and 90 % of the run."""
    total = samples[-1][0]
    errors = []
    for point in (0.1, 0.5, 0.9):
        k = max(i for i, (t, _) in enumerate(samples) if t <= point * total or i == 0)
        t = samples[k][0]
        predicted = estimator(samples, k)
        true_left = total - t
        errors.append(None if predicted is None or true_left <= 0 else predicted / true_left - 1)
    return errors


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    if not os.access(os.path.join(args.build, "tools", "singc"), os.X_OK):
        sys.exit(f"error: {args.build}/tools/singc not found: build first")
    runs = RUNS[:2] if args.quick else RUNS
    summary = {name: [[], [], []] for name in ESTIMATORS}
    with tempfile.TemporaryDirectory() as work:
        print(f"{'run':44} {'wall s':>7} {'samples':>7}  " +
              "  ".join(f"{name:>22}" for name in ESTIMATORS))
        for example, set_name, options in runs:
            samples = run(args.build, args.threads, example, set_name, options, work)
            label = f"{example} {set_name} {options[1]}"
            cells = []
            for name, estimator in ESTIMATORS.items():
                errors = evaluate(samples, estimator)
                for i, e in enumerate(errors):
                    if e is not None:
                        summary[name][i].append(abs(e))
                cells.append(" ".join("   -  " if e is None else f"{100 * e:+6.0f}"
                                      for e in errors))
            print(f"{label:44} {samples[-1][0]:7.2f} {len(samples):7}  " +
                  "  ".join(f"{c:>22}" for c in cells))
    print("\nmedian |error| of the time left at 10 %, 50 %, 90 % of the run, over the runs:")
    for name, columns in summary.items():
        medians = []
        for c in columns:
            c = sorted(c)
            medians.append(f"{100 * c[len(c) // 2]:5.0f} %" if c else "    -  ")
        print(f"  {name:12} " + "  ".join(medians))


if __name__ == "__main__":
    main()
