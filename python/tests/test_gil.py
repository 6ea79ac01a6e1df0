"""`Sim.step` releases the GIL: a pure-Python thread (which needs the GIL for every bytecode)
keeps making progress all through a long step() in the main thread. The thread records the
time of each of its iterations; with the GIL held, it could run only before step() starts or
after it returns (the interpreter switches threads only between bytecodes), so its records
would leave the step's interval empty (checked: the same measurement around
`sum(range(30_000_000))`, a C call that holds the GIL for 2.6 s, finds the thread in 1 of the
20 bins; around this step(), in 19)."""

import threading
import time

import granshear as gs


def test_another_thread_runs_while_step_runs():
    sim = gs.Sim(gs.Scene.thesis(particles=2000, width=120, height=120))
    stamps = []
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            stamps.append(time.perf_counter())

    t = threading.Thread(target=spin)
    t.start()
    try:
        time.sleep(0.01)
        t0 = time.perf_counter()
        sim.step(6000)
        t1 = time.perf_counter()
    finally:
        stop.set()
        t.join()
    duration = t1 - t0
    assert duration > 0.2, f"the step must last long enough to measure ({duration:.3f} s)"
    # Split the step's interval into 20 bins: the thread ran in (nearly) every one of them.
    bins = 20
    hit = {int((s - t0) / duration * bins) for s in stamps if t0 < s < t1}
    assert len(hit) >= bins - 2, f"the thread ran in only {len(hit)} of {bins} bins"
