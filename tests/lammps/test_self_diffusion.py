"""Short-time self-diffusion of hard spheres with FCM-LUB Brownian motion (issue 14, validation 4), through
examples/brownian_self_diffusion/run_self_diffusion.py as a user runs it: Monte Carlo hard-sphere
configurations, vector 19 of fix fcm's Brownian steps (D_s^N / D_0 of the periodic box), corrected for the
box size with the configurations' own high-frequency viscosity, against published values.

Tolerances: 4 standard errors over the configurations. The error of one configuration's estimate is
measured from the runs behind examples/brownian_self_diffusion/README.md (16 configurations x 16 steps
of N = 200: SE 0.0037 at phi = 0.05, 0.0012 at phi = 0.45); with 8 x 16 the SE is about 1.4 times that.
The reference at phi = 0.05 is exact to O(phi^2); at phi = 0.45 it is a fit to other methods' simulations,
and the allowance for the method's own error (FCM-LUB against multipole hydrodynamics) is 3 %, the
largest deviation from that fit seen over phi = 0.05-0.45 in the example (2.8 % at phi = 0.2)."""

import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lmptest import LMP  # noqa: E402

SOURCE = os.environ.get("FCM_SOURCE_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DRIVER = os.path.join(SOURCE, "examples", "brownian_self_diffusion", "run_self_diffusion.py")


def run_driver(phi, nconf, steps):
    """The summary row of one volume fraction: dict of phi, N, K, D^N, its SE, mu', corr, D, its SE."""
    if not LMP:
        raise unittest.SkipTest("FCM_LMP is not set: run through ctest --test-dir build")
    work = tempfile.mkdtemp(prefix="fcmds-")
    proc = subprocess.run([sys.executable, DRIVER, "--phi", str(phi), "--n", "200", "--nconf", str(nconf),
                           "--steps", str(steps), "--lmp", LMP, "--out", work],
                          capture_output=True, text=True, timeout=280)
    if proc.returncode != 0:
        raise AssertionError(f"run_self_diffusion.py failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}")
    print(proc.stdout)
    with open(os.path.join(work, "summary.txt")) as fh:
        row = [line.split() for line in fh if not line.startswith("#")][0]
    keys = ("phi", "N", "K", "DN", "DN_err", "mu", "mu_err", "corr", "D", "D_err")
    return dict(zip(keys, map(float, row[:10])))


class SelfDiffusion(unittest.TestCase):
    def test_dilute_limit_is_batchelors(self):
        # phi = 0.05: 1 - 1.8315 phi + 0.88 phi^2 = 0.9106 (Batchelor 1976; Cichocki et al. 1999; the O(phi^3)
        # term is about 2e-4 by the fit below). The box itself hinders: D_s^N / D_0 = 0.81, 0.10 below, as
        # Hasimoto's -2.837 a / L (a / L = 1 / 25.6) in a medium of viscosity mu' predicts.
        r = run_driver(0.05, 8, 16)
        want = 1.0 - 1.8315 * 0.05 + 0.88 * 0.05**2
        self.assertLess(abs(r["D"] - want), 4 * r["D_err"], f"D_s/D_0 {r['D']} +- {r['D_err']} against {want:.4f}")
        self.assertGreater(r["D_err"], 0.0)
        self.assertLess(r["DN"], want - 0.08)   # the uncorrected value is far off: the correction matters
        # mu'/mu = 1 + 5/2 phi + 5.0 phi^2 (hard spheres' high-frequency viscosity at equilibrium, Batchelor 1977)
        self.assertLess(abs(r["mu"] - (1 + 2.5 * 0.05 + 5.0 * 0.05**2)), 0.003, f"mu'/mu {r['mu']}")

    def test_dense_against_simulations(self):
        # phi = 0.45: the fit 1 - 1.8315 phi (1 + 0.1195 phi - 0.70 phi^2) = 0.2483 (Banchio & Naegele 2008)
        r = run_driver(0.45, 8, 16)
        want = 1.0 - 1.8315 * 0.45 * (1 + 0.1195 * 0.45 - 0.70 * 0.45**2)
        tol = 4 * r["D_err"] + 0.03 * want
        self.assertLess(abs(r["D"] - want), tol, f"D_s/D_0 {r['D']} +- {r['D_err']} against {want:.4f}")


if __name__ == "__main__":
    unittest.main()
