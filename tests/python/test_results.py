"""Result files (both formats round-trip and read the solvers' own) and plots."""

import json
import os
import subprocess

import matplotlib
import numpy as np

import singc
from conftest import output

matplotlib.use("Agg")


def same(a, b):
    assert a.names == b.names
    assert a.types == b.types
    np.testing.assert_array_equal(a.lo, b.lo)
    np.testing.assert_array_equal(a.hi, b.hi)


def test_csv_and_json_round_trip(three_slider):
    r = three_slider.solve("all", sigma=0.005)
    r.to_csv(output("all.csv"))
    r.to_json(output("all.json"))
    same(singc.read_result(output("all.csv")), r)
    back = singc.read_result(output("all.json"))
    same(back, r)
    assert back.complete and back.set == "all" and back.mechanism == "three_slider"
    assert back.summary["boxes"] == len(r)


def test_to_csv_writes_what_the_solver_writes(three_slider):
    path = output("binary_rpm.csv")
    subprocess.run([os.environ["SINGC_THREE_SLIDER_SOLVER"], "RPM", "--sigma", "0.005",
                    "--threads", "1", "--out", path], check=True, capture_output=True)
    three_slider.solve("RPM", sigma=0.005, threads=1).to_csv(output("python_rpm.csv"))
    with open(path) as a, open(output("python_rpm.csv")) as b:
        assert a.read() == b.read()


def test_read_result_reads_the_solvers_json(three_slider):
    path = output("binary_all.json")
    subprocess.run([os.environ["SINGC_THREE_SLIDER_SOLVER"], "all", "--sigma", "0.005", "--out",
                    path], check=True, capture_output=True)
    same(singc.read_result(path), three_slider.solve("all", sigma=0.005))


def test_plot_draws_one_rectangle_per_box_in_the_papers_colours(three_slider):
    r = three_slider.solve("all", sigma=0.005)
    ax = r.plot(("yA", "yB"))
    patches = ax.patches
    assert len(patches) == len(r)
    for patch, lo, hi, types in zip(patches, r.lo, r.hi, r.types):
        assert patch.get_x() == lo[0] and patch.get_y() == lo[1]
        assert np.isclose(patch.get_width(), hi[0] - lo[0])
        colour = matplotlib.colors.to_hex(patch.get_facecolor())
        expected = "#000000" if "IIM" in types else "#ff8c00" if "RPM" in types else None
        if expected:
            assert colour == expected
    ax.figure.savefig(output("all.png"))
    assert os.path.getsize(output("all.png")) > 1000


def test_an_angle_box_across_pi_is_drawn_as_two():
    r = singc.Result(["t", "x"], [[3.0, 0.0]], [[3.5, 1.0]], [("cspace",)])
    ax = r.plot(("t", "x"))
    assert len(ax.patches) == 2


def test_components_are_numbered_as_the_solver_numbers_them(three_slider):
    path = output("binary_components.csv")
    subprocess.run([os.environ["SINGC_THREE_SLIDER_SOLVER"], "all", "--sigma", "0.005",
                    "--components", "--threads", "1", "--out", path], check=True,
                   capture_output=True)
    binary = singc.read_result(path)
    r = three_slider.solve("all", sigma=0.005, components=True)
    assert list(r.component) == list(binary.component) == [0, 1, 2, 3, 4, 5]
    r.to_json(output("components.json"))
    assert list(singc.read_result(output("components.json")).component) == list(r.component)


def test_certified_files_round_trip(three_slider):
    path = output("certified.csv")
    subprocess.run([os.environ["SINGC_THREE_SLIDER_SOLVER"], "cspace", "--sigma", "0.05",
                    "--certify", "--threads", "1", "--out", path], check=True, capture_output=True)
    r = singc.read_result(path)
    assert r.certified is not None and len(r.certified) == len(r) > 0
    assert r.certified.any()
    again = output("certified_again.csv")
    r.to_csv(again)
    with open(path) as a, open(again) as b:
        assert a.read() == b.read()
    r.to_json(output("certified.json"))
    assert list(singc.read_result(output("certified.json")).certified) == list(r.certified)


def _page_data(html):
    """The data a page carries (singplot's JSON in its <script id="singplot-data">)."""
    start = html.index('<script type="application/json" id="singplot-data">')
    start = html.index("\n", start) + 1
    return json.loads(html[start:html.index("</script>", start)])


def test_page_is_the_html_singplot_writes_with_every_box(three_slider):
    r = three_slider.solve("all", sigma=0.05)
    html = r.page(("yA", "yB", "xC"), colors={"RPM": "#123456"})
    data = _page_data(html)
    assert data["total"] == len(r)
    assert data["title"] == "three_slider: all"
    assert {"name": "RPM", "color": "#123456"}.items() <= next(
        g for g in data["groups"] if g["name"] == "RPM").items()
    assert sum(g["count"] for g in data["groups"]) == len(r)


def test_show_writes_the_page_where_asked_without_opening_it(three_slider):
    r = three_slider.solve("cspace", sigma=0.05)
    path = r.show(("yA", "yB"), path=output("cspace_page.html"), open_browser=False)
    assert path == output("cspace_page.html")
    data = _page_data(open(path).read())
    assert data["dims"] == 2 and data["total"] == len(r)
