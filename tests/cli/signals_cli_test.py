#!/usr/bin/python3
"""Signals end to end, beside interrupt_cli_test.sh's Ctrl-C cases: SIGTERM
stops a long run as Ctrl-C does (exit 130, nothing under a final name); a
second Ctrl-C kills a command at once even inside a wait the first cannot
cut (one large OpenGL frame), as the shell's default would (the process
dies of SIGINT instead of exiting); and an interrupted GPI solve leaves no
policy file, no cache file and no temporary file. Python, not bash: only
the return code of a child tells "exited with 130" from "killed by SIGINT".
Needs SAFETRACK (the binary).
"""
import os
import signal
import subprocess
import sys
import tempfile
import time

SAFETRACK = os.path.abspath(os.environ.get("SAFETRACK", "build/safetrack"))
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def caught(pid, signal_number):
    """Whether /proc says the process has a handler for the signal."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("SigCgt:"):
                    return bool(int(line.split()[1], 16) >> (signal_number - 1) & 1)
    except OSError:
        pass
    return False


def start(args, cwd, signal_number):
    """Starts safetrack and waits (up to 30 s) until its handler for the
    signal is installed."""
    process = subprocess.Popen([SAFETRACK, *args], cwd=cwd,
                               stdout=subprocess.DEVNULL,
                               stderr=subprocess.PIPE, text=True)
    for _ in range(3000):
        if caught(process.pid, signal_number) or process.poll() is not None:
            break
        time.sleep(0.01)
    return process


def leftovers(folder):
    """Temporary files (".NAME.tmp.XXXXXXXXXXXX") anywhere under folder."""
    found = []
    for root, _, files in os.walk(folder):
        found += [os.path.join(root, f) for f in files if ".tmp." in f]
    return found


def main():
    work = tempfile.mkdtemp(prefix="safetrack-signals-")
    subprocess.run([SAFETRACK, "run", "--steps", "40", "--no-timing", "-q",
                    "--no-gif", "--no-report", "--out", f"{work}/short"],
                   check=True)

    # SIGTERM during a long run (200,000 CEC steps: about 10 s).
    run = start(["run", "--steps", "200000", "--no-gif", "--no-report",
                 "--out", f"{work}/long"], work, signal.SIGTERM)
    time.sleep(0.3)
    sent = time.monotonic()
    run.send_signal(signal.SIGTERM)
    code = run.wait(timeout=60)
    check(code == 130, f"SIGTERM: exit {code}, expected 130 ({run.stderr.read()})")
    check(time.monotonic() - sent < 5, "SIGTERM: took more than 5 s to stop")
    check(not os.path.exists(f"{work}/long/trajectory.csv"),
          "SIGTERM: trajectory.csv was written")
    check(not leftovers(work), f"SIGTERM: temporary files {leftovers(work)}")

    # A second Ctrl-C inside a single 8192 x 8192 3D frame at 16 samples
    # (seconds of OpenGL that no check can cut).
    frame = start(["render", f"{work}/short/trajectory.csv", "--view", "3d",
                   "--size", "8192x8192", "--msaa", "16", "--step", "0",
                   "--out", f"{work}/big.png", "-q"], work, signal.SIGINT)
    time.sleep(0.5)
    frame.send_signal(signal.SIGINT)
    time.sleep(0.3)
    still_drawing = frame.poll() is None
    check(still_drawing, "second Ctrl-C: the frame ended before the second "
          "signal (the test needs a draw longer than 0.8 s)")
    if still_drawing:
        check(not caught(frame.pid, signal.SIGINT),
              "second Ctrl-C: the handler is still installed after the first")
        sent = time.monotonic()
        frame.send_signal(signal.SIGINT)
        code = frame.wait(timeout=60)
        check(code == -signal.SIGINT,
              f"second Ctrl-C: return code {code}, expected death by SIGINT")
        check(time.monotonic() - sent < 2, "second Ctrl-C: not at once")
    else:
        frame.wait()
    check(not os.path.exists(f"{work}/big.png"), "second Ctrl-C: big.png exists")
    check(not leftovers(work), f"second Ctrl-C: temporary files {leftovers(work)}")

    # An interrupted GPI solve (the default grid takes seconds): no policy,
    # no cache, no temporary file.
    for args in (["gpi", "--out", f"{work}/p.policy"],
                 ["run", "--controller", "gpi", "--steps", "5", "--no-gif",
                  "--no-report", "--out", f"{work}/gpi-run"]):
        solve = start(args, work, signal.SIGINT)
        time.sleep(0.2)
        solve.send_signal(signal.SIGINT)
        code = solve.wait(timeout=60)
        what = " ".join(args[:3])
        check(code == 130, f"{what}: exit {code}, expected 130")
        check(not os.path.exists(f"{work}/p.policy"), f"{what}: p.policy exists")
        cache = f"{work}/out/gpi"
        check(not os.path.isdir(cache) or not os.listdir(cache),
              f"{what}: a cache file was written: {os.listdir(cache) if os.path.isdir(cache) else ''}")
        check(not os.path.exists(f"{work}/gpi-run/trajectory.csv"),
              f"{what}: trajectory.csv exists")
        check(not leftovers(work), f"{what}: temporary files {leftovers(work)}")

    subprocess.run(["rm", "-rf", work])
    print(f"signals_cli_test: {'all checks passed' if not failures else f'{len(failures)} check(s) failed'}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
