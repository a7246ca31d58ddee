"""singplot --html in a real browser (headless Chromium, the network off): the page loads with
nothing fetched, draws each box where its corners project, turns on a drag, shows a clicked
box's values, hides a type from its legend, marks point sets and says when it thins."""

import os
import subprocess

import numpy as np
import pytest
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By

from conftest import HEIGHT, WIDTH, open_page, output, screenshot, shade_of, singplot

RED = (0xcc, 0x22, 0x22)
ORANGE_RPM = (0xff, 0x8c, 0x00)


def write_csv(name, boxes, columns=("x", "y", "z")):
    """A result file as the solvers write it: one row per (types, [(lo, hi) per column])."""
    path = output(name)
    with open(path, "w") as f:
        f.write("types," + ",".join(f"{c}.lo,{c}.hi" for c in columns) + "\n")
        for types, sides in boxes:
            f.write(types + "," + ",".join(f"{lo!r},{hi!r}" for lo, hi in sides) + "\n")
    return path


def page_of(csv, name, *options):
    page = output(name)
    singplot(csv, "--axes", "x,y,z", "--html", page, *options)
    return page


def fetched(browser):
    return browser.execute_script(
        "return performance.getEntriesByType('resource').map(e => e.name)")


def project(browser, point):
    """A point of the unit cube to window pixels, by the page camera's matrices (column-major
    4 x 4, as three.js keeps them), multiplied here."""
    m = browser.execute_script("return singplotView.cameraMatrices()")
    view = np.array(m["view"]).reshape(4, 4).T
    projection = np.array(m["projection"]).reshape(4, 4).T
    clip = projection @ view @ np.array([*point, 1.0])
    ndc = clip[:3] / clip[3]
    return (ndc[0] + 1) / 2 * WIDTH, (1 - ndc[1]) / 2 * HEIGHT


def hull_area(points):
    """The area of the convex hull of 2-D points (monotone chain, then the shoelace)."""
    pts = sorted(set(points))

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    hull = lower[:-1] + upper[:-1]
    return abs(sum(hull[i][0] * hull[i - 1][1] - hull[i - 1][0] * hull[i][1]
                   for i in range(len(hull)))) / 2


def cube(value, lo, hi):
    """A data value in the unit cube of an axis whose boxes span [lo, hi]: the page shows that
    span with a margin of 4 percent of it on each side."""
    margin = 0.04 * (hi - lo)
    return 2 * (value - lo + margin) / (hi - lo + 2 * margin) - 1


ONE_BOX = [("J", [(0.0, 1.0), (1.0, 3.0), (-1.0, 0.0)])]


def test_a_box_covers_the_pixels_its_corners_project_to(browser):
    page = page_of(write_csv("one_box.csv", ONE_BOX), "one_box.html", "--color", "J=#cc2222")
    assert open_page(browser, page) == []
    red = shade_of(screenshot(browser), RED)
    corners = [project(browser, (cube(x, 0, 1), cube(y, 1, 3), cube(z, -1, 0)))
               for x in (0, 1) for y in (1, 3) for z in (-1, 0)]
    expected = hull_area(corners)
    assert expected > 0.05 * WIDTH * HEIGHT
    assert red.sum() == pytest.approx(expected, rel=0.04)


def test_two_axes_are_shown_flat_and_do_not_turn(browser):
    csv = write_csv("flat.csv", [("J", [(0.0, 1.0), (1.0, 3.0)])], columns=("x", "y"))
    page = output("flat.html")
    singplot(csv, "--axes", "x,y", "--html", page, "--color", "J=#cc2222")
    assert open_page(browser, page) == []
    corners = [project(browser, (cube(x, 0, 1), cube(y, 1, 3), 0)) for x in (0, 1) for y in (1, 3)]
    red = shade_of(screenshot(browser), RED)
    assert red.sum() == pytest.approx(hull_area(corners), rel=0.04)
    camera = browser.execute_script("return singplotView.cameraPosition()")
    canvas = browser.find_element(By.TAG_NAME, "canvas")
    ActionChains(browser).move_to_element(canvas).click_and_hold().move_by_offset(
        160, 40).release().perform()
    assert browser.execute_script("return singplotView.cameraPosition()") == camera


def test_the_page_fetches_nothing(browser):
    page = page_of(write_csv("one_box.csv", ONE_BOX), "one_box.html")
    text = open(page).read()
    for reference in ("<script src", "<link", "<img", "url(", "import("):
        assert reference not in text
    assert open_page(browser, page) == []
    assert fetched(browser) == []


def test_a_title_of_markup_stays_text(browser):
    title = 'a </script> <!-- b & "c"'
    page = page_of(write_csv("one_box.csv", ONE_BOX), "title.html", "--title", title)
    assert open_page(browser, page) == []
    assert browser.find_element(By.ID, "title").text == title
    assert browser.title == title
    assert browser.execute_script("return singplotView.shown") == 1


def test_a_drag_turns_the_view(browser):
    page = page_of(write_csv("one_box.csv", ONE_BOX), "one_box.html", "--color", "J=#cc2222")
    open_page(browser, page)
    before, camera = screenshot(browser), browser.execute_script(
        "return singplotView.cameraPosition()")
    canvas = browser.find_element(By.TAG_NAME, "canvas")
    ActionChains(browser).move_to_element(canvas).click_and_hold().move_by_offset(
        160, 40).release().perform()
    after = screenshot(browser)
    turned = browser.execute_script("return singplotView.cameraPosition()")
    # Turning keeps the distance to the centre the camera orbits.
    assert np.linalg.norm(turned) == pytest.approx(np.linalg.norm(camera), rel=1e-6)
    assert np.linalg.norm(np.subtract(turned, camera)) > 0.5
    changed = (np.abs(after - before).sum(axis=2) > 60).mean()
    assert changed > 0.02
    assert shade_of(after, RED).sum() > 0.05 * WIDTH * HEIGHT


def test_a_click_on_a_box_shows_its_values(browser):
    boxes = [("J", [(0.0, 0.6), (1.0, 2.0), (-1.0, -0.4)]),
             ("RPM", [(0.9, 1.0), (2.9, 3.0), (-0.1, 0.0)])]
    csv = write_csv("two_boxes.csv", boxes)
    open_page(browser, page_of(csv, "two_boxes.html"))
    info = browser.find_element(By.ID, "info")
    assert not info.is_displayed()
    canvas = browser.find_element(By.TAG_NAME, "canvas")

    def click(x, y, z):
        px, py = project(browser, (cube(x, 0, 1), cube(y, 1, 3), cube(z, -1, 0)))
        ActionChains(browser).move_to_element_with_offset(canvas, px - WIDTH / 2,
                                                          py - HEIGHT / 2).click().perform()
        return info.text.splitlines()

    lines = click(0.3, 1.5, -0.7)
    assert lines[0] == f"{csv}, box 1"
    assert "types: J" in lines
    assert [line.split() for line in lines[2:]] == [["x", "[0,", "0.6]"], ["y", "[1,", "2]"],
                                                   ["z", "[-1,", "-0.4]"]]
    lines = click(0.95, 2.95, -0.05)
    assert lines[0] == f"{csv}, box 2"
    assert "types: RPM" in lines
    assert [line.split() for line in lines[2:]][0] == ["x", "[0.9,", "1]"]


def test_hovering_a_box_names_it(browser):
    boxes = [("J", [(0.0, 0.6), (1.0, 2.0), (-1.0, -0.4)]),
             ("RPM", [(0.9, 1.0), (2.9, 3.0), (-0.1, 0.0)])]
    open_page(browser, page_of(write_csv("two_boxes.csv", boxes), "hover.html"))
    tooltip = browser.find_element(By.ID, "tooltip")
    canvas = browser.find_element(By.TAG_NAME, "canvas")
    px, py = project(browser, (cube(0.3, 0, 1), cube(1.5, 1, 3), cube(-0.7, -1, 0)))
    ActionChains(browser).move_to_element_with_offset(canvas, px - WIDTH / 2,
                                                      py - HEIGHT / 2).perform()
    browser.execute_async_script("requestAnimationFrame(() => requestAnimationFrame(arguments[0]))")
    assert tooltip.text.splitlines() == ["J", "x [0, 0.6]", "y [1, 2]", "z [-1, -0.4]"]
    ActionChains(browser).move_to_element_with_offset(canvas, -WIDTH / 2 + 20,
                                                      HEIGHT / 2 - 20).perform()
    browser.execute_async_script("requestAnimationFrame(() => requestAnimationFrame(arguments[0]))")
    assert not tooltip.is_displayed()


def test_components_take_colours_of_their_own(browser):
    path = output("components.csv")
    with open(path, "w") as f:
        f.write("types,x.lo,x.hi,y.lo,y.hi,z.lo,z.hi,component\n")
        f.write("cspace,0,0.4,0,1,0,1,0\ncspace,0.6,1,0,1,0,1,1\n")
    open_page(browser, page_of(path, "components.html", "--color-by", "component"))
    legend = browser.find_element(By.ID, "legend").text.splitlines()
    assert legend == ["component 0 (1)", "component 1 (1)"]
    colours = browser.execute_script(
        "return [...document.querySelectorAll('#legend .swatch')].map(e => e.style.background)")
    assert len(set(colours)) == 2


def test_the_legend_hides_and_shows_a_type(browser):
    page = page_of(write_csv("one_box.csv", ONE_BOX), "one_box.html", "--color", "J=#cc2222")
    open_page(browser, page)
    toggle = browser.find_element(By.CSS_SELECTOR, "#legend input[data-group='J']")
    shown = shade_of(screenshot(browser), RED).sum()
    toggle.click()
    assert shade_of(screenshot(browser), RED).sum() == 0
    toggle.click()
    assert shade_of(screenshot(browser), RED).sum() == shown


def test_a_surface_is_lit_from_the_upper_left(browser):
    # The boxes of a grid that the unit sphere crosses, as a solver covers a surface: lit by
    # its normals, its upper left is brighter than its lower right, and its shades spread as a
    # curved surface's do (one flat tone per face would not).
    h = 0.04
    ticks = np.arange(-1.1, 1.1, h)
    lo = np.stack(np.meshgrid(ticks, ticks, ticks, indexing="ij"), axis=-1).reshape(-1, 3)
    nearest = np.linalg.norm(np.clip(0, lo, lo + h), axis=1)  # the cell's point nearest 0
    farthest = np.linalg.norm(np.maximum(np.abs(lo), np.abs(lo + h)), axis=1)
    crossed = lo[(nearest <= 1) & (farthest >= 1)]
    boxes = [("J", [(c, c + h) for c in corner]) for corner in crossed]
    open_page(browser, page_of(write_csv("sphere.csv", boxes), "sphere.html", "--color",
                               "J=#cc2222"))
    pixels = screenshot(browser)
    red = shade_of(pixels, RED)
    luminance = pixels @ np.array([0.2126, 0.7152, 0.0722])
    assert luminance[red].std() >= 12
    rows, cols = np.nonzero(red)
    cy, cx = rows.mean(), cols.mean()
    upper_left = red & (np.arange(HEIGHT)[:, None] < cy) & (np.arange(WIDTH)[None, :] < cx)
    lower_right = red & (np.arange(HEIGHT)[:, None] > cy) & (np.arange(WIDTH)[None, :] > cx)
    assert luminance[upper_left].mean() > luminance[lower_right].mean() + 10


def test_point_sets_are_marked_by_discs_of_fixed_size(browser):
    # A C-space box spanning the plot and three RPM boxes a ten-thousandth of it wide.
    points = [(0.2, 1.5, -0.7), (0.5, 2.0, -0.5), (0.8, 2.7, -0.2)]
    boxes = [("cspace", [(0.0, 1.0), (1.0, 3.0), (-1.0, -0.999)])]
    boxes += [("RPM", [(x, x + 1e-4), (y, y + 1e-4), (z, z + 1e-4)]) for x, y, z in points]
    open_page(browser, page_of(write_csv("points.csv", boxes), "points.html"))
    orange = shade_of(screenshot(browser), ORANGE_RPM)
    rows, cols = np.mgrid[0:HEIGHT, 0:WIDTH]
    for x, y, z in points:
        px, py = project(browser, (cube(x, 0, 1), cube(y, 1, 3), cube(z, -1, -0.2 + 1e-4)))
        disc = (cols - px) ** 2 + (rows - py) ** 2 <= 8 ** 2
        assert orange[disc].sum() >= 30  # a disc of about 11 pixels across, its ring dark
    assert orange.sum() < 3 * 120


def test_zoomed_in_near_a_corner_the_boxes_still_show(browser):
    boxes = [("J", [(x / 10, x / 10 + 0.1), (1.0, 3.0), (-1.0, 0.0)]) for x in range(10)]
    page = page_of(write_csv("slabs.csv", boxes), "slabs.html", "--color", "J=#cc2222")
    open_page(browser, page)
    # Panned to a corner and zoomed in along the first view (azimuth -60, elevation 30 deg).
    target = np.array([0.9, 0.9, 0.9])
    view = np.array([np.cos(np.radians(30)) * np.cos(np.radians(-60)),
                     np.cos(np.radians(30)) * np.sin(np.radians(-60)), np.sin(np.radians(30))])
    browser.execute_script("singplotView.setCamera(arguments[0], arguments[1])",
                           list(target + 0.5 * view), list(target))
    assert shade_of(screenshot(browser), RED).mean() > 0.05


def test_2dof_rpm_discs_are_clicked_over_the_ro_curves_they_lie_on(browser):
    solver = os.environ["SINGC_PLANAR_2DOF_LINKS_SOLVER"]
    files = []
    for kind, sigma in (("RO", "0.2"), ("RPM", "0.1")):
        path = output(f"planar_2dof_{kind}.csv")
        run = subprocess.run([solver, kind, "--sigma", sigma, "--out", path], capture_output=True,
                             text=True)
        assert run.returncode == 0, run.stderr
        files.append(path)
    page = output("planar_2dof_ro_rpm.html")
    singplot(*files, "--axes", "G.x,G.y", "--html", page)
    open_page(browser, page)
    marked = {g["name"]: g["markers"] for g in browser.execute_script(
        "return singplotView.groups()")}
    assert marked == {"RO": False, "RPM": True}  # the curves are no point set
    shown = browser.execute_script("return singplotView.shown")
    canvas = browser.find_element(By.TAG_NAME, "canvas")
    info = browser.find_element(By.ID, "info")
    rpm = [i for i in range(shown) if browser.execute_script(
        f"return singplotView.describe({i})").splitlines()[1] == "types: RPM"]
    assert len(rpm) == 8
    for i in rpm:
        where = browser.execute_script(f"return singplotView.screenPosition({i})")
        ActionChains(browser).move_to_element_with_offset(
            canvas, where["x"] - WIDTH / 2 + 2, where["y"] - HEIGHT / 2 - 2).click().perform()
        assert "types: RPM" in info.text.splitlines()


def test_a_large_result_is_thinned_for_display_and_says_so(browser):
    n = 300000
    rng = np.random.default_rng(1)
    centres = rng.uniform(0, 1, size=(n, 3))
    boxes = [("J", [(c, c + 0.001) for c in row]) for row in centres]
    boxes += [("RPM", [(0.5, 0.5001)] * 3)]
    page = page_of(write_csv("large.csv", boxes), "large.html")
    open_page(browser, page)
    shown = browser.execute_script("return singplotView.shown")
    assert shown == n // 2 + 1  # one in two of J's, the single RPM box kept
    note = browser.find_element(By.ID, "note").text
    assert note == (f"Showing {shown} of {n + 1} boxes: one in 2 of J, the small ones drawn "
                    "larger to close the gaps, for display only (the result files have them "
                    "all).")
    legend = browser.find_element(By.ID, "legend").text
    assert f"J ({n // 2} of {n})" in legend


def test_the_stewart_gough_slice_renders_and_turns(browser):
    csv = output("sg_J_5.csv")
    run = subprocess.run(
        [os.environ["SINGC_STEWART_GOUGH_ORIENTATION_SOLVER"], "J", "--sigma", "5", "--out", csv,
         "--threads", "2"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    page = page_of(csv, "sg_J_5.html", "--color", "J=#cc2222")
    assert open_page(browser, page) == []
    assert fetched(browser) == []
    before = screenshot(browser)
    assert shade_of(before, RED).mean() > 0.15
    canvas = browser.find_element(By.TAG_NAME, "canvas")
    ActionChains(browser).move_to_element(canvas).click_and_hold().move_by_offset(
        -120, 60).release().perform()
    after = screenshot(browser)
    assert (np.abs(after - before).sum(axis=2) > 60).mean() > 0.05
    assert shade_of(after, RED).mean() > 0.1


def test_with_mechanism_a_click_draws_the_linkage_at_that_box(browser):
    rpm = output("planar_2dof_rpm.csv")
    run = subprocess.run([os.environ["SINGC_PLANAR_2DOF_LINKS_SOLVER"], "RPM", "--sigma", "0.1",
                          "--out", rpm], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    page = output("planar_2dof_rpm_mechanism.html")
    singplot(rpm, "--axes", "G.x,G.y,AB", "--html", page, "--mechanism",
             os.path.join(os.environ["SINGC_EXAMPLES_DIR"], "planar_2dof_links.sym"))
    assert open_page(browser, page) == []
    panel = browser.find_element(By.ID, "mechanism")
    assert not panel.is_displayed()
    canvas = browser.find_element(By.TAG_NAME, "canvas")
    where = browser.execute_script("return singplotView.screenPosition(0)")
    ActionChains(browser).move_to_element_with_offset(
        canvas, where["x"] - WIDTH / 2, where["y"] - HEIGHT / 2).click().perform()
    assert panel.is_displayed()
    box = int(browser.find_element(By.ID, "info").text.splitlines()[0].split()[-1])
    note = browser.find_element(By.ID, "mechanism-note").text
    assert note == f"The linkage at box {box}."  # 8 boxes: each is drawn
    svg = browser.find_element(By.CSS_SELECTOR, "#mechanism-picture svg")
    assert "planar_2dof_links" in svg.text
    # The caption is the configuration the linkage is drawn at: the box's own, to its digits.
    caption = svg.find_elements(By.TAG_NAME, "text")[-1].text
    values = dict(part.split(" = ") for part in caption.split(", "))
    with open(rpm) as f:
        header = f.readline().strip().split(",")
        row = f.readlines()[box - 1].strip().split(",")
    for name in ("AB", "BC", "G.x", "G.y"):
        if name in values:
            lo, hi = float(row[header.index(name + ".lo")]), float(row[header.index(name + ".hi")])
            assert float(values[name]) == pytest.approx((lo + hi) / 2, abs=2e-3)
    assert len(set(values) & {"AB", "BC", "G.x", "G.y"}) >= 2
