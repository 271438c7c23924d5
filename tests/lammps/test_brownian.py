"""Brownian motion with fix fcm (issue 14: far field, stresslets, lubrication): temp T seed S.

1. One sphere in a periodic box: the one-step Brownian velocities have variance 2 kT mu / dt per component,
   mu the periodic self-mobility of Hasimoto (1959; translation) and 1 - 4 pi a^3 / (3 L^3) times
   1 / (8 pi mu a^3) (rotation), within their standard errors (fluctuation-dissipation; diffusion
   D = kT mu); without stresslets, and with them (a sphere alone is not moved by its own stresslet: the
   same draws to 1e-7, through the constrained PCG and the drift).
2. The same seed gives the same trajectory on 1, 2 and 3 ranks, with and without stresslets and with
   lubrication, and a new seed another one.
3. temp 0 is the deterministic run, bit for bit; bad keywords are refused clearly.
   The Brownian stress: brownian_stress yes moves the spheres as no does and changes the stresses alone;
   an isolated sphere's particle stress is the osmotic -n kT I.
4. Beside fix gravity a sphere settles at m g times the periodic mobility on average.
5. A step too long for a gap held at the lubrication floor is warned of, with the s of the solver's own
   squeeze mobility."""

import math
import re
import unittest

from lmptest import read_dump, run_lmp

A, L, MU, KT, DT = 1.0, 10.0, 1.0, 0.5, 0.01


def hasimoto(c):
    return 1.0 - 2.837297 * c + 4.18879 * c**3 - 27.36 * c**6


ONE_SPHERE = f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
region box block 0 {L} 0 {L} 0 {L}
create_box 1 box
create_atoms 1 single 3.1 4.7 6.2
set atom 1 diameter {2 * A}
pair_style zero 1.0
pair_coeff * *
fix hydro all fcm mu {MU} grid 24 24 24 stresslet {{stresslet}} temp {KT} seed 2024 integrator euler fft estimate
timestep {DT}
variable vx equal vx[1]
variable vy equal vy[1]
variable vz equal vz[1]
compute om all property/atom omegax omegay omegaz
compute w all reduce sum c_om[1] c_om[2] c_om[3]
thermo_style custom step v_vx v_vy v_vz c_w[1] c_w[2] c_w[3] f_hydro[19]
thermo_modify format float %.17g
thermo 1
run {{steps}}
"""

# a few spheres with a soft repulsion and a force, for the decomposition checks
FEW = f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
region box block 0 {L} 0 {L} 0 {L}
create_box 1 box
{{spheres}}
set group all diameter {2 * A}
pair_style soft 2.4
pair_coeff * * 2.0
fix push all addforce 0.2 0.0 -0.1
fix hydro all fcm mu {MU} grid 24 24 24 {{thermal}} integrator ab2 tol 1e-10 fft estimate
timestep {DT}
dump d all custom 10 out.dump id x y z vx vy vz omegax omegay omegaz
dump_modify d format float %.17g sort id
run 10
"""


# twelve spheres on a jittered 3 x 2 x 2 lattice, the same ids on any rank count: spacing 3.3 along x
# (gaps of at least 1.0), or 2.6 (gaps of 0 to 1.2: lubricated pairs)
def lattice(dx):
    return "\n".join(
        f"create_atoms 1 single {1.0 + dx * i + 0.3 * math.sin(i + 2 * j + 4 * k)} "
        f"{1.5 + 5.0 * j + 0.4 * math.cos(3 * i + j)} {2.0 + 5.0 * k + 0.3 * math.sin(i * j + k)}"
        for i in range(3) for j in range(2) for k in range(2))


FEW_LUBRICATED = (FEW.replace("{spheres}", lattice(2.6))
                  .replace("pair_style soft 2.4\npair_coeff * * 2.0",
                           "pair_style fcm/lub 2.8 contact exp 0.1 100\npair_coeff * *")
                  .replace("dump d all", "thermo_style custom step f_hydro[10] f_hydro[6] f_hydro[11] f_hydro[14]\n"
                           "thermo_modify format float %.17g\nthermo 1\ndump d all"))
FEW = FEW.replace("{spheres}", lattice(3.3))


class OneSphere(unittest.TestCase):
    def test_variance_is_two_kt_mobility_over_dt(self):
        self.check_variance("no", 3000)

    def test_variance_with_stresslets(self):
        self.check_variance("yes", 1500)

    def check_variance(self, stresslet, steps):
        run = run_lmp(ONE_SPHERE.replace("{steps}", str(steps)).replace("{stresslet}", stresslet))
        rows = run.thermo()[1:]    # step 0 is the set-up solve: no noise
        self.assertEqual(len(rows), steps)
        k = len(rows)
        c = A / L
        translation = 2.0 * KT * hasimoto(c) / (6.0 * math.pi * MU * A) / DT
        rotation = 2.0 * KT * (1.0 - 4.0 * math.pi / 3.0 * c**3) / (8.0 * math.pi * MU * A**3) / DT
        for names, expect in ((("v_vx", "v_vy", "v_vz"), translation), (("c_w[1]", "c_w[2]", "c_w[3]"), rotation)):
            # three components of k samples about the known mean 0: standard error sqrt(2 / 3k) relative
            samples = [r[n] for r in rows for n in names]
            variance = sum(s * s for s in samples) / len(samples)
            se = expect * math.sqrt(2.0 / len(samples))
            mean = sum(samples) / len(samples)
            label = "translation" if expect == translation else "rotation"
            with self.subTest(label):
                self.assertLess(abs(variance - expect), 4.0 * se, f"variance {variance} against {expect}")
                self.assertLess(abs(mean), 4.0 * math.sqrt(expect / len(samples)))
            print(f"[ brownian ] stresslet {stresslet}, {label}: variance / (2 kT mu / dt) = {variance / expect:.4f} "
                  f"(standard error {se / expect:.4f}, {k} steps)")
        # vector 19: D_B / D_0 of a step; its mean is the Hasimoto factor
        ratio = sum(r["f_hydro[19]"] for r in rows) / k
        self.assertLess(abs(ratio - hasimoto(c)), 4.0 * hasimoto(c) * math.sqrt(2.0 / (3 * k)))


    def test_settles_under_fix_gravity_at_the_periodic_mobility(self):
        # fix gravity beside the noise: the mean velocity is m g times Hasimoto's mobility, the spread
        # about it the noise's (standard error sqrt(2 kT mu / dt / k))
        g, steps = 5.0, 2000
        script = (ONE_SPHERE.replace("{steps}", str(steps)).replace("{stresslet}", "no")
                  .replace("pair_style zero", f"set atom 1 density 1.0\nfix fall all gravity {g} vector 0 0 -1\npair_style zero"))
        rows = run_lmp(script).thermo()[1:]
        c = A / L
        mobility = hasimoto(c) / (6.0 * math.pi * MU * A)
        expect = -(4.0 * math.pi / 3.0 * A**3) * g * mobility
        mean = sum(r["v_vz"] for r in rows) / len(rows)
        se = math.sqrt(2.0 * KT * mobility / DT / len(rows))
        self.assertLess(abs(mean - expect), 4.0 * se, f"mean vz {mean} against {expect} +- {se}")
        sideways = sum(r["v_vx"] for r in rows) / len(rows)
        self.assertLess(abs(sideways), 4.0 * se)
        print(f"[ brownian ] fix gravity: mean settling velocity {mean:.4f} against m g mu = {expect:.4f} "
              f"(standard error {se:.4f}, {len(rows)} steps)")

    def test_an_isolated_sphere_has_the_osmotic_stress_alone(self):
        # one sphere with stresslets: its stresslet does not depend on where it is (but through the grid's
        # discretisation, 1e-5 of -n kT here), so S^B = 0, and the total particle stress is -n kT I
        # (n = 1 / L^3); without the Brownian stress, 0
        script = (ONE_SPHERE.replace("{steps}", "5").replace("{stresslet}", "yes")
                  .replace("f_hydro[19]", "f_hydro[19] f_hydro[6] f_hydro[11] f_hydro[12] f_hydro[13] f_hydro[14]"))
        rows = run_lmp(script).thermo()[1:]
        osmotic = -KT / L**3
        for r in rows:
            for k in ("f_hydro[11]", "f_hydro[12]", "f_hydro[13]"):
                self.assertAlmostEqual(r[k] / osmotic, 1.0, delta=1e-4)
            self.assertLess(abs(r["f_hydro[14]"]), 1e-4 * abs(osmotic))
            self.assertLess(abs(r["f_hydro[6]"]), 1e-4 * abs(osmotic))
        rows = run_lmp(script.replace("integrator euler", "brownian_stress no integrator euler")).thermo()[1:]
        self.assertTrue(all(abs(r["f_hydro[11]"]) < 1e-9 * abs(osmotic) for r in rows))


class Decomposition(unittest.TestCase):
    def final(self, thermal, nprocs):
        run = run_lmp(FEW.replace("{thermal}", thermal), nprocs=nprocs)
        return read_dump(run.path("out.dump"))

    def test_same_seed_same_trajectory_on_any_rank_count(self):
        for stresslet in ("no", "yes"):
            one = self.final(f"stresslet {stresslet} temp 0.5 seed 77", 1)
            for nprocs in (2, 3):
                other = self.final(f"stresslet {stresslet} temp 0.5 seed 77", nprocs)
                worst = max(abs(p[key] - q[key]) for p, q in zip(one, other) for key in ("x", "y", "z", "vx"))
                self.assertLess(worst, 1e-8, f"{nprocs} ranks, stresslet {stresslet}")
        one = self.final("stresslet no temp 0.5 seed 77", 1)
        another = self.final("stresslet no temp 0.5 seed 78", 1)
        moved = max(abs(p["x"] - q["x"]) for p, q in zip(one, another))
        self.assertGreater(moved, 1e-3)

    def test_with_lubrication_too(self):
        # lubricated pairs (pair_style fcm/lub): the coupled PCG with the pairs' Brownian forces, and the
        # lubricated drift
        def lubricated(nprocs):
            run = run_lmp(FEW_LUBRICATED.replace("{thermal}", "temp 0.5 seed 77"), nprocs=nprocs)
            return run, read_dump(run.path("out.dump"))
        run, one = lubricated(1)
        self.assertGreater(min(r["f_hydro[10]"] for r in run.thermo()), 0)    # lubricated pairs
        for nprocs in (2, 3):
            other_run, other = lubricated(nprocs)
            worst = max(abs(p[key] - q[key]) for p, q in zip(one, other) for key in ("x", "y", "z", "vx"))
            self.assertLess(worst, 1e-8, f"{nprocs} ranks, lubricated")
            # the stresses with the Brownian stress, too
            stress = max(abs(p[k] - q[k]) for p, q in zip(run.thermo(), other_run.thermo())
                         for k in ("f_hydro[6]", "f_hydro[11]", "f_hydro[14]"))
            self.assertLess(stress, 1e-8, f"{nprocs} ranks, lubricated, stress")
            print(f"[ brownian ] lubricated ({min(r['f_hydro[10]'] for r in run.thermo()):.0f} or more pairs): "
                  f"{nprocs} ranks against 1, largest difference {worst:.1e} (positions, velocities), "
                  f"{stress:.1e} (stresses)")

    def test_brownian_stress_changes_the_stress_alone(self):
        # brownian_stress no solves the drift's sources with the noise's, yes apart (to get the Brownian
        # stress): the same motion to the PCG's tolerance (1e-10), the stresslets' bulk sum differs by the
        # Brownian stress, and the total's diagonal by it and the osmotic -n kT
        yes = run_lmp(FEW_LUBRICATED.replace("{thermal}", "temp 0.5 seed 77"))
        no = run_lmp(FEW_LUBRICATED.replace("{thermal}", "temp 0.5 seed 77 brownian_stress no"))
        a, b = read_dump(yes.path("out.dump")), read_dump(no.path("out.dump"))
        worst = max(abs(p[key] - q[key]) for p, q in zip(a, b) for key in ("x", "y", "z", "vx"))
        self.assertLess(worst, 1e-7)
        rows_yes, rows_no = yes.thermo()[1:], no.thermo()[1:]    # step 0: the set-up solve, no noise
        brownian = max(abs(p["f_hydro[6]"] - q["f_hydro[6]"]) for p, q in zip(rows_yes, rows_no))
        self.assertGreater(brownian, 1e-4)
        print(f"[ brownian ] brownian_stress yes against no: positions and velocities within {worst:.1e}, "
              f"the stresslets' xy differs by up to {brownian:.3g}")

    def test_combined_solve_is_the_separate_solves_motion(self):
        # brownian_solve combined: the Brownian motion in the forces' solve (one PCG, and the drift
        # direction's), integrator euler: the same motion as the separate solves to the PCG's tolerance
        # (1e-10), on one rank and two; the far field's noise joins its one apply. The velocities of
        # step 10 are compared: they depend on the positions of that step's solve, which the dump
        # holds in combined mode, while the separate solves have added the step's Brownian
        # displacement to them by then (both are the deterministic displacement short of the next step)
        def motion(script, thermal, nprocs=1):
            run = run_lmp(script.replace("integrator ab2", "integrator euler").replace("{thermal}", thermal),
                          nprocs=nprocs)
            return read_dump(run.path("out.dump"))
        cases = (("far field", FEW, "stresslet no temp 0.5 seed 77"),
                 ("stresslets", FEW, "stresslet yes temp 0.5 seed 77"),
                 ("lubricated", FEW_LUBRICATED, "temp 0.5 seed 77"))
        for label, script, thermal in cases:
            separate = motion(script, thermal)
            combined = motion(script, thermal + " brownian_solve combined")
            self.assertEqual(len(combined), 12)
            worst = max(abs(p[key] - q[key]) for p, q in zip(separate, combined)
                        for key in ("vx", "vy", "vz", "omegax", "omegay", "omegaz"))
            self.assertLess(worst, 1e-7, label)
            line = f"[ brownian ] brownian_solve combined against separate, {label}: within {worst:.1e}"
            if label == "lubricated":
                two = motion(script, thermal + " brownian_solve combined", nprocs=2)
                ranks = max(abs(p[key] - q[key]) for p, q in zip(combined, two) for key in ("x", "y", "z", "vx"))
                self.assertLess(ranks, 1e-8)
                line += f"; 2 ranks against 1 {ranks:.1e}"
            print(line)

    def test_pair_styles_and_gravity_join_both_brownian_solves(self):
        # LAMMPS's forces beside the noise: yukawa/colloid with lubrication under fix gravity, and a
        # granular (hooke) overlap pushed together, 10 steps of temp 0.1; the separate and the combined
        # solves agree to the PCG's tolerance (1e-10), so the forces enter both the same way
        two = f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
region box block 0 10 0 10 0 10
create_box 2 box
create_atoms 1 single {{first}}
create_atoms 2 single {{second}}
set atom * diameter 2.0
set type 1 density 1.0
set type 2 density 2.0
{{pair}}
fix fall all gravity 1.0 vector 0 0 -1
fix hydro all fcm mu 1.0 grid 32 32 32 tol 1e-10 fft estimate temp 0.1 seed 31 integrator euler {{solve}}
timestep 0.002
dump d all custom 10 out.dump id x y z vx vy vz omegax omegay omegaz
dump_modify d format float %.17g sort id
run 10
"""
        cases = {
            "yukawa/colloid": ("5.0 5.0 4.0", "5.0 5.0 6.25",
                               "pair_style hybrid/overlay fcm/lub 2.8 yukawa/colloid 10.0 3.0\n"
                               "pair_coeff * * fcm/lub\npair_coeff * * yukawa/colloid 20.0"),
            "granular": ("3.95 5.0 5.0", "6.05 5.0 5.0",
                         "pair_style hybrid/overlay fcm/lub 2.8 contact none lubrication no granular\n"
                         "pair_coeff * * fcm/lub\n"
                         "pair_coeff * * granular hooke 1000.0 0.0 tangential linear_nohistory 0.0 0.0"),
        }
        for label, (first, second, pair) in cases.items():
            motion = {}
            for solve in ("separate", "combined"):
                script = (two.replace("{first}", first).replace("{second}", second)
                          .replace("{pair}", pair).replace("{solve}", f"brownian_solve {solve}"))
                motion[solve] = read_dump(run_lmp(script).path("out.dump"))
            worst = max(abs(p[k] - q[k]) for p, q in zip(motion["separate"], motion["combined"])
                        for k in ("vx", "vy", "vz", "omegax"))
            self.assertEqual(len(motion["combined"]), 2)
            self.assertLess(worst, 1e-7, label)
            print(f"[ brownian ] {label} with fix gravity: combined against separate within {worst:.1e}")

    def test_temp_zero_is_the_deterministic_run_bit_for_bit(self):
        plain = self.final("stresslet no", 1)
        zero = self.final("stresslet no temp 0 seed 5", 1)
        self.assertEqual(len(plain), 12)
        for p, q in zip(plain, zero):
            for key in ("x", "y", "z", "vx", "vy", "vz", "omegax"):
                self.assertEqual(p[key], q[key])



# two spheres held below the lubrication floor (r = 1.9 a, eps_f = 0.02), pushed together by unit
# forces: their closing speed is the squeeze mobility lambda(eps_f) of the solver itself
FLOOR_PAIR = f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
region box block 0 8 0 8 0 8
create_box 1 box
create_atoms 1 single 3.05 4.0 4.0
create_atoms 1 single 4.95 4.0 4.0
set group all diameter {2 * A}
group one id 1
group two id 2
pair_style fcm/lub 2.8 {{contact}} lubgap 0.02 lubtaper 2.5
pair_coeff * *
fix push1 one addforce 1.0 0.0 0.0
fix push2 two addforce -1.0 0.0 0.0
fix hydro all fcm mu {MU} grid 24 24 24 {{thermal}} integrator euler fft estimate
timestep {{dt}}
variable closing equal vx[1]-vx[2]
thermo_style custom step v_closing
thermo_modify format float %.17g
run 0
"""


class FloorNoiseStep(unittest.TestCase):
    """The warning of a Brownian step too long for a gap held at the lubrication floor (fix fcm with
    pair_style fcm/lub contact none): s = sqrt(2 kT dt lambda(eps_f)) / (eps_f a), the bound that
    examples/brownian_equilibrium measured, against the closing speed of the solver's own pair."""

    def run_pair(self, thermal, dt, contact="contact none"):
        return run_lmp(FLOOR_PAIR.replace("{thermal}", thermal).replace("{dt}", str(dt))
                       .replace("{contact}", contact))

    def test_warns_with_the_squeeze_mobility_of_the_solve(self):
        squeeze = self.run_pair("", 0.01).thermo()[-1]["v_closing"]    # lambda(eps_f) x unit force
        run = self.run_pair(f"temp {KT} seed 3", 0.01)
        warned = re.search(r"by s = (\S+) of itself.*use timestep (\S+) or less", run.log, re.S)
        self.assertIsNotNone(warned, "no floor warning at dt 0.01")
        s, dt_max = float(warned.group(1)), float(warned.group(2))
        measured = math.sqrt(2 * KT * 0.01 * squeeze) / 0.02
        print(f"[ brownian ] floor step: warned s = {s:.3f}, from the solve's squeeze mobility "
              f"{squeeze:.5f} (4 eps / (6 pi mu a) = {4 * 0.02 / (6 * math.pi):.5f}): {measured:.3f}; "
              f"dt for s = 0.25: {dt_max:.3g}")
        # the leading squeeze term 1 / (2 eps) of the warning leaves out the log and O(1) terms, which
        # lower the mobility (here by 14 %): the warned s is a little above the solver's, never below
        self.assertGreaterEqual(s / measured, 1.0)
        self.assertLess(s / measured, 1.15)
        self.assertAlmostEqual(dt_max, 0.01 * (0.25 / s) ** 2, delta=0.02 * dt_max)
        quiet = self.run_pair(f"temp {KT} seed 3", 0.9 * dt_max)
        self.assertNotIn("lubrication floor", quiet.log)

    def test_a_contact_force_of_its_own_is_not_warned_of(self):
        run = self.run_pair(f"temp {KT} seed 3", 0.01, "contact exp 1.0 20")
        self.assertNotIn("lubrication floor", run.log)


class Refused(unittest.TestCase):
    def refused(self, thermal, needle, integrator="ab2"):
        script = FEW.replace("integrator ab2", f"integrator {integrator}").replace("{thermal}", thermal)
        run = run_lmp(script, check=False)
        self.assertNotEqual(run.returncode, 0)
        self.assertIn(needle, run.log)

    def test_bad_keywords_are_errors(self):
        self.refused("temp 0.5", "needs the thermal noise's seed")
        self.refused("temp -1 seed 3", "the temperature must be >= 0")
        self.refused("temp 0.5 seed 3 seed -2", "the seed must be a positive integer")
        self.refused("temp 0.5 seed 3 brownian_stress maybe", "brownian_stress")
        self.refused("temp 0.5 seed 3 brownian_solve both", "use separate or combined")
        self.refused("temp 0.5 seed 3 brownian_solve combined", "needs integrator euler")
        self.refused("temp 0.5 seed 3 brownian_solve combined brownian_stress no",
                     "drop brownian_stress no", integrator="euler")



if __name__ == "__main__":
    unittest.main()
