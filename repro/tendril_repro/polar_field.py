"""The polar field of Supplementary Note 3: its fold cascade, and injection against uniform growth (there and in the rigid sphere)."""
import math
import os

from .common import crossing, grown_to, number, print_table, read_csv
from .folds import bundle_bending, bundle_buckling, buckling_onset, winding_plateaus


def polar_field(runner, size, out):
    """Supplementary Note 3: a ring in an attractive polar field folds with windings n = 2k - 1.

    The paper: a ring growing in a polar field Phi ~ rho^p folds in a cascade of windings
    n = 1, 3, 5, ... (m = 2 each time), where a sheet gives n = 3^k. Ours: ring_in_polar_field.yaml
    (kappa = 3, p = 2, Newmark with 5 % damping), the plateaus of order_parameters' winding_number
    and strands against l; per fold the paper's n, ours, the l at which it appears, and two closed
    forms: the circle buckles out of plane at T R^2 / EI = 4, l = (4 / kappa)^(1/3), and an n-fold
    circle of radius l R_f / n stores U_b R_f / EI = n^2 pi / l (the median of U_b l / (n^2 pi)
    over the middle half of a fold's plateau is 1 within 3 %), and a bundle of n frictionless
    strands buckles at kappa (l / n)^3 / n = 4 (where a run sees it; 15 % for the dynamics' lag).
    """
    quick = size == "quick"
    kappa, p = 3.0, 2.0
    settings = {"l_end": 2.6} if quick else {"l_end": 10.0}
    folds_wanted = 2 if quick else 3
    run_dir, wall = runner.run("polar_field", "paper/ring_in_polar_field.yaml", settings)
    op = read_csv(os.path.join(run_dir, "order_parameters.csv"))
    plateaus = winding_plateaus(op)
    rows, ok = [], True
    l_buckle, l_closed = buckling_onset(op), (4 / kappa) ** (1 / (p + 1))
    # Dynamics passes the bifurcation late (the seed load fades, the mode grows from it): 15 %.
    good = math.isfinite(l_buckle) and l_closed <= l_buckle <= 1.15 * l_closed
    ok &= good
    rows.append(["buckling of the circle", "l = (4/kappa)^(1/3) = %.4f" % l_closed, "%.4f" % l_buckle, "", "", "",
                 "yes" if good else "NO"])
    for k in range(1, folds_wanted + 1):
        paper = 2 * k - 1
        if k <= len(plateaus):
            n, l0, l1, on = plateaus[k - 1]
            # The n-fold circle (n >= 3; the single ring's circle is the buckling row above).
            ratio = bundle_bending(on, n) if n >= 3 else math.nan
            good = n == paper and (n < 3 or abs(ratio - 1) < 0.03)
            paper_text = "n = %d" % paper + (" (a sheet: %d)" % 3 ** (k - 1) if k >= 3 else "")
            rows.append(["fold %d" % (k - 1), paper_text, "n = %d" % n, "%.3f" % l0, "%.3f" % l1,
                         "%.4f" % ratio if n >= 3 else "", "yes" if good else "NO"])
            # A bundle of n frictionless strands (n EI, radius l R_f / n) buckles like the ring,
            # at T R^2 / (n EI) = 4: kappa (l / n)^(p+1) / n = 4. Checked when the run sees it.
            l_b = bundle_buckling(on, n) if n >= 3 else math.nan
            if math.isfinite(l_b):
                l_cb = n * (4 * n / kappa) ** (1 / (p + 1))
                good_b = l_cb <= l_b <= 1.15 * l_cb
                ok &= good_b
                rows.append(["bundle of %d buckles" % n, "l = n (4n/kappa)^(1/3) = %.4f" % l_cb, "%.4f" % l_b, "", "", "",
                             "yes" if good_b else "NO"])
        else:
            good = False
            rows.append(["fold %d" % (k - 1), "n = %d" % paper, "none", "", "", "", "NO"])
        ok &= good
    rows.append(["wall", "", "%.1f s" % wall, "", "", "", ""])
    print_table("a ring growing in a polar field (paper, Supplementary Note 3: windings n = 2k - 1, not 3^k); "
                "kappa = %g, p = %g, %s elements, to l = %g" % (kappa, p, "64", settings["l_end"]),
                ["what", "paper / closed form", "tendril", "from l", "to l", "U_b l/(n^2 pi)", "within"], rows,
                os.path.join(out, "polar_field.csv"))
    return ok


def injection_vs_uniform(runner, size, out):
    """Growth by injection and uniform growth at low friction give the same morphology.

    The paper (experiments grow by injection, the simulations uniformly): at low friction the
    morphology does not depend on how the length enters. Ours: the polar-field ring past its
    first self-contact and first fold, grown uniformly (ring_in_polar_field.yaml, per_length = 1:
    the field's pull per unit length kept, as on the injected ring) and by injection at one node
    (ring_injection_in_polar_field.yaml), mu = 0: the same winding n and strands (the paper's
    n = 3 of the first fold), first self-contact l (far_distance = 2r) and fold l within 5 %,
    the bending energy at the end within 3 % of each other, and the fold's bundle the n-fold
    circle (U_b R_f / EI = n^2 pi / l, median over the plateau's middle half) within 3 %.
    """
    quick = size == "quick"
    # The template's growth rate (faster growth did not take fewer CPU seconds: injection's
    # insertions keep Newmark's steps near 2e-6 s).
    l_end, lam = 2.2, 10
    seeds = [1] if quick else [1, 2]
    r = 0.0005
    rows, ok = [], True
    for seed in seeds:
        measured = {}
        for mode, scene, extra in (("uniform", "paper/ring_in_polar_field.yaml", {"per_length": 1}),
                                   ("injection", "paper/ring_injection_in_polar_field.yaml", {})):
            run_dir, wall = runner.run("%s_seed%d" % (mode, seed), scene, dict(extra, l_end=l_end, seed=seed, **{"lambda": lam}))
            op = read_csv(os.path.join(run_dir, "order_parameters.csv"))
            last = op[-1]
            plateaus = winding_plateaus(op)
            measured[mode] = {"n": plateaus[-1][0] if plateaus else -1,
                              "fold": plateaus[-1][1] if plateaus else math.nan,
                              "circle": bundle_bending(plateaus[-1][3], plateaus[-1][0]) if plateaus else math.nan,
                              "contact": crossing(op, "l", "far_distance", 2 * r),
                              "strands": number(last["strands"]), "winding": abs(number(last["winding_number"])),
                              "D": number(last.get("turning_disorder")),
                              "ub": number(last["bending"]), "l": number(last["l"]), "wall": wall}
        u, i = measured["uniform"], measured["injection"]
        same_n = u["n"] == i["n"] == 3
        rel = lambda a, b: abs(a / b - 1) if math.isfinite(a) and math.isfinite(b) and b else math.inf
        close_l = rel(i["contact"], u["contact"]) < 0.05 and rel(i["fold"], u["fold"]) < 0.05
        ub_close = rel(i["ub"], u["ub"]) < 0.03 and all(abs(m["circle"] - 1) < 0.03 for m in (u, i))
        good = same_n and close_l and ub_close
        ok &= good
        for mode, m in (("uniform", u), ("injection", i)):
            rows.append([seed, mode, "n = 3", "%d" % m["n"], "%d" % m["strands"], "%.4f" % m["contact"], "%.3f" % m["fold"],
                         "%.3f" % m["D"], "%.3f" % m["ub"], "%.4f" % m["circle"],
                         "%.1f s" % m["wall"], ("yes" if good else "NO") if mode == "injection" else ""])
    print_table("growth by injection against uniform growth in the polar field, mu = 0, lambda = %g, to l = %g (paper: "
                "the same morphology); tolerance: same n, contact and fold l 5 %%, U_b 3 %%" % (lam, l_end),
                ["seed", "growth", "paper", "n", "strands", "first contact l", "fold l", "D", "U_b R_f/EI at the end",
                 "U_b l/(n^2 pi)", "wall", "same"], rows, os.path.join(out, "injection_vs_uniform.csv"))
    ok &= injection_vs_uniform_in_sphere(runner, size, out)
    return ok


# Spiral: the classifier's threshold on the turning disorder (docs/order-parameters.md).
SPIRAL_D = 0.2


def injection_vs_uniform_in_sphere(runner, size, out):
    """The same in the rigid frictionless sphere past first self-contact, the spiral phase: the
    ring grown uniformly (ring_in_rigid_sphere_contact.yaml) and fed in at one node held as the
    experiments' pipe holds it (ring_injection_in_rigid_sphere_contact.yaml), mu = 0, at the same
    lambda. The same morphology: both spirals (D below the classifier's 0.2), first self-contact
    within 1 % of each other, U_b at the end within 3 %; beside them the numbers the paper's
    theory gives at this sigma (`tendril reference`: l* of the elastica on the sphere, eq. 2's
    spiral), U_b within 8 % of eq. 2 as in bending_energy's quick size."""
    quick = size == "quick"
    sigma, l_end, lam = 20, 3.0, 10
    settings = {"resolution": 64 if quick else 128, "l_end": l_end, "sigma": sigma, "mu": 0, "lambda": lam}
    seeds = [1] if quick else [1, 2]
    r = 0.0005
    ref = runner.reference("--sigma", str(sigma), "--l", "%g:%g" % (l_end, l_end), "--points", "1")[0]
    l_star_ref, eq2 = number(ref["l_star"]), number(ref["eq2"])
    rel = lambda a, b: abs(a / b - 1) if math.isfinite(a) and math.isfinite(b) and b else math.inf
    rows, ok = [], True
    for seed in seeds:
        measured = {}
        for mode, scene in (("uniform", "paper/ring_in_rigid_sphere_contact.yaml"),
                            ("injection", "paper/ring_injection_in_rigid_sphere_contact.yaml")):
            run_dir, wall = runner.run("sphere_%s_seed%d" % (mode, seed), scene, dict(settings, seed=seed))
            op, complete = grown_to(run_dir, l_end, lam)
            last = op[-1] if op else {}
            measured[mode] = {"contact": crossing(op, "l", "far_distance", 2 * r), "D": number(last.get("turning_disorder")),
                              "ub": number(last.get("bending")), "l": number(last.get("l")),
                              "theta": number(last.get("coil_inclination")), "complete": complete, "wall": wall}
        u, i = measured["uniform"], measured["injection"]
        spirals = all(m["complete"] and m["D"] < SPIRAL_D for m in (u, i))
        good = (spirals and rel(i["contact"], u["contact"]) < 0.01 and rel(i["ub"], u["ub"]) < 0.03
                and all(rel(m["ub"], eq2) < 0.08 for m in (u, i)))
        ok &= good
        for mode, m in (("uniform", u), ("injection", i)):
            rows.append([seed, mode, "spiral" if m["D"] < SPIRAL_D else "not a spiral", "%.4f" % m["D"],
                         "%.4f" % m["contact"], "%.4f" % l_star_ref, "%.3f" % m["ub"], "%.3f" % eq2,
                         "%.3f" % m["theta"], "%.1f s%s" % (m["wall"], "" if m["complete"] else " (DID NOT REACH l_end)"),
                         ("yes" if good else "NO") if mode == "injection" else ""])
    print_table("growth by injection against uniform growth in the rigid frictionless sphere, sigma = %d, %d elements, "
                "lambda = %g, to l = %g (paper: the same morphology, the spiral); tolerance: both D < %g, first contact "
                "1 %%, U_b 3 %% of each other and 8 %% of eq. 2" % (sigma, settings["resolution"], lam, l_end, SPIRAL_D),
                ["seed", "growth", "phase", "D", "first contact l", "elastica l*", "U_b R_f/EI at the end", "eq. 2",
                 "theta", "wall", "same"], rows, os.path.join(out, "injection_vs_uniform_sphere.csv"))
    return ok
