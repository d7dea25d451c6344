"""The converse problem: a fixed ring in a shrinking rigid sphere takes the morphologies of growth.

The paper (Discussion): "an invariant filament getting gradually compressed by a shrinking
shell yields the same morphologies" as a growing one, with sigma (and l := L / 2 pi R_f, R_f no
longer constant) read at the moment. Ours: scenes/paper/ring_in_shrinking_rigid_sphere.yaml,
whose cavity shrinks so that l(t) = R_f(0) / R_f(t) = exp(t) and sigma(t) = (sigma_0 - 1) / l + 1.
The order_parameters observer measures against the ring's own R_f(0), so l is the time's
exp(t) and U_b R_f(t) / EI is its `bending` / l. Checked against `tendril reference` at the
sigma of each moment, as for a ring grown in a cavity of that size:
- first self-contact: l* where far_distance falls to 2r, against l*(sigma*);
- before it, U_b against eq. 1 (the e-cone rim), 3 %;
- after it, without friction, U_b against eq. 2 (the spiral), and the spiral's order, D < 0.2;
- with friction mu = 1 the classical morphology, D > 0.2 (as growth gives, Fig. 4a).
"""
import math
import os

from .common import crossing, interpolate, number, print_table, read_csv

SCENE = "paper/ring_in_shrinking_rigid_sphere.yaml"


def sigma_at(sigma0, l):
    """The cavity's R / r when the ring's R_f has shrunk by l."""
    return (sigma0 - 1) / l + 1


def reference_at(runner, sigma, l):
    """`tendril reference` at one sigma and l: its first row (l, eq1, eq2, l_star, ...)."""
    return runner.reference("--sigma", "%.9g" % sigma, "--l", "%.9g:%.9g" % (l, 1.001 * l), "--points", "2")[0]


def observations(run_dir):
    """order_parameters.csv with l(t) = exp(t) and U_b R_f(t) / EI = bending / l(t) added."""
    op = read_csv(os.path.join(run_dir, "order_parameters.csv"))
    for r in op:
        r["l_shrink"] = math.exp(number(r.get("time")))
        r["bending_now"] = number(r.get("bending")) / r["l_shrink"]
    return op


def converse(runner, size, out):
    quick = size == "quick"
    sigma0, r = 20, 0.0005
    resolution = 64 if quick else 128
    l_end, l_end_friction = 3.0, 2.5
    seeds = [1] if quick else [1, 2]
    tol_lstar, tol_eq1, tol_eq2 = 0.01, 0.03, (0.08 if quick else 0.06)
    rows, ok = [], True

    run_dir, wall = runner.run("converse_mu0", SCENE, {"sigma": sigma0, "mu": 0, "l_end": l_end, "resolution": resolution})
    op = observations(run_dir)
    reached = number(op[-1]["l_shrink"]) >= 0.999 * l_end if op else False
    ok &= reached
    lstar = crossing(op, "l_shrink", "far_distance", 2 * r)
    sigma_star = sigma_at(sigma0, lstar) if math.isfinite(lstar) else math.nan
    ref_star = number(reference_at(runner, sigma_star, lstar)["l_star"]) if math.isfinite(lstar) else math.nan
    good = math.isfinite(lstar) and abs(lstar - ref_star) <= tol_lstar * ref_star
    ok &= good
    rows.append(["first self-contact l*", "mu = 0", "%.3f" % sigma_star, "l*(sigma) = %.4f" % ref_star, "%.4f" % lstar,
                 "%+.2f%%" % (100 * (lstar / ref_star - 1)), "%.0f%%" % (100 * tol_lstar), "yes" if good else "NO"])
    # Eq. 2 is the paper's approximation of a dense coil; below sigma ~ 8 (l > 2.75 here) it
    # overestimates U_b more and more, by 7.5 % and 7.8 % at l = 2.9 (sigma 7.55) at 64 and 128
    # elements alike (repro/README.md): its own error there, not the run's.
    for l in (1.5, 1.9, 2.5, 2.75):
        eq = "eq1" if l < lstar else "eq2"
        sigma = sigma_at(sigma0, l)
        paper = number(reference_at(runner, sigma, l)[eq])
        ours = interpolate(op, "l_shrink", "bending_now", l)
        tol = tol_eq1 if eq == "eq1" else tol_eq2
        good = math.isfinite(ours) and abs(ours - paper) <= tol * paper
        ok &= good
        rows.append(["U_b R_f/EI at l = %g" % l, "mu = 0", "%.3f" % sigma, "%s = %.3f" % ("eq. 1" if eq == "eq1" else "eq. 2", paper),
                     "%.3f" % ours, "%+.1f%%" % (100 * (ours / paper - 1)), "%.0f%%" % (100 * tol), "yes" if good else "NO"])
    D = number(op[-1].get("turning_disorder")) if op else math.nan
    good = D < 0.2
    ok &= good
    rows.append(["turning disorder D at l = %g" % l_end, "mu = 0", "%.3f" % sigma_at(sigma0, l_end), "spiral: D ~ 0",
                 "%.3f" % D, "", "< 0.2", "yes" if good else "NO"])
    walls = [wall]

    for seed in seeds:
        run_dir, wall = runner.run("converse_mu1_seed%d" % seed, SCENE,
                                   {"sigma": sigma0, "mu": 1, "seed": seed, "l_end": l_end_friction, "resolution": resolution,
                                    **{"observers.%d.every" % i: 50 for i in range(3)}})
        walls.append(wall)
        op = observations(run_dir)
        reached = bool(op) and number(op[-1]["l_shrink"]) >= 0.999 * l_end_friction
        D = number(op[-1].get("turning_disorder")) if op else math.nan
        good = reached and D > 0.2
        ok &= good
        rows.append(["turning disorder D at l = %g (seed %d)" % (l_end_friction, seed), "mu = 1",
                     "%.3f" % sigma_at(sigma0, l_end_friction), "classical: D > 0", "%.3f" % D, "", "> 0.2",
                     "yes" if good else "NO"])
    print_table("the converse problem: a ring of fixed length in a rigid sphere shrinking from sigma = %d, %d elements "
                "(paper: the morphologies of growth, sigma read at the moment); runs %s"
                % (sigma0, resolution, ", ".join("%.1f s" % w for w in walls)),
                ["what", "friction", "sigma then", "growth at that sigma", "tendril", "vs growth", "tolerance", "within"], rows,
                os.path.join(out, "converse.csv"))
    return ok


converse.__doc__ = __doc__
