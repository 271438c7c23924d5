"""fix fcm's total particle stress (vector 11-16) and its neighbor-skin check.

The total is Batchelor's (1/V) sum_n (S_n - x_n F_n^P): eq. 78's stresslets (vector 3-8) minus
(1/V) sum_pairs r_ij F_ij of the interparticle forces. Checked against
* a hand computation for two spheres in contact: F = eq. 76 along the line of centres, so the total minus the
  stresslet part is -(F |r| / V) d d, with the lubrication (solved with the far field, eq. 43) in neither;
* LAMMPS's compute pressure NULL pair, sigma = sigma^S - P_pair, on every step of a sheared suspension with
  fcm/lub and yukawa/colloid under hybrid/overlay, including steps no output asks LAMMPS's virial for;
* 1 rank against 2.
The skin check: the warning for a too small skin names the skin to use (k dt (2 v_max + c_1 + c_2), the
formula of neighbor_skin.h evaluated here), and with that skin the run has no dangerous builds."""

import math
import os
import re
import subprocess
import sys
import tempfile
import unittest

from lmptest import run_lmp

SOURCE = os.environ.get("FCM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
FREF, TAU = 0.1885, 100.0
STRESSLET = [f"f_hydro[{3 + q}]" for q in range(6)]
TOTAL = [f"f_hydro[{11 + q}]" for q in range(6)]
PAIR = [f"c_pp[{1 + q}]" for q in range(6)]
VOIGT = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]


def eq76(eps):
    return FREF * TAU * math.exp(-TAU * eps) / (1.0 - math.exp(-TAU * eps))


def two_spheres(eps, d, box):
    r = 2.0 + eps
    x1 = [0.5 * box - 0.5 * r * c for c in d]
    x2 = [0.5 * box + 0.5 * r * c for c in d]
    return f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
region box block 0 {box} 0 {box} 0 {box}
create_box 1 box
create_atoms 1 single {x1[0]!r} {x1[1]!r} {x1[2]!r}
create_atoms 1 single {x2[0]!r} {x2[1]!r} {x2[2]!r}
set atom * diameter 2.0
pair_style fcm/lub 2.8 contact exp {FREF} {TAU}
pair_coeff * *
fix hydro all fcm mu 1.0 grid 24 24 24 tol 1e-10
thermo_style custom step {' '.join(STRESSLET + TOTAL)} f_hydro[10]
thermo_modify norm no format float %.17g
run 0
"""


def make_data(workdir, n, a, box):
    path = os.path.join(workdir, "suspension.data")
    subprocess.run([sys.executable, os.path.join(SOURCE, "tools", "make_suspension.py"), str(n), repr(a),
                    repr(box), path, "--triclinic", "--gap", "0.05", "--seed", "3"], check=True,
                   capture_output=True)
    return path


def sheared(data, thermo, extra="", skin=0.5, dt=0.005, steps=20):
    return f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
comm_modify cutoff 4.0
read_data {data}
pair_style hybrid/overlay fcm/lub 2.8 contact exp {FREF} {TAU} yukawa/colloid 3.0 3.0
pair_coeff * * fcm/lub
pair_coeff * * yukawa/colloid 2.0
neighbor {skin} bin
neigh_modify every 1 delay 0 check yes
fix shear all deform 1 xy erate 1.0 remap v flip yes
fix hydro all fcm mu 1.0 grid 20 20 20 tol 1e-10
timestep {dt}
{extra}
thermo_modify norm no format float %.17g
thermo {thermo}
run {steps}
"""


class TwoSpheresInContact(unittest.TestCase):
    def test_contact_part_is_r_f_over_v(self):
        box, eps = 12.0, 0.02
        d = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0]
        f, r, volume = eq76(eps), 2.0 + eps, box**3
        # sphere 1 at x2 - r d is pushed along -d: r_12 = x1 - x2 = -r d, F_12 = -f d, r_12 F_12 = f r d d
        expect = [-f * r * d[i] * d[j] / volume for i, j in VOIGT]
        print(f"eq. 76 force {f:.10g}, -(f r / V) d_x d_y = {expect[3]:.10g}")
        found = {}
        for nprocs in (1, 2):
            row = run_lmp(two_spheres(eps, d, box), nprocs=nprocs).thermo()[-1]
            self.assertEqual(row["f_hydro[10]"], 1.0, "the pair is a lubrication pair")
            found[nprocs] = [row[t] for t in TOTAL]
            for q in range(6):
                contact = row[TOTAL[q]] - row[STRESSLET[q]]
                self.assertAlmostEqual(contact, expect[q], delta=1e-12 * abs(expect[0]),
                                       msg=f"{nprocs} ranks, component {q}")
            # the stresslets of a pair pushed apart are not zero (the lubrication's share, eq. 68)
            self.assertGreater(abs(row[STRESSLET[0]]), 1e-3 * abs(expect[0]))
        for q in range(6):
            self.assertAlmostEqual(found[1][q], found[2][q], delta=1e-9 * abs(expect[0]))


class ShearedSuspension(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="fcmtest-stress-")
        cls.data = make_data(cls.work, 20, 1.0, 10.0)

    def test_total_is_stresslet_minus_pair_pressure_every_step(self):
        # every step in the thermo output, beside compute pressure NULL pair
        every = sheared(self.data, 1, "compute pp all pressure NULL pair\n"
                        f"thermo_style custom step {' '.join(STRESSLET + TOTAL + PAIR)}")
        rows = [r for t in run_lmp(every, workdir=tempfile.mkdtemp(dir=self.work)).thermo_tables() for r in t]
        self.assertEqual(len(rows), 21)
        scale = max(abs(r[STRESSLET[3]]) for r in rows)
        for r in rows:
            for q in range(6):
                self.assertAlmostEqual(r[TOTAL[q]], r[STRESSLET[q]] - r[PAIR[q]], delta=1e-12 * scale,
                                       msg=f"step {r['Step']:.0f}, component {q}")
        # the interparticle part is not negligible here (yukawa/colloid between every near pair)
        self.assertGreater(max(abs(r[PAIR[3]]) for r in rows), 1e-3 * scale)

        # thermo every 10 steps and no compute of the virial: fix ave/time reads the fix's total on every
        # step (a stale or missing virial would differ or be NaN); means of steps 1-10 and 11-20
        sparse = sheared(self.data, 10, f"fix mean all ave/time 1 10 10 {' '.join(TOTAL)}\n"
                         f"thermo_style custom step {' '.join('f_mean[%d]' % (q + 1) for q in range(6))}")
        table = run_lmp(sparse, workdir=tempfile.mkdtemp(dir=self.work)).thermo()
        for window in (1, 2):
            row = next(r for r in table if r["Step"] == 10 * window)
            for q in range(6):
                expect = sum(r[STRESSLET[q]] - r[PAIR[q]] for r in rows[10 * window - 9:10 * window + 1]) / 10
                self.assertAlmostEqual(row[f"f_mean[{q + 1}]"], expect, delta=1e-12 * scale,
                                       msg=f"steps {10 * window - 9}-{10 * window}, component {q}")

    def test_one_and_two_ranks(self):
        script = sheared(self.data, 5, f"thermo_style custom step {' '.join(TOTAL)}")
        tables = [run_lmp(script, nprocs=n, workdir=tempfile.mkdtemp(dir=self.work)).thermo() for n in (1, 2)]
        scale = max(abs(r[TOTAL[3]]) for r in tables[0])
        for one, two in zip(*tables):
            for t in TOTAL:
                self.assertAlmostEqual(one[t], two[t], delta=1e-8 * scale, msg=f"step {one['Step']:.0f} {t}")


class NeighborSkin(unittest.TestCase):
    def test_warning_and_suggested_skin(self):
        # a box of 20 sheared at gammadot = 1 with dt = 0.004: the top corners move 0.08 a step, the atoms up
        # to about 0.08: skin 0.3 is used up within a step (LAMMPS counts every rebuild as dangerous)
        work = tempfile.mkdtemp(prefix="fcmtest-skin-")
        data = make_data(work, 50, 1.0, 20.0)
        small = run_lmp(sheared(data, 20, skin=0.3, dt=0.004), workdir=tempfile.mkdtemp(dir=work))
        warning = re.search(r"^WARNING: Fix fcm: neighbor skin 0.3 lasts (\d+) step.* atoms move up to (\S+) and "
                            r"the box corners (\S+) and (\S+) per time unit.* use neighbor (\S+) or more "
                            r"\(k = (\d+)\)", small.log, re.M)
        self.assertIsNotNone(warning, small.log[-2000:])
        lasts, v_max, c1, c2, suggested, k = warning.groups()
        self.assertEqual(int(k), 2)    # twice max(every 1, delay 0)
        self.assertAlmostEqual(float(c1), 20.0, delta=1e-9)    # Hdot_xy = gammadot Ly
        self.assertAlmostEqual(float(c2), 20.0, delta=1e-9)
        self.assertLessEqual(float(v_max), 20.0 * 1.05)    # about the affine gammadot Ly at the top
        needed = 2 * 0.004 * (2 * float(v_max) + 40.0)
        self.assertGreaterEqual(float(suggested), needed * (1 - 1e-2))    # printed to 2 digits, rounded up
        self.assertLess(float(suggested), needed + 0.01)
        self.assertEqual(int(lasts), int(0.3 / (needed / 2)))
        dangerous = int(re.search(r"^Dangerous builds = (\d+)", small.log, re.M).group(1))
        print(f"skin 0.3: {dangerous} dangerous builds in 20 steps; suggested {suggested}")
        self.assertEqual(dangerous, 20)

        fine = run_lmp(sheared(data, 20, skin=float(suggested), dt=0.004), workdir=tempfile.mkdtemp(dir=work))
        self.assertNotIn("neighbor skin", fine.log)
        self.assertEqual(int(re.search(r"^Dangerous builds = (\d+)", fine.log, re.M).group(1)), 0)
        builds = int(re.search(r"^Neighbor list builds = (\d+)", fine.log, re.M).group(1))
        print(f"skin {suggested}: {builds} builds, 0 dangerous")
        self.assertLessEqual(builds, 10)    # the skin lasts at least 2 steps


if __name__ == "__main__":
    unittest.main()
