#!/usr/bin/python3
"""`tendril repro` shares a simulation between two cases (repro/tendril_repro/common.py,
Runner.adopt): a finished sweep run whose resolved scene is another sweep's run but for its
wall-time limit is copied in, and that sweep then keeps it (its table reads the copy); a run of
other physics, an unfinished one, or a run already there is left alone. Through the CLI
(`tendril check --resolved`, `tendril sweep`); no simulation is run.
Usage: test_runner_adopt.py BINDIR REPRO_SOURCE_DIR SCENES_DIR"""
import importlib
import json
import os
import sys
import tempfile

BINDIR, REPRO, SCENES = sys.argv[1:4]
sys.path.insert(0, REPRO)
common = importlib.import_module("tendril_repro.common")
failures = []
SCENE = "paper/ring_in_sheet.yaml"
PHYSICS = {"sigma": 30, "gamma": 10000, "level": 2, "resolution": 16, "l_end": 1.01, "epsilon": 10, "seed": 1}


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL: " + msg)


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def made_run(runner, folder, settings, status):
    """A sweep run's folder as `tendril sweep` leaves it (its scene, record and summary)."""
    write(os.path.join(folder, "scene.yaml"), runner.resolved_scene(SCENE, settings))
    write(os.path.join(folder, "run.json"), json.dumps({"status": status, "exit": 0, "reason": "t_end reached"}))
    write(os.path.join(folder, "summary.json"), json.dumps({"status": "finished", "steps": 1234}))


with tempfile.TemporaryDirectory() as root:
    runner = common.Runner(root, BINDIR, SCENES)
    source = os.path.join(root, "upper", "runs", "epsilon=10_gamma=10000_seed=1")
    made_run(runner, source, dict(PHYSICS, **{"integrator.wall_time": 7200}), "finished")
    here = dict(PHYSICS, **{"integrator.wall_time": 14400})

    check(runner.adopt("lower", "epsilon=10_seed=1", source, SCENE, here), "the same physics was not adopted")
    target = os.path.join(root, "lower", "runs", "epsilon=10_seed=1")
    record = common.read_json(os.path.join(target, "run.json")) or {}
    check(record.get("status") == "finished" and record.get("adopted_from") == source,
          "the copy's record: %r" % record)
    with open(os.path.join(target, "scene.yaml")) as f:
        check(f.read() == runner.resolved_scene(SCENE, here), "the copy's scene.yaml is not its own sweep's")
    check(not os.path.exists(target + ".part"), "a partial copy was left behind")
    check(not runner.adopt("lower", "epsilon=10_seed=1", source, SCENE, here), "a run already there was replaced")

    # Other physics (a softer sheet), or a source that did not finish: nothing is copied.
    check(not runner.adopt("lower", "epsilon=100_seed=1", source, SCENE, dict(here, epsilon=100)),
          "a run of other physics was adopted")
    check(not os.path.exists(os.path.join(root, "lower", "runs", "epsilon=100_seed=1")), "a folder was made for it")
    failed = os.path.join(root, "upper", "runs", "failed")
    made_run(runner, failed, dict(PHYSICS, **{"integrator.wall_time": 7200}), "failed")
    check(not runner.adopt("lower", "epsilon=10_seed=2", failed, SCENE, here), "a failed run was adopted")

    # The sweep keeps the copy: nothing to run, its table reads the copied summary.
    spec = {"scene": SCENE, "grid": {"epsilon": [10]}, "seeds": [1],
            "set": {k: v for k, v in here.items() if k not in ("epsilon", "seed")}, "threads_per_run": 1}
    rows, _ = runner.sweep("lower", spec)
    check(len(rows) == 1 and rows[0]["status"] == "finished" and rows[0].get("steps") == "1234",
          "the sweep's table: %r" % rows)

print("FAILED: %d" % len(failures) if failures else "all checks passed")
sys.exit(1 if failures else 0)
