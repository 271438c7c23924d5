"""pair_style fcm/lub contact forces in LAMMPS against eq. 70 and eq. 76 evaluated here.

Covers: the force on both spheres of a pair in any orientation, equal and unequal radii; energy, virial
and single(); F = -dU/dx by displacing an atom in LAMMPS; newton on = off; 1 = 2 MPI ranks; overlap
regularisation counted; restart; bad input."""

import math
import random
import unittest

from lmptest import error_message, read_dump, run_lmp

BOX = 12.0


def eq76(f_ref, tau, eps):
    return f_ref * tau * math.exp(-tau * eps) / (1.0 - math.exp(-tau * eps))


def eq76_energy(f_ref, tau, eps, a_mean):
    return -a_mean * f_ref * math.log1p(-math.exp(-tau * eps))


def eq70(f_ref, r_ref, r, a_mean):
    # R_ref in units of a_mean; eq. 70 with lengths scaled by a_mean
    R, s = r_ref * a_mean, r
    return f_ref * ((R * R - s * s) / (R * R - 4.0 * a_mean * a_mean)) ** 2 if s < R else 0.0


def header(newton="on", ntypes=2):
    return f"""units lj
atom_style sphere
boundary p p p
newton {newton}
atom_modify map array
region box block 0 {BOX} 0 {BOX} 0 {BOX}
create_box {ntypes} box
"""


def two_spheres(x1, x2, a1, a2):
    return f"""create_atoms 1 single {x1[0]!r} {x1[1]!r} {x1[2]!r}
create_atoms 2 single {x2[0]!r} {x2[1]!r} {x2[2]!r}
set atom 1 diameter {2 * a1!r}
set atom 2 diameter {2 * a2!r}
"""


OUTPUT = """compute cp all pair fcm/lub
compute pl all pair/local dist eng force
dump dl all local 1 pairs.dump c_pl[1] c_pl[2] c_pl[3]
dump_modify dl format float %.17g
dump d all custom 1 forces.dump id x y z fx fy fz
dump_modify d format float %.17g sort id
thermo_style custom step pe press c_cp[1] c_cp[2]
thermo_modify norm no format float %.17g
run 0
"""


def random_direction(rng):
    while True:
        v = [rng.uniform(-1, 1) for _ in range(3)]
        n = math.sqrt(sum(c * c for c in v))
        if 0.1 < n <= 1.0:
            return [c / n for c in v]


class TwoSpheres(unittest.TestCase):
    """One pair at a known gap: force on both spheres, energy, virial and single() against the formula."""

    def check_pair(self, style, force_law, energy_law, a1, a2, eps, d, nprocs=1):
        a_mean = 0.5 * (a1 + a2)
        r = a_mean * (2.0 + eps)
        x1 = [0.5 * BOX - 0.5 * r * c for c in d]
        x2 = [0.5 * BOX + 0.5 * r * c for c in d]
        run = run_lmp(header() + two_spheres(x1, x2, a1, a2) + style + "pair_coeff * *\n" + OUTPUT,
                      nprocs=nprocs)
        atoms = read_dump(run.path("forces.dump"))
        # the separation LAMMPS actually holds (positions went through the input text)
        dx = [atoms[1][k] - atoms[0][k] for k in "xyz"]
        r = math.sqrt(sum(c * c for c in dx))
        eps = r / a_mean - 2.0
        f = force_law(eps, r, a_mean)
        # eps = r/a - 2 from printed positions carries ~1e-16 r / eps of rounding: 1e-12 at eps = 2e-4
        for k, c in zip(("fx", "fy", "fz"), dx):
            self.assertAlmostEqual(atoms[0][k], -f * c / r, delta=1e-11 * f + 1e-300)
            self.assertAlmostEqual(atoms[1][k], f * c / r, delta=1e-11 * f + 1e-300)
        thermo = run.thermo()[-1]
        u = energy_law(eps, a_mean)
        self.assertAlmostEqual(thermo["PotEng"], u, delta=1e-10 * abs(u) + 1e-300)
        self.assertAlmostEqual(thermo["Press"], f * r / (3.0 * BOX**3), delta=1e-11 * f * r / BOX**3)
        local = read_dump(run.path("pairs.dump"))
        self.assertEqual(len(local), 1)
        self.assertAlmostEqual(local[0]["c_pl[1]"], r, delta=1e-12 * r)
        self.assertAlmostEqual(local[0]["c_pl[2]"], u, delta=1e-10 * abs(u) + 1e-300)
        self.assertAlmostEqual(local[0]["c_pl[3]"], f, delta=1e-12 * f)
        return run

    def test_exponential_any_orientation(self):
        rng = random.Random(76)
        law = lambda eps, r, a: eq76(0.7, 100.0, eps)
        energy = lambda eps, a: eq76_energy(0.7, 100.0, eps, a)
        for a1, a2 in ((1.0, 1.0), (1.0, 2.5), (0.16, 0.16)):
            for eps in (2e-4, 0.003, 0.05, 0.4):
                self.check_pair("pair_style fcm/lub 2.8 contact exp 0.7 100\n", law, energy, a1, a2, eps,
                                random_direction(rng))

    def test_dance_any_orientation(self):
        rng = random.Random(70)
        law = lambda eps, r, a: eq70(0.5, 2.05, r, a)

        def energy(eps, a):
            # U = int_r^{R} F dr', by Simpson's rule on eq. 70 itself
            lo, hi, n = a * (2.0 + eps), 2.05 * a, 2000
            h = (hi - lo) / n
            s = sum((1 if k in (0, n) else 4 if k % 2 else 2) * eq70(0.5, 2.05, lo + k * h, a)
                    for k in range(n + 1))
            return s * h / 3.0

        for a1, a2 in ((1.0, 1.0), (0.5, 2.0)):
            for eps in (-0.01, 0.0005, 0.02, 0.049):
                self.check_pair("pair_style fcm/lub 2.8 contact dance 0.5 2.05\n", law, energy, a1, a2,
                                eps, random_direction(rng))

    def test_two_ranks_pair_across_the_boundary(self):
        law = lambda eps, r, a: eq76(0.7, 100.0, eps)
        energy = lambda eps, a: eq76_energy(0.7, 100.0, eps, a)
        self.check_pair("pair_style fcm/lub 2.8 contact exp 0.7 100\n", law, energy, 1.0, 1.0, 0.01,
                        [1.0, 0.0, 0.0], nprocs=2)

    def test_beyond_cutoff_and_contact_none(self):
        law = lambda eps, r, a: 0.0
        energy = lambda eps, a: 0.0
        d = [0.0, 0.6, 0.8]
        run = run_lmp(header() + two_spheres([6, 5, 5], [6, 5 + 0.6 * 2.81, 5 + 0.8 * 2.81], 1.0, 1.0)
                      + "pair_style fcm/lub 2.8 contact exp 0.7 10\npair_coeff * *\n" + OUTPUT)
        for atom in read_dump(run.path("forces.dump")):
            self.assertEqual(atom["fx"], 0.0)
        self.check_pair("pair_style fcm/lub 2.8 contact none\n", law, energy, 1.0, 1.0, 0.01, d)

    def test_energy_shift(self):
        # pair_modify shift yes: U(r) - U(r_c), zero at the cutoff
        tau, f_ref, a = 10.0, 0.3, 1.0
        law = lambda eps, r, am: eq76(f_ref, tau, eps)
        energy = lambda eps, am: eq76_energy(f_ref, tau, eps, am) - eq76_energy(f_ref, tau, 0.8, am)
        self.check_pair(f"pair_style fcm/lub 2.8 contact exp {f_ref} {tau}\npair_modify shift yes\n",
                        law, energy, a, a, 0.1, [0.0, 0.0, 1.0])


class EnergyConsistency(unittest.TestCase):
    """F = -dU/dx through LAMMPS itself: displace one sphere by +-h and difference the energy."""

    def test_finite_difference(self):
        for style in ("contact exp 0.7 100", "contact dance 0.5 2.05"):
            h = 1e-6
            script = header() + two_spheres([5.0, 6.0, 6.0], [7.015, 6.2, 5.9], 1.0, 1.0)
            script += f"pair_style fcm/lub 2.8 {style}\npair_coeff * *\n"
            script += "thermo_style custom step pe fmax\nthermo_modify norm no format float %.17g\n"
            script += "variable fx1 equal fx[1]\nrun 0\nprint \"FX1 ${fx1}\"\n"
            script += f"displace_atoms all move 0 0 0 units box\ngroup one id 1\n"
            script += f"displace_atoms one move {h} 0 0 units box\nrun 0\n"
            script += f"displace_atoms one move {-2 * h} 0 0 units box\nrun 0\n"
            run = run_lmp(script)
            fx = float(run.log.split("FX1 ")[-1].split()[0])
            pe = [table[-1]["PotEng"] for table in run.thermo_tables()]
            self.assertEqual(len(pe), 3)
            self.assertAlmostEqual(-(pe[1] - pe[2]) / (2 * h), fx, delta=1e-5 * abs(fx), msg=style)


def random_suspension(n, seed, box=BOX):
    """n spheres of radii in [0.6, 1.0] placed so that many pairs sit within the cutoff, a few overlapping."""
    rng = random.Random(seed)
    atoms = []
    while len(atoms) < n:
        a = rng.uniform(0.6, 1.0)
        x = [rng.uniform(0, box) for _ in range(3)]
        ok = True
        for b, y in atoms:
            d2 = 0.0
            for k in range(3):
                dk = x[k] - y[k]
                dk -= box * round(dk / box)
                d2 += dk * dk
            if math.sqrt(d2) < 0.98 * (a + b):
                ok = False
                break
        if ok:
            atoms.append((a, x))
    lines = ["random polydisperse suspension for fcm/lub tests", "", f"{len(atoms)} atoms", "1 atom types", f"0 {box} xlo xhi", f"0 {box} ylo yhi",
             f"0 {box} zlo zhi", "", "Atoms # sphere", ""]
    for i, (a, x) in enumerate(atoms, 1):
        lines.append(f"{i} 1 {2 * a!r} 1.0 {x[0]!r} {x[1]!r} {x[2]!r}")
    return "\n".join(lines) + "\n"


def many_body_script(newton, style):
    return f"""units lj
atom_style sphere
boundary p p p
newton {newton}
read_data susp.data
pair_style fcm/lub 2.8 {style}
pair_coeff * *
compute cp all pair fcm/lub
dump d all custom 1 forces.dump id fx fy fz
dump_modify d format float %.17g sort id
thermo_style custom step pe press c_cp[1] c_cp[2]
thermo_modify norm no format float %.17g
run 0
"""


class ManyBody(unittest.TestCase):
    """A random polydisperse suspension: newton on/off and 1/2 ranks give the same forces and energy."""

    def test_newton_and_ranks(self):
        data = random_suspension(120, 5)
        for style in ("contact exp 0.7 30", "contact dance 0.5 2.2"):
            results = {}
            for newton in ("on", "off"):
                for nprocs in (1, 2):
                    run = run_lmp(many_body_script(newton, style), nprocs=nprocs, files={"susp.data": data})
                    results[newton, nprocs] = (read_dump(run.path("forces.dump")), run.thermo()[-1])
            ref_atoms, ref_thermo = results["on", 1]
            fscale = max(abs(a[k]) for a in ref_atoms for k in ("fx", "fy", "fz"))
            self.assertGreater(fscale, 0.0)
            for key, (atoms, thermo) in results.items():
                for a, b in zip(atoms, ref_atoms):
                    for k in ("fx", "fy", "fz"):
                        self.assertAlmostEqual(a[k], b[k], delta=1e-12 * fscale, msg=f"{style} {key}")
                for k in ("PotEng", "Press"):
                    self.assertAlmostEqual(thermo[k], ref_thermo[k], delta=1e-11 * abs(ref_thermo[k]),
                                           msg=f"{style} {key} {k}")
                self.assertEqual(thermo["c_cp[1]"], ref_thermo["c_cp[1]"], msg=f"{key} overlap count")


class Overlap(unittest.TestCase):
    def test_exponential_regularised_in_overlap(self):
        # below gapmin eq. 76 continues as its tangent: F(g) + k (g - eps), k = -dF/deps at g, the slope
        # of F_ref tau / (e^{tau eps} - 1) by the quotient rule
        gap_min, eps = 1e-3, -0.1
        script = header() + two_spheres([5.0, 6.0, 6.0], [6.9, 6.0, 6.0], 1.0, 1.0)    # eps = -0.1
        script += f"pair_style fcm/lub 2.8 contact exp 0.7 100 gapmin {gap_min}\npair_coeff * *\n" + OUTPUT
        run = run_lmp(script)
        atoms = read_dump(run.path("forces.dump"))
        e = math.exp(100.0 * gap_min)
        tangent = eq76(0.7, 100.0, gap_min) + 0.7 * 100.0**2 * e / (e - 1.0) ** 2 * (gap_min - eps)
        self.assertAlmostEqual(atoms[0]["fx"], -tangent, delta=1e-10 * tangent)
        self.assertAlmostEqual(atoms[1]["fx"], tangent, delta=1e-10 * tangent)
        thermo = run.thermo()[-1]
        self.assertEqual(thermo["c_cp[1]"], 1.0)    # one overlapping pair
        self.assertEqual(thermo["c_cp[2]"], 1.0)    # one regularised pair
        self.assertTrue(math.isfinite(thermo["PotEng"]))
        self.assertIn("overlapping pair", run.log)


class Restart(unittest.TestCase):
    """Settings survive write_restart/read_restart, and a dynamic run continues the same trajectory."""

    def test_restart_continues_trajectory(self):
        data = random_suspension(60, 11)
        style = "contact dance 0.5 2.2"
        first = run_lmp(f"""units lj
atom_style sphere
read_data susp.data
pair_style fcm/lub 2.8 {style}
pair_coeff * *
fix move all nve/sphere
timestep 0.001
run 30
write_restart half.restart
dump d all custom 1 a.dump id x y z vx vy vz fx fy fz
dump_modify d format float %.17g sort id
run 30
""", files={"susp.data": data})
        resumed = run_lmp("""read_restart half.restart
fix move all nve/sphere
timestep 0.001
dump d all custom 1 b.dump id x y z vx vy vz fx fy fz
dump_modify d format float %.17g sort id
run 30
""", workdir=first.workdir)
        self.assertIn("Dance contact (eq. 70): F_ref = 0.5, R_ref = 2.2 a_mean", resumed.log)
        a = read_dump(first.path("a.dump"))
        b = read_dump(first.path("b.dump"))
        self.assertEqual(len(a), len(b))
        moved = 0
        for p, q in zip(a, b):
            for k in ("x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz"):
                self.assertAlmostEqual(p[k], q[k], delta=1e-9 * (1 + abs(p[k])), msg=k)
            moved += abs(p["vx"]) > 0
        self.assertGreater(moved, 0, "the contact forces moved nothing: the test would not see a difference")


class BadInput(unittest.TestCase):
    """Each mistake ends in a LAMMPS ERROR that says what was wrong."""

    def expect_error(self, body, fragment, atom_style="sphere"):
        script = header().replace("atom_style sphere", f"atom_style {atom_style}")
        script += "create_atoms 1 single 5 5 5\ncreate_atoms 1 single 7 5 5\n" + body + "run 0\n"
        run = run_lmp(script, check=False)
        self.assertNotEqual(run.returncode, 0, body)
        self.assertIn(fragment, error_message(run.log), body)

    def test_messages(self):
        self.expect_error("pair_style fcm/lub 1.5\npair_coeff * *\n", "must exceed 2")
        self.expect_error("pair_style fcm/lub 2.8 contact dance 1.0 3.0\npair_coeff * *\n",
                          "exceeds the pair cutoff")
        self.expect_error("pair_style fcm/lub 2.8 contact exp -1 100\npair_coeff * *\n", "F_ref must be > 0")
        self.expect_error("pair_style fcm/lub 2.8 contact exp 1 0\npair_coeff * *\n", "tau must be > 0")
        self.expect_error("pair_style fcm/lub 2.8 contact exp 1 100 gapmin 0\npair_coeff * *\n",
                          "gap_min must be > 0")
        self.expect_error("pair_style fcm/lub 2.8 contact hertz 1 2\npair_coeff * *\n",
                          "Unknown pair fcm/lub contact model")
        self.expect_error("pair_style fcm/lub 2.8 contact exp 1\npair_coeff * *\n", "Illegal")
        self.expect_error("pair_style fcm/lub 2.8 wobble 1\npair_coeff * *\n", "Unknown pair_style fcm/lub")
        self.expect_error("pair_style fcm/lub 2.8\npair_coeff * * 1.0\n", "takes no coefficients")
        self.expect_error("pair_style fcm/lub 2.8\npair_coeff * *\n", "requires per-atom radius",
                          atom_style="atomic")
        self.expect_error("pair_style fcm/lub 2.8\npair_coeff * *\nset atom 1 diameter 0.0\n",
                          "positive radius")


class HybridOverlay(unittest.TestCase):
    """Beside a LAMMPS colloid style under hybrid/overlay, the forces add."""

    def forces(self, style_lines):
        script = header() + two_spheres([5.0, 6.0, 6.0], [7.02, 6.3, 6.1], 1.0, 1.0) + style_lines
        script += "dump d all custom 1 forces.dump id fx fy fz\ndump_modify d format float %.17g sort id\nrun 0\n"
        return read_dump(run_lmp(script).path("forces.dump"))

    def test_sum_of_parts(self):
        fcm = "fcm/lub 2.8 contact exp 0.1885 100 lubrication no"
        yuk = "yukawa/colloid 2.0 2.5"
        both = self.forces(f"pair_style hybrid/overlay {fcm} {yuk}\npair_coeff * * fcm/lub\n"
                           "pair_coeff * * yukawa/colloid 1.0\n")
        alone = self.forces(f"pair_style {fcm}\npair_coeff * *\n")
        colloid = self.forces(f"pair_style {yuk}\npair_coeff * * 1.0\n")
        for b, a, c in zip(both, alone, colloid):
            self.assertNotEqual(a["fx"], 0.0)
            self.assertNotEqual(c["fx"], 0.0)
            for k in ("fx", "fy", "fz"):
                self.assertAlmostEqual(b[k], a[k] + c[k], delta=1e-13 * (abs(a[k]) + abs(c[k])))


class Plugin(unittest.TestCase):
    def test_plugin_list_shows_styles(self):
        run = run_lmp("plugin list\n")
        self.assertRegex(run.log, r"pair style plugin fcm/lub")


if __name__ == "__main__":
    unittest.main()
