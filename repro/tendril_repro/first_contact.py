"""First self-contact l* in a rigid frictionless sphere against sigma (main text)."""
import math
import os

from .common import crossing, number, print_table, read_csv


def first_contact(runner, size, out):
    """First self-contact l* of a ring growing in a rigid frictionless sphere, against sigma.

    The paper: l* = 2.127 for r -> 0 (the m = 2 saddle's far points meet; Guven & Vazquez-
    Montejo 2012). Ours: the l at which the smallest distance between far-apart centreline
    segments (order_parameters' far_distance) falls to 2r, for sigma = 20, 40, 80, against the
    finite-r reference of `tendril reference` at each sigma; then the r -> 0 limit by fitting
    l* = a + b / sigma through the runs.
    """
    quick = size == "quick"
    sigmas = [20, 40] if quick else [20, 40, 80]
    settings = {"resolution": 64, "steps": 60} if quick else {"resolution": 256, "steps": 400}
    tolerance = 0.01 if quick else 0.003  # relative, against the finite-r reference
    rows, ok, fit = [], True, []
    for sigma in sigmas:
        ref = runner.reference("--sigma", str(sigma), "--l", "1:1.01", "--points", "2")[0]
        lstar_ref, lstar_thin = number(ref["l_star"]), number(ref["l_star_thin"])
        # The costly chirality is not needed here (observers.1 is the template's order_parameters).
        run_dir, wall = runner.run("first_contact_sigma%d" % sigma, "paper/ring_in_rigid_sphere.yaml",
                                   dict(settings, sigma=sigma, l_end=round(lstar_thin + 0.1, 3),
                                        **{"observers.1.compute.chirality": "false", "observers.1.compute.phase": "false"}))
        r = 0.0005
        op = read_csv(os.path.join(run_dir, "order_parameters.csv"))
        lstar = crossing(op, "l", "far_distance", 2 * r)
        good = math.isfinite(lstar) and abs(lstar - lstar_ref) <= tolerance * lstar_ref
        ok &= good
        fit.append((1.0 / sigma, lstar))
        rows.append([sigma, "2.127", "%.4f" % lstar_ref, "%.4f" % lstar,
                     "%+.2f%%" % (100 * (lstar / lstar_ref - 1)), "%.1f s" % wall, "yes" if good else "NO"])
    # r -> 0: least squares of l* = a + b x, x = 1 / sigma.
    n = len(fit)
    mx, my = sum(x for x, _ in fit) / n, sum(y for _, y in fit) / n
    b = sum((x - mx) * (y - my) for x, y in fit) / sum((x - mx) ** 2 for x, _ in fit)
    a = my - b * mx
    limit_good = abs(a - 2.127) <= (0.02 if quick else 0.005) * 2.127
    ok &= limit_good
    rows.append(["r->0 (fit)", "2.127", "2.1268", "%.4f" % a, "%+.2f%%" % (100 * (a / 2.127 - 1)), "", "yes" if limit_good else "NO"])
    print_table("first self-contact in a rigid frictionless sphere (paper: l* = 2.127 as r -> 0); tolerance %.1f%% per "
                "sigma against the finite-r reference" % (100 * tolerance),
                ["sigma", "paper r->0", "reference(sigma)", "tendril", "vs reference", "wall", "within"], rows,
                os.path.join(out, "first_contact.csv"))
    return ok
