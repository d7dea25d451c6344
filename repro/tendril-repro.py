#!/usr/bin/python3
"""tendril repro CASE [--size quick|full] [--out DIR] [--keep]: a result of the paper, rerun.

Each case runs the scenes it needs with the installed tendril, prints what it reproduces, the
paper's value and ours side by side with the wall time, and writes the table it printed to
OUT/CASE.csv. `--size quick` (the default) is the smallest size that still shows the result
(seconds to a minute); `--size full` is the size the comparison in repro/README.md was made at.
`tendril repro --list` names the cases. The cases are the modules of tendril_repro/.
Exit status: 0 reproduced within the stated tolerance, 1 not reproduced or a run failed,
2 bad input.
"""
import argparse
import os
import shutil
import signal
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.realpath(__file__))
# Scenes and the cases' modules: installed beside the programs (share/tendril/), else the source
# tree's (the build copies this script with the source folders written below).
SOURCE_SCENES = "@TENDRIL_SOURCE_SCENES@"
SOURCE_MODULES = "@TENDRIL_SOURCE_REPRO@"


def find(env, installed, source, marker, what):
    for d in (os.environ.get(env, ""), os.path.join(HERE, "..", "share", "tendril", installed), source):
        if d and os.path.exists(os.path.join(d, marker)):
            return os.path.realpath(d)
    print("tendril repro: cannot find the %s (set %s)" % (what, env), file=sys.stderr)
    sys.exit(2)


sys.path.insert(0, find("TENDRIL_REPRO_MODULES", "repro", SOURCE_MODULES, os.path.join("tendril_repro", "__init__.py"),
                        "cases' modules"))
from tendril_repro import CASES  # noqa: E402
from tendril_repro.common import InputError, Runner, install_stop_handlers  # noqa: E402


def main(argv):
    ap = argparse.ArgumentParser(prog="tendril repro", description=__doc__.split("\n")[0])
    ap.add_argument("case", nargs="?", help="what to reproduce (--list names them)")
    ap.add_argument("--size", choices=("quick", "full"), default="quick")
    ap.add_argument("--out", help="where the runs and tables go (default: a temporary folder, removed)")
    ap.add_argument("--list", action="store_true", help="name the cases and what they reproduce")
    args = ap.parse_args(argv)
    if args.list or not args.case:
        for name, fn in CASES.items():
            print("%-*s  %s" % (max(map(len, CASES)), name, fn.__doc__.strip().splitlines()[0]))
        return 0 if args.list else 2
    if args.case not in CASES:
        print("tendril repro: no case '%s' (known: %s)" % (args.case, ", ".join(CASES)), file=sys.stderr)
        return 2
    out = args.out or tempfile.mkdtemp(prefix="tendril_repro_")
    os.makedirs(out, exist_ok=True)
    install_stop_handlers()
    try:
        scenes = find("TENDRIL_SCENES", "scenes", SOURCE_SCENES, os.path.join("paper", "ring_in_rigid_sphere.yaml"),
                      "scenes (the scenes/ folder)")
        runner = Runner(out, HERE, scenes)
        start = time.monotonic()
        ok = CASES[args.case](runner, args.size, out)
        print("%s: %s in %.1f s (size %s); tables in %s" % (args.case, "reproduced" if ok else "NOT reproduced",
                                                           time.monotonic() - start, args.size,
                                                           out if args.out else "(removed)"))
        return 0 if ok else 1
    except InputError as e:
        print("tendril repro: " + str(e), file=sys.stderr)
        return 2
    except RuntimeError as e:
        print("tendril repro: " + str(e), file=sys.stderr)
        return 1
    except KeyboardInterrupt as e:
        # The runs stop after their current step and keep their checkpoints; a sweep's rerun
        # continues them (with --out).
        signum = getattr(e, "signum", signal.SIGINT)
        print("tendril repro: %s interrupted by %s" % (args.case, signal.Signals(signum).name), file=sys.stderr)
        return 128 + signum
    finally:
        if not args.out:
            shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
