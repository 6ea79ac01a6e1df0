"""`Sim.step` releases the GIL: a pure-Python thread (which needs the GIL for every bytecode)
keeps making progress all through a long step() in the main thread. The thread records the
time of each of its iterations; with the GIL held, it could run only before step() starts or
after it returns (the interpreter switches threads only between bytecodes), so its records
would leave the step's interval empty (checked: the same measurement around
`sum(range(30_000_000))`, a C call that holds the GIL for 2.6 s, finds the thread in 1 of the
20 bins; around this step(), in 19 or 20)."""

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
        sim.step(20000)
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


def test_a_sim_in_use_refuses_other_threads_cleanly():
    """While one thread steps a Sim, a call from another thread raises RuntimeError (PyO3's
    borrow check) instead of touching the state; the stepping call completes unharmed."""
    scene = gs.Scene.thesis(particles=2000, width=120, height=120)
    sim = gs.Sim(scene)
    errors = []
    go = threading.Event()

    def intrude():
        go.wait()
        time.sleep(0.05)
        for call in (lambda: sim.step(1), lambda: sim.time):
            try:
                call()
            except RuntimeError as e:
                errors.append(str(e))

    t = threading.Thread(target=intrude)
    t.start()
    go.set()
    t0 = time.perf_counter()
    # long enough to outlast the intrusion on a quiet machine too (20,000 steps took 0.197 s)
    sim.step(100000)
    busy = time.perf_counter() - t0
    t.join()
    assert busy > 0.2, f"the step must outlast the intrusion ({busy:.3f} s)"
    assert len(errors) == 2 and all("borrowed" in e for e in errors), errors
    reference = gs.Sim(scene)
    reference.step(100000)
    assert sim.steps == 100000 and sim.state_hash() == reference.state_hash()


def test_ctrl_c_interrupts_a_long_step_at_a_whole_step():
    """KeyboardInterrupt (here `_thread.interrupt_main`, what Ctrl-C does) stops step(n)
    between its chunks; the Sim stays usable and continues the same trajectory."""
    import _thread

    scene = gs.Scene.thesis(particles=2000, width=120, height=120)
    sim = gs.Sim(scene)
    timer = threading.Timer(0.1, _thread.interrupt_main)
    timer.start()
    try:
        sim.step(10_000_000)
        raise AssertionError("step() was not interrupted")
    except KeyboardInterrupt:
        pass
    finally:
        timer.cancel()
    done = sim.steps
    assert 0 < done < 10_000_000
    sim.step(100)
    reference = gs.Sim(scene)
    reference.step(done + 100)
    assert sim.state_hash() == reference.state_hash()
