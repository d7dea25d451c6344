#!/usr/bin/python3
"""`tendril repro`'s runs continue where they stopped (repro/tendril_repro/common.py, Runner.run):
a case's run interrupted by SIGINT (or by SIGTERM, as a scheduler stops a job, with SIGINT
ignored, as in a background job) stops after its step with a checkpoint; rerun with the same
--out it resumes into its folder and ends with the uninterrupted run's energy.csv to the bit; a
finished run is kept; an edited scene starts afresh. Through the CLI: the run is a real
`tendril run` of a Newmark scene (a ring growing in a rigid sphere with contact, a few seconds).
Usage: test_runner_resume.py BINDIR REPRO_SOURCE_DIR SCENES_DIR"""
import importlib
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

BINDIR, REPRO, SCENES = sys.argv[1:4]
sys.path.insert(0, REPRO)
common = importlib.import_module("tendril_repro.common")
failures = []
# Full Newton resumes to the bit (a kept factorization, newton: reuse or krylov, is not in a
# checkpoint: such a run resumes within the Newton tolerance, docs/dynamics.md). To l = 2, before
# the ring's first self-contact (l* ~ 2.08), as this tests the runner; resuming past contact is
# tested through the CLI (Robust.ARingResumedPastItsFirstSelfContactContinuesToTheBit, a defect
# this test first found). The tighter error tolerance makes the run a few seconds long, so the
# SIGINT lands in its middle.
SETTINGS = {"resolution": 256, "l_end": 2.0, "integrator.newton": "full", "integrator.error_tolerance": 2e-5}
SCENE = "ring.yaml"


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL: " + msg)


def read(path):
    with open(path) as f:
        return f.read()


def interrupted_run(root, scenes, name="cut", signum=signal.SIGINT, as_tendril_repro=False):
    """Runs the case's run `name` in a child Python and sends it `signum` once tendril has started.
    as_tendril_repro: the child starts as a background job does (SIGINT ignored) and installs
    tendril repro's stop handlers, as its main does."""
    prologue = ("import signal; signal.signal(signal.SIGINT, signal.SIG_IGN)\n"
                "from tendril_repro.common import install_stop_handlers; install_stop_handlers()\n"
                if as_tendril_repro else "")
    child = subprocess.Popen([sys.executable, "-c", (
        "import sys; sys.path.insert(0, %r)\n" + prologue +
        "from tendril_repro.common import Runner\n"
        "Runner(%r, %r, %r).run(%r, %r, %r)\n") % (REPRO, root, BINDIR, scenes, name, SCENE, SETTINGS)],
        stderr=subprocess.PIPE, text=True)
    summary = os.path.join(root, name, "summary.json")
    deadline = time.monotonic() + 120
    while not os.path.exists(summary) and time.monotonic() < deadline and child.poll() is None:
        time.sleep(0.05)
    time.sleep(0.5)
    child.send_signal(signum)
    _, err = child.communicate(timeout=300)
    return child.returncode, err


def main():
    tmp = tempfile.mkdtemp(prefix="tendril_runner_resume_")
    try:
        scenes = os.path.join(tmp, "scenes")
        os.makedirs(scenes)
        shutil.copy(os.path.join(SCENES, "paper", "ring_in_rigid_sphere_contact.yaml"), os.path.join(scenes, SCENE))
        root = os.path.join(tmp, "out")
        runner = common.Runner(root, BINDIR, scenes)
        ref, _ = runner.run("ref", SCENE, SETTINGS)

        code, err = interrupted_run(root, scenes)
        cut = os.path.join(root, "cut")
        status = (common.read_json(os.path.join(cut, "summary.json")) or {}).get("status")
        check(code != 0 and "KeyboardInterrupt" in err, "the interrupted case stops with the interrupt (exit %s)" % code)
        check(status == "stopped", "the run stopped cleanly on the forwarded SIGINT: status %s" % status)
        check(os.path.isfile(os.path.join(cut, "checkpoint.txt")), "the stopped run wrote its checkpoint")
        stopped_at = (common.read_json(os.path.join(cut, "summary.json")) or {}).get("steps", 0)
        ref_steps = common.read_json(os.path.join(ref, "summary.json"))["steps"]
        check(0 < stopped_at < ref_steps, "stopped part way: step %s of %s" % (stopped_at, ref_steps))

        out, wall = runner.run("cut", SCENE, SETTINGS)
        resumed = (common.read_json(os.path.join(out, "repro_run.json")) or {}).get("resumed")
        check(resumed == [{"status": "stopped", "steps": stopped_at}], "the rerun resumed at step %s: %s" % (stopped_at, resumed))
        check(common.read_json(os.path.join(out, "summary.json"))["status"] == "finished", "the rerun finished the run")
        got, want = read(os.path.join(out, "energy.csv")).splitlines(), read(os.path.join(ref, "energy.csv")).splitlines()
        first = next((i for i, (a, b) in enumerate(zip(got, want)) if a != b), min(len(got), len(want)))
        check(got == want, "resumed into its folder (at step %s), the run's energy.csv is the uninterrupted run's to the "
              "bit: %d against %d lines, first difference at line %d:\n  %s\n  %s" % (
                  stopped_at, len(got), len(want), first, got[first] if first < len(got) else "",
                  want[first] if first < len(want) else ""))
        check(wall > 0, "the wall time counts both legs")

        # A scheduler's SIGTERM, to a case started in the background (SIGINT ignored), reaches the run
        # too: it stops with its checkpoint and the rerun ends as the uninterrupted run.
        code, err = interrupted_run(root, scenes, "term", signal.SIGTERM, as_tendril_repro=True)
        term = os.path.join(root, "term")
        status = (common.read_json(os.path.join(term, "summary.json")) or {}).get("status")
        check(code != 0 and "Stopped: SIGTERM" in err, "SIGTERM stops the case (exit %s): %s" % (code, err[-300:]))
        check(status == "stopped" and os.path.isfile(os.path.join(term, "checkpoint.txt")),
              "the run stopped cleanly on the forwarded SIGTERM, with its checkpoint: status %s" % status)
        out_term, _ = runner.run("term", SCENE, SETTINGS)
        check(read(os.path.join(out_term, "energy.csv")) == read(os.path.join(ref, "energy.csv")),
              "resumed after SIGTERM, the run ends as the uninterrupted one")

        before = os.path.getmtime(os.path.join(out, "summary.json"))
        again, _ = runner.run("cut", SCENE, SETTINGS)
        check(os.path.getmtime(os.path.join(again, "summary.json")) == before, "a finished run is kept, not rerun")

        with open(os.path.join(scenes, SCENE), "a") as f:
            f.write("# edited\n")
        runner.run("cut", SCENE, SETTINGS)
        check(os.path.getmtime(os.path.join(out, "summary.json")) != before, "an edited scene starts the run afresh")
        runner.run("cut", SCENE, dict(SETTINGS, l_end=1.5))
        check(abs(common.read_json(os.path.join(out, "summary.json"))["time"] - 0.405465) < 1e-3,
              "other settings start afresh (t_end = ln 1.5)")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
