"""Shared fixtures: the examples, and their compiled models (built once per test run)."""

import os

import pytest

import singc


def example(name):
    return os.path.join(os.environ["SINGC_EXAMPLES_DIR"], name + ".sym")


def output(name):
    return os.path.join(os.environ["SINGC_TEST_OUTPUT_DIR"], name)


@pytest.fixture(scope="package")
def three_slider():
    return singc.compile(example("three_slider"))


@pytest.fixture(scope="package")
def planar_2dof():
    return singc.compile(example("planar_2dof"))
