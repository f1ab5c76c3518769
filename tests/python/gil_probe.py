"""Whether a call releases the GIL: a second Python thread ticks every
millisecond while the call runs. Held throughout, the thread could not tick
at all during it."""
import threading
import time


def ticks_during(call):
    """Runs call(); returns (its seconds, the other thread's ticks meanwhile)."""
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    thread = threading.Thread(target=count)
    thread.start()
    start = time.monotonic()
    call()
    elapsed = time.monotonic() - start
    done.set()
    thread.join()
    return elapsed, len([t for t in ticks if start <= t <= start + elapsed])
