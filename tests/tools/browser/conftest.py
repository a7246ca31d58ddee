"""The page tests' fixtures: singplot, a headless Chromium with the network off, and helpers
to read what it shows (a screenshot as an RGB array)."""

import io
import os
import subprocess

import numpy as np
import pytest
from PIL import Image
from selenium import webdriver
from selenium.webdriver.chrome.service import Service

WIDTH, HEIGHT = 1000, 750


def output(name):
    return os.path.join(os.environ["SINGPLOT_TEST_OUTPUT_DIR"], name)


def singplot(*args):
    """Runs singplot; fails the test with its error output when it fails."""
    run = subprocess.run([os.environ["SINGPLOT"], *args], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    return run


@pytest.fixture(scope="session")
def browser():
    options = webdriver.ChromeOptions()
    # WebGL without a GPU: SwiftShader, Chromium's software renderer. Every request goes to a
    # proxy that does not exist, so a page that needed the network would fail to load.
    for argument in ["--headless=new", "--no-sandbox", "--use-angle=swiftshader",
                     "--enable-unsafe-swiftshader", f"--window-size={WIDTH},{HEIGHT}",
                     "--force-device-scale-factor=1", "--proxy-server=127.0.0.1:9",
                     "--proxy-bypass-list=<-loopback>"]:
        options.add_argument(argument)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(os.environ.get("CHROMEDRIVER",
                                                             "/usr/bin/chromedriver")),
                              options=options)
    # The window's frame takes part of --window-size: grow it until the page is WIDTH x HEIGHT.
    driver.get("about:blank")
    inner = driver.execute_script("return [window.innerWidth, window.innerHeight]")
    driver.set_window_size(2 * WIDTH - inner[0], 2 * HEIGHT - inner[1])
    assert driver.execute_script("return [window.innerWidth, window.innerHeight]") == [WIDTH,
                                                                                       HEIGHT]
    yield driver
    driver.quit()


def open_page(driver, path):
    """Loads the page and waits until its first frame is drawn; returns the console errors."""
    driver.get_log("browser")  # forget what earlier pages logged
    driver.get("file://" + os.path.abspath(path))
    driver.set_script_timeout(60)
    driver.execute_async_script(
        "const done = arguments[0];"
        "(function wait() { if (window.singplotView && singplotView.frames() > 0) done();"
        " else setTimeout(wait, 50); })();")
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
