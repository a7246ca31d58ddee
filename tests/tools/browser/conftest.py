"""The page tests' fixtures: singplot, a headless Chromium with the network off (started as
tools/page-screenshot starts it), and helpers to read what it shows (a screenshot as an RGB
array)."""

import importlib.machinery
import importlib.util
import io
import os
import subprocess

import numpy as np
import pytest
from PIL import Image

WIDTH, HEIGHT = 1000, 750


def output(name):
    return os.path.join(os.environ["SINGPLOT_TEST_OUTPUT_DIR"], name)


def singplot(*args):
    """Runs singplot; fails the test with its error output when it fails."""
    run = subprocess.run([os.environ["SINGPLOT"], *args], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    return run


def _page_screenshot():
    """tools/page-screenshot, whose browser and page loading the tests use as they are."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tools",
                        "page-screenshot")
    loader = importlib.machinery.SourceFileLoader("page_screenshot", path)
    module = importlib.util.module_from_spec(importlib.util.spec_from_loader(loader.name, loader))
    loader.exec_module(module)
    return module


_TOOL = _page_screenshot()


@pytest.fixture(scope="session")
def browser():
    driver = _TOOL.start_browser(WIDTH, HEIGHT, log=True)
    assert driver.execute_script("return [window.innerWidth, window.innerHeight]") == [WIDTH,
                                                                                       HEIGHT]
    yield driver
    driver.quit()


def open_page(driver, path):
    """Loads the page and waits until its first frame is drawn; returns the console errors."""
    driver.get_log("browser")  # forget what earlier pages logged
    _TOOL.open_page(driver, path, timeout=60)
    return [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]


def screenshot(driver):
    """The window as an H x W x 3 array of 0..255, its panels (title, legend, values, help)
    painted white: what is left is the plot."""
    image = Image.open(io.BytesIO(driver.get_screenshot_as_png())).convert("RGB")
    pixels = np.asarray(image).astype(int)
    for panel in driver.execute_script(
            "return [...document.querySelectorAll('.panel')].filter(e => e.offsetParent)"
            ".map(e => { const r = e.getBoundingClientRect();"
            " return [r.left, r.top, r.right, r.bottom]; })"):
        left, top, right, bottom = (int(round(v)) for v in panel)
        pixels[max(top - 1, 0):bottom + 1, max(left - 1, 0):right + 1] = 255
    return pixels


def shade_of(pixels, rgb):
    """Where the pixels are a shade of `rgb`: a lit or shadowed face keeps its colour's
    direction (cosine above 0.985) and stays saturated, unlike the white, grey and black
    around it."""
    target = np.array(rgb, dtype=float)
    p = pixels.astype(float)
    norms = np.linalg.norm(p, axis=2) * np.linalg.norm(target)
    cosine = (p @ target) / np.maximum(norms, 1e-9)
    return (cosine > 0.985) & (p.max(axis=2) - p.min(axis=2) > 40)
