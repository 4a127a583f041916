"""Shared by the bench drivers: one whole-process `wtsim run` with overrides, timed, and the
Markdown report written to stdout and optionally to a file."""
import subprocess
import time


def timed_run(wtsim, case, out, sets):
    """Runs `wtsim run CASE -o OUT --set S...` quietly; returns (CompletedProcess, wall seconds)."""
    cmd = [wtsim, "run", case, "--progress", "none", "--overwrite", "-o", out]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r, time.monotonic() - t0


def report(lines, output=""):
    text = "\n".join(lines) + "\n"
    print(text)
    if output:
        with open(output, "w") as f:
            f.write(text)
