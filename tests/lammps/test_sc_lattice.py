"""examples/sc_lattice (the seed's section 5.1, eq. 71-72): effective viscosity functions alpha (strain along
the lattice axes) and beta (simple shear) of a simple cubic lattice of force- and torque-free spheres, against
the Einstein limit, the O(phi^2) point-stresslet lattice sum and the leading squeeze term near contact, all
evaluated here."""

import math
import os
import re
import shutil
import tempfile
import unittest

from lmptest import run_lmp

SOURCE = os.environ.get("FCM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
PATTERN = (r"^FCM_RESULT phi (\S+) cells (\S+) L \S+ grid \S+ gap (\S+) pairs (\S+) alpha_MD (\S+) "
           r"alpha_LUB (\S+) beta_MD (\S+) beta_LUB (\S+)")


def sc_lattice(nprocs=1, **overrides):
    """Run examples/sc_lattice/in.sc_lattice in a fresh folder with index variables set in front; the
    result lines as dicts keyed by phi."""
    work = tempfile.mkdtemp(prefix="fcmex-sc_lattice-")
    with open(os.path.join(SOURCE, "examples", "sc_lattice", "in.sc_lattice")) as fh:
        script = "".join(f"variable {k} index {v}\n" for k, v in overrides.items()) + fh.read()
    run = run_lmp(script, nprocs=nprocs, workdir=work)
    shutil.rmtree(work, ignore_errors=True)
    keys = ("cells", "gap", "pairs", "a_md", "a_lub", "b_md", "b_lub")
    return {float(m[0]): dict(zip(keys, [m[1]] + [float(v) for v in m[2:]]))
            for m in re.findall(PATTERN, run.log, re.M)}


def lattice_sum_coefficients(sigmas=(0.12, 0.09)):
    """c_a, c_b in alpha = 5/2 phi (1 + c_a phi), beta = 5/2 phi (1 + c_b phi) + O(phi^(8/3)).

    Each sphere's stresslet S = (20/3) pi mu a^3 (E_inf + E'), E' the strain at its centre from the point
    stresslets of all the others (periodic, k = 0 removed: the mean strain is E_inf). With E' = T S / (mu V),
    c = 5 T. In Fourier space (L = 1, mu = 1) the strain of a stresslet lattice projected on S is
    sum_{k != 0} -(|S k^|^2 - (k^ S k^)^2); each term is smoothed by exp(-sigma^2 k^2 / 2) and the
    smoothed stresslet's own strain at its centre, -(S/5) (2 pi sigma^2)^(-3/2), is taken away. The
    smoothing changes the images' strain by exactly (sigma^2/2) lap (the kernel is biharmonic away from
    the source), so two sigmas extrapolate linearly in sigma^2. Modes: diag(1,-1,0) and xy + yx."""
    out = []
    for sig in sigmas:
        M = int(math.ceil(7.0 / (2.0 * math.pi * sig)))
        sa = sb = 0.0
        for i in range(-M, M + 1):
            for j in range(-M, M + 1):
                for k in range(-M, M + 1):
                    m2 = i * i + j * j + k * k
                    if m2:
                        w = math.exp(-2.0 * math.pi**2 * sig**2 * m2)
                        x2, y2 = i * i / m2, j * j / m2
                        sa += w * ((x2 + y2) - (x2 - y2) ** 2)
                        sb += w * ((x2 + y2) - 4.0 * x2 * y2)
        own = 2.0 / 5.0 * (2.0 * math.pi * sig**2) ** -1.5
        out.append((sig, (own - sa) / 2.0, (own - sb) / 2.0))    # |S|^2 = 2 for both modes
    (s1, a1, b1), (s2, a2, b2) = out
    r = s2**2 / (s1**2 - s2**2)
    return 5.0 * (a2 + (a2 - a1) * r), 5.0 * (b2 + (b2 - b1) * r)


def squeeze_alpha(phi):
    """Leading near-contact alpha: neighbours along x and y separate/approach at E L, squeeze force
    (3 pi / 2) mu a^2 U / h per pair; dissipation 4 mu alpha E^2 per volume. L = (2 + delta) a."""
    delta = (4.0 * math.pi / (3.0 * phi)) ** (1.0 / 3.0) - 2.0
    return 3.0 * math.pi / (4.0 * delta * (2.0 + delta))


class ScLattice(unittest.TestCase):
    def test_lattice_sum_isotropic_mean(self):
        # the reference itself: the mean over the five strain modes, (2 c_a + 3 c_b)/5, is 5 x (-1/5) x
        # (-1) = 1 by Poisson summation (the sum over all k != 0 of the isotropic part is g(0) - 1/V)
        ca, cb = lattice_sum_coefficients()
        self.assertAlmostEqual((2.0 * ca + 3.0 * cb) / 5.0, 1.0, delta=1e-8)
        self.assertGreater(ca, cb)

    def test_dilute_limit(self):
        # one cell per box (the same lattice; box 12.8 a and 7.5 a, wider than the envelope stencil)
        ca, cb = lattice_sum_coefficients()
        found = sc_lattice(phi="0.002 0.01", cells=1)
        self.assertEqual(sorted(found), [0.002, 0.01])
        for phi, r in found.items():
            self.assertEqual(r["pairs"], 0.0)
            for key, c in (("a", ca), ("b", cb)):
                md, lub = r[key + "_md"], r[key + "_lub"]
                print(f"phi {phi}: {key} FCM-MD {md:.8f}, 5/2 phi {2.5 * phi:.8f}, "
                      f"5/2 phi (1 + {c:.4f} phi) {2.5 * phi * (1 + c * phi):.8f}")
                # Einstein: the next term is O(phi) relative (|c| < 4 from the lattice sum): bound 5 phi
                self.assertLess(abs(md / (2.5 * phi) - 1.0), 5.0 * phi, msg=f"{key} phi {phi}")
                # with the O(phi^2) lattice sum the remainder is O(phi^(5/3)) relative (the a^2 lap terms of
                # the stresslet field and of the Faxen law, coefficient of order one: FCM-MD shows -1.6 for
                # alpha and +2.5 for beta between phi = 0.0005 and 0.01): bound 5 phi^(5/3)
                self.assertLess(abs(md / (2.5 * phi * (1 + c * phi)) - 1.0), 5.0 * phi ** (5.0 / 3.0),
                                msg=f"{key} phi {phi}")
                self.assertEqual(lub, md)    # no pair within 2.8 a: FCM-LUB is the same solve

    def test_lubrication_and_ordering(self):
        # the shipped set-up (3^3 cells) on two ranks: phi = 0.1 (spacing 3.47 a: no pair within the
        # cutoff), 0.3 (spacing 2.41 a: the 3 x 27 nearest-neighbour pairs), 0.523 (gap 7.6e-4 a)
        found = sc_lattice(nprocs=2, phi="0.1 0.3 0.523")
        self.assertEqual(sorted(found), [0.1, 0.3, 0.523])
        ca, cb = lattice_sum_coefficients()
        low, mid, dense = found[0.1], found[0.3], found[0.523]
        self.assertEqual(low["pairs"], 0.0)
        self.assertAlmostEqual(low["a_lub"] / low["a_md"], 1.0, delta=1e-12)
        self.assertAlmostEqual(low["b_lub"] / low["b_md"], 1.0, delta=1e-12)
        # phi = 0.1 against the O(phi^2) lattice sum, with the dilute test's bound on the O(phi^(5/3))
        # remainder, 5 phi^(5/3) = 10.8 % (measured 4.0 % for alpha, 5.7 % for beta)
        for key, c in (("a", ca), ("b", cb)):
            ref = 2.5 * 0.1 * (1.0 + c * 0.1)
            self.assertLess(abs(low[key + "_md"] / ref - 1.0), 5.0 * 0.1 ** (5.0 / 3.0), msg=key)
        # alpha > beta: the lattice sum gives c_a > c_b (a strain along the axes pushes neighbours together)
        for r in (low, mid, dense):
            self.assertGreater(r["a_md"], r["b_md"])
            self.assertGreater(r["a_lub"], r["b_lub"])
        self.assertEqual(mid["cells"], "3^3")
        self.assertEqual(mid["pairs"], 81.0)
        self.assertGreater(mid["a_lub"], mid["a_md"])
        self.assertGreater(mid["b_lub"], mid["b_md"])
        # near contact alpha is the squeeze of the neighbours along x and y; the next term is O(ln 1/delta)
        # (ln 1/delta = 7.2, 0.5 % of the leading term per unit coefficient): bound 2 %
        sq = squeeze_alpha(0.523)
        print(f"phi 0.523 (gap {dense['gap']:.3g}): alpha FCM-LUB {dense['a_lub']:.2f}, squeeze {sq:.2f}, "
              f"FCM-MD {dense['a_md']:.3f}")
        self.assertAlmostEqual(dense["a_lub"] / sq, 1.0, delta=0.02)
        self.assertLess(dense["a_md"], 0.01 * sq)    # the far field alone misses the lubrication singularity


if __name__ == "__main__":
    unittest.main()
