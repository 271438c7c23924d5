"""pair_style fcm/lub's smallest-gap monitor (compute pair fcm/lub, index 3) against the gap evaluated here.

eps_min = min over the pairs within the pair cutoff of (r - a_i - a_j)/a_mean, reduced over all ranks, and
the cutoff gap (cutoff - 2) when no pair is within the cutoff. Checked for two spheres at known gaps, with
a third farther pair, equal and unequal radii, an overlap, a pair across the periodic boundary and across
the ranks' sub-domains, newton on and off, 1 and 2 ranks; the indices 1 and 2 (overlaps, regularised pairs)
keep their meaning. In a sheared box, what runs at output (compute pair/local) sees the positions of the
end of the step for the ghost copies too, against the minimum-image gaps of the dumped positions."""

import itertools
import math
import unittest

from lmptest import read_dump, run_lmp

BOX = 12.0
CUTOFF = 2.8


def script(atoms, newton="on", style="contact exp 0.7 100 lubrication no"):
    """atoms: list of (x, y, z, radius)."""
    text = f"""units lj
atom_style sphere
boundary p p p
newton {newton}
atom_modify map array
region box block 0 {BOX} 0 {BOX} 0 {BOX}
create_box 1 box
"""
    for k, (x, y, z, a) in enumerate(atoms, 1):
        text += f"create_atoms 1 single {x!r} {y!r} {z!r}\nset atom {k} diameter {2 * a!r}\n"
    text += f"""pair_style fcm/lub {CUTOFF} {style}
pair_coeff * *
compute cp all pair fcm/lub
variable gap equal c_cp[3]
dump d all custom 1 pos.dump id x y z radius
dump_modify d format float %.17g sort id
thermo_style custom step c_cp[1] c_cp[2] c_cp[3] v_gap
thermo_modify norm no format float %.17g
run 0
"""
    return text


def gaps(atoms):
    """Reduced gaps of every pair (minimum image in the cubic box) from the positions LAMMPS holds."""
    out = []
    for i in range(len(atoms)):
        for j in range(i + 1, len(atoms)):
            d = [atoms[i][k] - atoms[j][k] for k in "xyz"]
            d = [c - BOX * round(c / BOX) for c in d]
            a_mean = 0.5 * (atoms[i]["radius"] + atoms[j]["radius"])
            out.append(math.sqrt(sum(c * c for c in d)) / a_mean - 2.0)
    return out


class MinimumGap(unittest.TestCase):
    def check(self, atoms, expect_overlaps=0, **kw):
        results = []
        for nprocs in (1, 2):
            for newton in ("on", "off"):
                run = run_lmp(script(atoms, newton, **kw), nprocs=nprocs)
                row = run.thermo()[-1]
                held = read_dump(run.path("pos.dump"))
                within = [e for e in gaps(held) if e < CUTOFF - 2.0]
                expected = min(within) if within else CUTOFF - 2.0
                tag = f"np {nprocs} newton {newton}"
                self.assertAlmostEqual(row["c_cp[3]"], expected, delta=1e-13, msg=tag)
                self.assertEqual(row["v_gap"], row["c_cp[3]"], msg=tag)
                self.assertEqual(row["c_cp[1]"], expect_overlaps, msg=tag)
                results.append(row["c_cp[3]"])
        return results

    def test_two_spheres_at_known_gap(self):
        # gap 0.0375 a on the line of centres, a third sphere at gap 0.5 from the second: the smaller wins
        eps = 0.0375
        r = 2.0 + eps
        values = self.check([(4.0, 6.0, 6.0, 1.0), (4.0 + r, 6.0, 6.0, 1.0), (4.0 + r + 2.5, 6.0, 6.0, 1.0)])
        for v in values:
            self.assertAlmostEqual(v, eps, delta=1e-13)

    def test_pair_across_ranks_and_boundary(self):
        # the first pair straddles z = 6, where 2 ranks split the cube (1 by 1 by 2), and x = 6; a second,
        # closer pair straddles the periodic boundary x = 0
        d = [0.6, 0.0, 0.8]
        r = 2.0 * 1.013
        atoms = [(6.0 - 0.5 * r * d[0], 6.0, 6.0 - 0.5 * r * d[2], 1.0),
                 (6.0 + 0.5 * r * d[0], 6.0, 6.0 + 0.5 * r * d[2], 1.0),
                 (0.3, 2.0, 2.0, 0.6), (BOX - 0.9, 2.0, 2.1, 0.6)]
        values = self.check(atoms)
        gap_boundary = (math.hypot(1.2, 0.1) - 1.2) / 0.6
        self.assertLess(gap_boundary, 0.013)
        for v in values:
            self.assertAlmostEqual(v, gap_boundary, delta=1e-13)

    def test_unequal_radii_and_overlap(self):
        # a = 1 and 0.5 overlapping by 0.05 a_mean: eps_min < 0, counted once as overlap and as regularised
        a_mean = 0.75
        r = a_mean * (2.0 - 0.05)
        values = self.check([(5.0, 6.0, 6.0, 1.0), (5.0, 6.0 + r, 6.0, 0.5)], expect_overlaps=1)
        for v in values:
            self.assertAlmostEqual(v, -0.05, delta=1e-13)

    def test_nothing_within_cutoff_gives_cutoff_gap(self):
        values = self.check([(3.0, 3.0, 3.0, 1.0), (3.0, 3.0, 3.0 + 2.0 * 1.405, 1.0), (9.0, 9.0, 9.0, 1.0)])
        for v in values:
            self.assertAlmostEqual(v, CUTOFF - 2.0, delta=1e-15)

    def test_without_contact_or_lubrication(self):
        # a monitor only: no force, the gap and the overlap count still reported
        self.check([(4.0, 6.0, 6.0, 1.0), (5.9, 6.0, 6.0, 1.0)], expect_overlaps=1,
                   style="contact none lubrication no")


SHEAR_BOX = 8.0


def sheared_script(steps):
    """Two spheres whose closest image is across the periodic boundary in y, sheared by fix deform: the
    image moves in x relative to its partner at gammadot * 2.1 a."""
    return f"""units lj
atom_style sphere
boundary p p p
atom_modify map array
region box prism 0 {SHEAR_BOX} 0 {SHEAR_BOX} 0 {SHEAR_BOX} 0 0 0
create_box 1 box
create_atoms 1 single 4.0 0.4 4.0
create_atoms 1 single 4.0 {SHEAR_BOX - 1.7} 4.0
create_atoms 1 single 1.5 4.0 1.5
set atom * diameter 2.0
pair_style fcm/lub {CUTOFF} contact none lubrication no
pair_coeff * *
fix shear all deform 1 xy erate 1.0 remap v flip yes
fix hydro all fcm mu 1.0 grid 24 24 24 tol 1e-8
timestep 0.01
compute pl all pair/local dist
compute rmin all reduce min c_pl inputs local
dump d all custom {steps} pos.dump id x y z
dump_modify d format float %.17g sort id
thermo_style custom step xlo xhi ylo yhi zlo zhi xy xz yz c_rmin
thermo_modify norm no format float %.17g
thermo {steps}
run {steps}
"""


def smallest_distance_triclinic(atoms, row):
    """Smallest centre distance over all pairs and the 27 nearest images of a triclinic box."""
    h = [[row["Xhi"] - row["Xlo"], row["Xy"], row["Xz"]], [0.0, row["Yhi"] - row["Ylo"], row["Yz"]],
         [0.0, 0.0, row["Zhi"] - row["Zlo"]]]
    best = math.inf
    for i in range(len(atoms)):
        for j in range(i + 1, len(atoms)):
            d = [atoms[i][k] - atoms[j][k] for k in "xyz"]
            for n in itertools.product((-1, 0, 1), repeat=3):
                e = [d[r] + sum(h[r][c] * n[c] for c in range(3)) for r in range(3)]
                best = min(best, math.sqrt(sum(c * c for c in e)))
    return best


class OutputAfterShearStep(unittest.TestCase):
    def test_pair_local_sees_the_moved_ghosts(self):
        # 30 steps of 0.01: the image has moved 0.63 in x; one step's move (0.021) would change the
        # distance by about 6e-3 if the ghost copies lagged
        for nprocs in (1, 2):
            run = run_lmp(sheared_script(30), nprocs=nprocs)
            row = run.thermo()[-1]
            expected = smallest_distance_triclinic(read_dump(run.path("pos.dump")), row)
            self.assertAlmostEqual(row["c_rmin"], expected, delta=1e-12, msg=f"np {nprocs}")
            self.assertLess(expected, 2.3, msg="the across-boundary pair is the closest")


if __name__ == "__main__":
    unittest.main()
