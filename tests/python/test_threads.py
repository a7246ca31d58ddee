"""A solve releases the GIL, and an interrupt stops it with the boxes found so far."""

import signal
import threading
import time

import singc  # noqa: F401 (the fixtures compile with it)


def test_another_python_thread_runs_during_a_solve(planar_2dof):
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    counter = threading.Thread(target=count)
    counter.start()
    started = time.monotonic()
    r = planar_2dof.solve("cspace", sigma=0.2, threads=1)
    finished = time.monotonic()
    done.set()
    counter.join()
    assert r.complete
    during = [t for t in ticks if started < t < finished]
    # The solve takes seconds; a thread held off by the GIL would hardly tick. Free, it ticks
    # about 100 times a second; a quarter of that is asked, for a busy machine.
    assert finished - started > 0.5
    assert len(during) > 25 * (finished - started)


def test_an_interrupt_stops_the_solve_incomplete(planar_2dof):
    timer = threading.Timer(0.5, lambda: signal.raise_signal(signal.SIGINT))
    timer.start()
    started = time.monotonic()
    r = planar_2dof.solve("cspace", sigma=0.01)
    elapsed = time.monotonic() - started
    timer.join()
    assert not r.complete
    assert elapsed < 10
    assert len(r) > 0
