"""The GIL is released around the C++ work: two threads synthesize at once.

With the interpreter's switch interval far longer than the test, a thread that holds the GIL is
never made to give it up, so two threads' calls can overlap only where a call releases it
itself. Each thread stamps its calls with perf_counter_ns (which keeps the GIL); an overlap of
two stamped calls is the proof. Nothing is timed against a budget."""

import sys
import threading
import time

import screwmesh
from conftest import sample

CALLS = 400


def stamped_calls(relative_screws, start, results, spans):
    start.wait()
    for _ in range(CALLS):
        t0 = time.perf_counter_ns()
        results.append(screwmesh.synthesize(relative_screws=relative_screws))
        spans.append((t0, time.perf_counter_ns()))


def overlaps(a, b):
    """How many calls of a overlap a call of b (both sorted by start)."""
    count, j = 0, 0
    for s, e in a:
        while j < len(b) and b[j][1] < s:
            j += 1
        if j < len(b) and b[j][0] < e:
            count += 1
    return count


def test_two_threads_synthesize_at_once_and_agree():
    screws = sample("tsai_roth.json")["relative_screws"]
    expected = screwmesh.synthesize(relative_screws=screws)
    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        start = threading.Event()
        results, spans = [[], []], [[], []]
        threads = [threading.Thread(target=stamped_calls, args=(screws, start, results[k], spans[k])) for k in range(2)]
        for t in threads:
            t.start()
        start.set()
        for t in threads:
            t.join()
    finally:
        sys.setswitchinterval(interval)
    assert all(r == expected for k in range(2) for r in results[k])
    assert overlaps(spans[0], spans[1]) > 0
