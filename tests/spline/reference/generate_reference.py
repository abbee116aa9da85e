#!/usr/bin/python3
"""Reference values for flypath's B-spline and NURBS code, from SciPy's BSpline.

SciPy is an independent implementation (de Boor's algorithm in C), so agreement with it checks
flypath's span search, basis kernels, derivatives and rational quotient rule.

Regenerate with Debian's python, which has python3-scipy (apt-get install python3-scipy); the
first python3 on PATH may be a pyenv one without SciPy:

    /usr/bin/python3 tests/spline/reference/generate_reference.py

It writes bspline_reference.txt next to itself (or to the path given as its one argument, '-'
for stdout). The output is deterministic (fixed seed, fixed cases, and the SciPy version is
recorded in its first line) and is committed; tests/spline/reference_test.cpp reads it.

Conventions. The seed defines N_{k,1}(t) = 1 for t_k < t <= t_{k+1} (spans closed on the right,
so at a knot the value is the left limit), and flypath takes the right limit at the left end of
the domain. SciPy is left-closed: t_k <= t < t_{k+1}, with the right end of the base interval
closed. Evaluating the mirrored spline Q(s) = P(-s) (knots -t reversed, coefficients reversed)
with SciPy at s = -t turns SciPy's left-closed spans into right-closed ones in t, and its closed
right end into a closed left end: exactly flypath's convention everywhere, including at interior
knots where the curve or a derivative is discontinuous. Derivatives transform as
P^(d)(t) = (-1)^d Q^(d)(-t). Away from knots the script checks that the mirrored and the direct
evaluation agree, so the mirroring itself is tested.

File format (whitespace separated, one record per line, '#' starts a comment line):

    case NAME              starts a case
    kind bspline|nurbs
    order M                order m (degree m-1)
    knots K t_0 ... t_{K-1}
    points N               followed by N lines "p x y z"
    weights N w_0 ... w_{N-1}           (nurbs only)
    samples S              followed by S lines "s t x y z dx dy dz ddx ddy ddz":
                           P(t), P'(t), P''(t)
    basis B                followed by B lines "b k t N_{k,m}(t) N'_{k,m}(t)"
                           (basis functions of the case's knots, t in the domain)
    end

Numbers are written with repr(), which round-trips doubles exactly (17 significant digits at
most).
"""

import pathlib
import sys

import numpy as np
import scipy
from scipy.interpolate import BSpline

SEED = 20240611


def standard_knots(point_count, order):
    """The seed's standard knot vector: m zeros, 1 ... L-m+1, m copies of L-m+2."""
    L = point_count - 1
    m = order
    return [0.0] * m + [float(k - m + 1) for k in range(m, L + 1)] + [float(L - m + 2)] * m


def uniform_knots(point_count, order):
    return [float(k) for k in range(point_count + order)]


def mirrored(knots, coefficients, degree):
    """Q(s) = P(-s): knots negated and reversed, coefficients reversed."""
    t = -np.asarray(knots, dtype=float)[::-1]
    c = np.asarray(coefficients, dtype=float)[::-1]
    return BSpline(t, c, degree, extrapolate=False)


def derivatives(knots, coefficients, degree, x, mirror=True):
    """[f, f', f''] at x in flypath's convention (mirror=True) or SciPy's (mirror=False)."""
    x = np.asarray(x, dtype=float)
    result = []
    for nu in range(3):
        if nu > degree:
            shape = (len(x),) + np.asarray(coefficients).shape[1:]
            result.append(np.zeros(shape))
            continue
        if mirror:
            q = mirrored(knots, coefficients, degree)
            result.append((-1.0) ** nu * q(-x, nu=nu))
        else:
            p = BSpline(np.asarray(knots, float), np.asarray(coefficients, float), degree,
                        extrapolate=False)
            result.append(p(x, nu=nu))
    return result


def curve_derivatives(knots, order, points, weights, x, mirror=True):
    """P, P', P'' of the B-spline (weights None) or NURBS curve at the parameters x."""
    degree = order - 1
    if weights is None:
        return derivatives(knots, points, degree, x, mirror)
    w = np.asarray(weights, float)
    a0, a1, a2 = derivatives(knots, w[:, None] * np.asarray(points, float), degree, x, mirror)
    w0, w1, w2 = derivatives(knots, w, degree, x, mirror)
    w0, w1, w2 = w0[:, None], w1[:, None], w2[:, None]
    # Quotient rule on homogeneous coordinates: A = w C.
    c0 = a0 / w0
    c1 = (a1 - w1 * c0) / w0
    c2 = (a2 - 2.0 * w1 * c1 - w2 * c0) / w0
    return [c0, c1, c2]


def sample_parameters(knots, order, rng, random_count):
    """Domain ends, every distinct knot in the domain, and random points in the domain."""
    L = len(knots) - order - 1
    begin, end = knots[order - 1], knots[L + 1]
    values = {begin, end}
    values.update(t for t in knots if begin <= t <= end)
    values.update(float(t) for t in rng.uniform(begin, end, random_count))
    # A few points very close to knots, on both sides.
    for t in sorted(set(knots)):
        if begin < t < end:
            values.add(float(np.nextafter(t, end)))
            values.add(t - 1e-9 * (end - begin))
    return sorted(values)


def check_mirroring(knots, order, points, weights, rng):
    """Away from knots, the mirrored and the direct SciPy evaluation must agree."""
    L = len(knots) - order - 1
    begin, end = knots[order - 1], knots[L + 1]
    x = rng.uniform(begin, end, 50)
    x = x[np.min(np.abs(x[:, None] - np.asarray(knots)[None, :]), axis=1) > 1e-6]
    direct = curve_derivatives(knots, order, points, weights, x, mirror=False)
    mirror = curve_derivatives(knots, order, points, weights, x, mirror=True)
    for d, (a, b) in enumerate(zip(direct, mirror)):
        scale = max(1.0, float(np.max(np.abs(a))))
        if not np.all(np.abs(a - b) <= 1e-12 * scale):
            sys.exit(f"mirrored and direct evaluation disagree (derivative {d})")


def check_basis_elements(knots, order, rng):
    """basis_element over each support agrees with the unit-coefficient spline off the knots."""
    L = len(knots) - order - 1
    begin, end = knots[order - 1], knots[L + 1]
    for k in range(L + 1):
        element = BSpline.basis_element(np.asarray(knots[k:k + order + 1], float),
                                        extrapolate=False)
        lo, hi = max(knots[k], begin), min(knots[k + order], end)
        if not lo < hi:
            continue
        x = rng.uniform(lo, hi, 20)
        x = x[np.min(np.abs(x[:, None] - np.asarray(knots)[None, :]), axis=1) > 1e-6]
        unit = np.zeros(L + 1)
        unit[k] = 1.0
        spline = BSpline(np.asarray(knots, float), unit, order - 1, extrapolate=False)
        if not np.allclose(element(x), spline(x), rtol=0, atol=1e-13):
            sys.exit(f"basis_element and design spline disagree for k={k}")


def emit_case(out, name, order, knots, points, weights, rng, random_count=40):
    knots = [float(t) for t in knots]
    points = np.asarray(points, float)
    if len(knots) != len(points) + order:
        sys.exit(f"{name}: {len(knots)} knots for {len(points)} points of order {order}")
    check_mirroring(knots, order, points, weights, rng)
    check_basis_elements(knots, order, rng)
    x = sample_parameters(knots, order, rng, random_count)
    p0, p1, p2 = curve_derivatives(knots, order, points, weights, x)

    out.append(f"case {name}")
    out.append(f"kind {'bspline' if weights is None else 'nurbs'}")
    out.append(f"order {order}")
    out.append(f"knots {len(knots)} " + " ".join(repr(t) for t in knots))
    out.append(f"points {len(points)}")
    for p in points:
        out.append("p " + " ".join(repr(float(c)) for c in p))
    if weights is not None:
        out.append(f"weights {len(weights)} " + " ".join(repr(float(w)) for w in weights))
    out.append(f"samples {len(x)}")
    for j, t in enumerate(x):
        values = list(p0[j]) + list(p1[j]) + list(p2[j])
        out.append("s " + repr(float(t)) + " " + " ".join(repr(float(v)) for v in values))

    # Basis functions N_{k,m} of this knot vector: the spline with unit coefficient k.
    L = len(points) - 1
    rows = []
    for k in range(L + 1):
        unit = np.zeros(L + 1)
        unit[k] = 1.0
        n0, n1, _ = derivatives(knots, unit, order - 1, x)
        for j, t in enumerate(x):
            # Every k at the ends and knots, a subset elsewhere to keep the file small.
            if j % 3 == 0 or t in knots:
                rows.append(f"b {k} {float(t)!r} {float(n0[j])!r} {float(n1[j])!r}")
    out.append(f"basis {len(rows)}")
    out.extend(rows)
    out.append("end")


def main():
    rng = np.random.default_rng(SEED)

    def random_points(count):
        return rng.uniform(-10.0, 10.0, (count, 3))

    def random_weights(count):
        return [float(w) for w in rng.uniform(0.25, 4.0, count)]

    out = [
        "# flypath B-spline and NURBS reference values, computed with SciPy "
        f"{scipy.__version__} (NumPy {np.__version__}) by generate_reference.py.",
        "# Do not edit by hand; see the script for the format and how to regenerate.",
    ]
    # Orders 1 ... 6 on uniform and standard (clamped) knot vectors.
    emit_case(out, "order1_uniform", 1, uniform_knots(6, 1), random_points(6), None, rng)
    emit_case(out, "order2_standard", 2, standard_knots(6, 2), random_points(6), None, rng)
    emit_case(out, "order3_uniform", 3, uniform_knots(7, 3), random_points(7), None, rng)
    emit_case(out, "order3_standard", 3, standard_knots(5, 3), random_points(5), None, rng)
    emit_case(out, "order4_standard_seed", 4, standard_knots(8, 4), random_points(8), None, rng)
    emit_case(out, "order4_uniform", 4, uniform_knots(9, 4), random_points(9), None, rng)
    emit_case(out, "order5_standard", 5, standard_knots(9, 5), random_points(9), None, rng)
    emit_case(out, "order6_uniform", 6, uniform_knots(10, 6), random_points(10), None, rng)
    emit_case(out, "order6_bezier", 6, standard_knots(6, 6), random_points(6), None, rng)

    # Explicit non-uniform knot vectors with interior multiplicities.
    emit_case(out, "order4_multiplicities_2_3", 4,
              [0, 0, 0, 0, 0.5, 1.25, 1.25, 2, 3, 3, 3, 3.7, 5, 5, 5, 5],
              random_points(12), None, rng)
    # Multiplicity m = 3 at 1.5: the curve jumps there; the knot takes the left limit.
    emit_case(out, "order3_discontinuous", 3,
              [-1, -1, -1, 0.25, 1.5, 1.5, 1.5, 2.0, 4, 4, 4],
              random_points(8), None, rng)
    emit_case(out, "order5_unclamped_nonuniform", 5,
              [-2.0, -1.5, -1.25, -0.5, 0.0, 0.1, 0.1, 0.75, 1.0, 1.8, 2.2, 2.2, 2.2, 3.0, 3.5,
               4.75],
              random_points(11), None, rng)
    emit_case(out, "order6_clamped_nonuniform", 6,
              [0, 0, 0, 0, 0, 0, 0.3, 0.3, 1.1, 2.0, 2.0, 2.0, 2.0, 2.9, 3.3, 3.3, 3.3, 3.3, 3.3,
               3.3],
              random_points(14), None, rng)
    emit_case(out, "order2_repeated", 2, [0, 0, 1, 1, 2, 3, 3, 4.5, 4.5], random_points(7), None,
              rng)

    # NURBS: SciPy's BSpline(t, w P) / BSpline(t, w) with quotient-rule derivatives.
    emit_case(out, "nurbs_order3_standard", 3, standard_knots(7, 3), random_points(7),
              random_weights(7), rng)
    emit_case(out, "nurbs_order4_multiplicity_2", 4,
              [0, 0, 0, 0, 0.7, 1.4, 1.4, 2.5, 3.1, 4, 4, 4, 4], random_points(9),
              random_weights(9), rng)
    emit_case(out, "nurbs_order5_uniform", 5, uniform_knots(8, 5), random_points(8),
              random_weights(8), rng)
    emit_case(out, "nurbs_order3_discontinuous", 3,
              [0, 0, 0, 1, 1, 1, 2.5, 3, 3, 3], random_points(7), random_weights(7), rng)
    emit_case(out, "nurbs_order6_clamped", 6, standard_knots(10, 6), random_points(10),
              random_weights(10), rng)
    text = "\n".join(out) + "\n"
    target = sys.argv[1] if len(sys.argv) > 1 else str(
        pathlib.Path(__file__).resolve().parent / "bspline_reference.txt")
    if target == "-":
        sys.stdout.write(text)
    else:
        pathlib.Path(target).write_text(text)


if __name__ == "__main__":
    main()
