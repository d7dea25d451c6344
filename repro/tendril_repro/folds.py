"""The folds of a run (plateaus of the winding number) and the closed forms of a bundle."""
import math

from .common import number


def winding_plateaus(rows, min_span=0.1):
    """The folds of a run: maximal stretches of observations on which the centreline winds an
    integer n times about its least-spread axis and a half-plane from that axis cuts n strands
    (order_parameters' winding_number and strands), lasting at least min_span * l. Returns
    [(n, l_first, l_last, rows)] in order, stretches of the same n separated by a short
    transient merged."""
    runs = []
    for r in rows:
        w, strands, l = number(r.get("winding_number")), number(r.get("strands")), number(r.get("l"))
        n = round(abs(w)) if math.isfinite(w) else -1
        clean = n >= 1 and abs(abs(w) - n) < 0.02 and strands == n
        if clean and runs and runs[-1][0] == n and runs[-1][4]:
            runs[-1][2] = l
            runs[-1][3].append(r)
        else:
            runs.append([n if clean else -1, l, l, [r], clean])
    plateaus = []
    for n, l0, l1, rs, clean in runs:
        if not clean or l1 - l0 < min_span * l0:
            continue
        if plateaus and plateaus[-1][0] == n:
            plateaus[-1][2] = l1
            plateaus[-1][3] += rs
        else:
            plateaus.append([n, l0, l1, rs])
    return [tuple(p) for p in plateaus]


def bundle_bending(rows, n):
    """U_b l / (n^2 pi) over the middle half (in l) of a plateau: 1 for a bundle of n strands on
    one circle of radius l R_f / n (U_b R_f / EI = n^2 pi / l), the median of the observations
    (the fold's ends are transients: the fold settling, the bundle buckling again)."""
    l0, l1 = number(rows[0]["l"]), number(rows[-1]["l"])
    mid = [number(r["bending"]) * number(r["l"]) / (n * n * math.pi) for r in rows
           if l0 + 0.25 * (l1 - l0) <= number(r["l"]) <= l1 - 0.25 * (l1 - l0)]
    mid = sorted(v for v in mid if math.isfinite(v))
    return mid[len(mid) // 2] if mid else math.nan


def bundle_buckling(rows, n, tolerance=0.05):
    """The first l, past the first quarter of a plateau, at which the bundle's bending leaves the
    n-fold circle's n^2 pi / l by more than `tolerance`: where the bundle buckles (nan: not in
    the plateau)."""
    l0, l1 = number(rows[0]["l"]), number(rows[-1]["l"])
    for r in rows:
        l, ub = number(r["l"]), number(r["bending"])
        if l >= l0 + 0.25 * (l1 - l0) and ub * l / (n * n * math.pi) > 1 + tolerance:
            return l
    return math.nan


def buckling_onset(rows, tolerance=0.05):
    """The first l at which the ring's bending energy leaves the circle's pi / l (in E I / R_f)
    by more than `tolerance`: where the growing circle buckles."""
    for r in rows:
        l, ub = number(r.get("l")), number(r.get("bending"))
        if math.isfinite(l) and math.isfinite(ub) and ub > (1 + tolerance) * math.pi / l:
            return l
    return math.nan
