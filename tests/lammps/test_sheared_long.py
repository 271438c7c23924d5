"""A dense sheared suspension that holds up over a long run, shortened: phi = 0.4, FCM-LUB with the contact
force of eq. 76, fix deform with flips, AB4 (the seed's section 5.3 set-up, examples/sheared_suspension), on a
small system (N = 128 on a perturbed bcc lattice, a/dx = 2.9 on 32^3) at a 2.5 times larger strain step
(gammadot dt = 0.005) so that the run passes the box flip at strain 0.5 within 120 steps.

Checked: every particle kept (the atom count every thermo row, thermo_modify lost error), the gap monitor of
pair fcm/lub logged and sane (0 < eps_min < the cutoff gap, no overlapping pair), the flip (the tilt xy/ly
jumps from +1/2 to -1/2 once), and write_restart in the middle (step 60) continued by read_restart:

* what the restart file holds: v bit for bit; the positions to a few ulp, because LAMMPS's WriteRestart
  remaps every atom into the box through lamda (fractional) coordinates when a fix asks for it (fix deform
  with remap v sets restart_pbc), and x2lamda/lamda2x do not round-trip exactly in a tilted box
  (Verlet::setup repeats that round trip for the restarted run). In the measured runs only x changed (y and
  z go through a scaling by 1/L and L alone in a box tilted in xy, which came back exact);
* so the continued trajectory cannot be bit-identical to the uninterrupted one; it is compared at step 120
  with a tolerance of 1e-10 (measured 6e-14 to 8e-14: the dense suspension's dynamics grow the 1e-15 seed by
  a factor of about 50 in 60 steps; 17 to 21 of the 128 atoms are touched);
* the control without the round trip, the same suspension and fix fcm restart in a fixed orthogonal box with
  a force on half the spheres, is bit-identical at the end (%.17g dumps compared as text).

And the PCG start: the default warm start, extrapolated from the last two solves, against `warmstart last`
on the same sheared run: the same stress to the tolerance, in fewer iterations."""

import math
import os
import subprocess
import sys
import tempfile
import unittest

from lmptest import run_lmp

SOURCE = os.environ.get("FCM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
N = 128
L = 2.0 * math.pi
A = (0.4 * L**3 * 3.0 / (4.0 * math.pi * N)) ** (1.0 / 3.0)    # phi = 0.4
GRID = 32


def make_data(workdir, name, triclinic):
    cmd = [sys.executable, os.path.join(SOURCE, "tools", "make_suspension.py"), str(N), repr(A), repr(L),
           os.path.join(workdir, name)]
    subprocess.run(cmd + (["--triclinic"] if triclinic else []), check=True, capture_output=True)


def common(sheared):
    flow = ("fix shear all deform 1 xy erate 1.0 remap v flip yes\n" if sheared else
            "group half id <= 64\nfix push half addforce 1.0 0.0 0.3\n")
    thermo = "step v_tilt f_hydro[1] f_hydro[6] c_cp[1] c_cp[2] c_cp[3] atoms" if sheared else \
        "step f_hydro[1] f_hydro[6] c_cp[1] c_cp[2] c_cp[3] atoms"
    return f"""variable fref equal 6.0*PI*{A!r}^2/100.0
pair_style fcm/lub 2.8 contact exp ${{fref}} 100
pair_coeff * *
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
{flow}fix hydro all fcm mu 1.0 grid {GRID} {GRID} {GRID} tol 1e-4 integrator ab4
timestep 0.005
compute cp all pair fcm/lub
variable tilt equal xy/ly
thermo_style custom {thermo}
thermo_modify norm no lost error format float %.17g
thermo 5
"""


def first_part(data, sheared, steps, half):
    return f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
read_data {data}
{common(sheared)}restart {half} half.*.restart
dump d all custom {half} a.dump id x y z vx vy vz
dump_modify d format float %.17g sort id
run {steps}
"""


def second_part(sheared, steps, half):
    # fix deform and fix fcm are defined again with their IDs (their state comes from the file); the pair
    # style and its settings come from the file, pair_coeff and compute are given again with common().
    # start/stop keep fix deform's tilt formula that of the uninterrupted run (one run from 0 to steps).
    return f"""read_restart half.{half}.restart
{common(sheared)}dump d all custom {half} b.dump id x y z vx vy vz
dump_modify d format float %.17g sort id
run {steps} upto start 0 stop {steps}
"""


def frames(path):
    """{step: [row words sorted by id]} of a text dump."""
    out = {}
    with open(path) as fh:
        text = fh.read()
    for block in text.split("ITEM: TIMESTEP\n")[1:]:
        lines = block.splitlines()
        k = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
        out[int(lines[0])] = [line.split() for line in lines[k + 1:]]
    return out


class ShearedLongRun(unittest.TestCase):
    def test_flip_gap_atoms_and_restart(self):
        steps, half = 120, 60
        work = tempfile.mkdtemp(prefix="fcmlong-")
        make_data(work, "s.data", triclinic=True)
        straight = run_lmp(first_part("s.data", True, steps, half), workdir=work)
        rows = straight.thermo()
        self.assertEqual(len(rows), steps // 5 + 1)
        self.assertTrue(all(r["Atoms"] == N for r in rows), "atoms lost")
        # the gap monitor: logged every row, positive (the contact force keeps pairs apart), below the
        # cutoff gap 0.8 in this dense suspension, no overlapping pair
        gaps = [r["c_cp[3]"] for r in rows]
        self.assertTrue(all(0.0 < g < 0.8 for g in gaps), gaps)
        self.assertTrue(all(r["c_cp[1]"] == 0 and r["c_cp[2]"] == 0 for r in rows))
        # one flip, at strain 0.5 (step 100): the tilt goes from +1/2 to -1/2
        flips = [i for i in range(1, len(rows)) if rows[i]["v_tilt"] < rows[i - 1]["v_tilt"] - 0.5]
        self.assertEqual(len(flips), 1)
        i = flips[0]
        self.assertGreater(rows[i - 1]["v_tilt"], 0.45)
        self.assertLess(rows[i]["v_tilt"], -0.45)
        self.assertEqual(rows[i]["Step"], 105)
        print(f"\n{steps} steps, strain {steps * 0.005:g}: flip before step {rows[i]['Step']:g}; eps_min "
              f"{min(gaps):.4g} (from {gaps[0]:.4g}); iterations {min(r['f_hydro[1]'] for r in rows[1:]):g} to "
              f"{max(r['f_hydro[1]'] for r in rows[1:]):g}; sigma_xy {rows[0]['f_hydro[6]']:.4f} -> "
              f"{rows[-1]['f_hydro[6]']:.4f}")

        resumed = run_lmp(second_part(True, steps, half), workdir=work)
        self.assertNotIn("ERROR", resumed.log)
        a, b = frames(straight.path("a.dump")), frames(resumed.path("b.dump"))
        self.assertEqual(sorted(b), [half, steps])
        # at the restart step: what went through the file (and the restarted run's set-up)
        ulp = math.ulp(L)
        changed = [0, 0, 0]
        for p, q in zip(a[half], b[half]):
            self.assertEqual(p[0], q[0])
            self.assertEqual(p[4:], q[4:], "v must come back bit for bit")
            for k in range(3):
                d = abs(float(p[1 + k]) - float(q[1 + k]))
                self.assertLessEqual(d, 4 * ulp, f"atom {p[0]}: {'xyz'[k]} moved by {d:.3g} through the restart")
                changed[k] += d > 0.0
        # at the end: the 1-ulp seed grown by the dynamics
        worst = max(abs(float(u) - float(v)) for p, q in zip(a[steps], b[steps]) for u, v in zip(p[1:], q[1:]))
        identical = a[steps] == b[steps]
        print(f"restart at step {half}: x, y, z of {changed[0]}, {changed[1]}, {changed[2]} of {N} atoms changed "
              f"by <= 4 ulp through LAMMPS's lamda remap; at step {steps}: "
              f"{'bit-identical' if identical else f'largest difference {worst:.2e}'}")
        self.assertLess(worst, 1e-10)
        # the thermo of the continued run matches too (same steps, sigma_xy to the same tolerance)
        cont = {r["Step"]: r for r in resumed.thermo()}
        for r in rows:
            if r["Step"] > half:
                self.assertEqual(cont[r["Step"]]["v_tilt"], r["v_tilt"], r["Step"])
                self.assertEqual(cont[r["Step"]]["Atoms"], N)
                self.assertAlmostEqual(cont[r["Step"]]["f_hydro[6]"], r["f_hydro[6]"], delta=1e-9)

    def test_fixed_box_restart_is_bit_identical(self):
        # the control: no deforming box, so no lamda remap of the restart file; fix fcm (per-atom state and
        # multistep history) and pair fcm/lub continue the trajectory bit for bit
        steps, half = 40, 20
        work = tempfile.mkdtemp(prefix="fcmlong-")
        make_data(work, "o.data", triclinic=False)
        straight = run_lmp(first_part("o.data", False, steps, half), workdir=work)
        resumed = run_lmp(second_part(False, steps, half).replace(f" start 0 stop {steps}", ""), workdir=work)
        a, b = frames(straight.path("a.dump")), frames(resumed.path("b.dump"))
        self.assertEqual(a[half], b[half])
        moved = max(abs(float(p[k]) - float(q[k])) for p, q in zip(a[half], a[steps]) for k in (1, 2, 3))
        self.assertGreater(moved, 1e-3, "nothing moved: the comparison would prove nothing")
        self.assertEqual(a[steps], b[steps], "the continued trajectory differs from the uninterrupted one")
        self.assertEqual(straight.thermo()[-1], resumed.thermo()[-1])


class WarmStart(unittest.TestCase):
    def test_extrapolated_warm_start_takes_fewer_iterations(self):
        rows = {}
        for start in ("extrapolate", "last"):
            with tempfile.TemporaryDirectory() as work:
                make_data(work, "s.data", True)
                script = f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
read_data {os.path.join(work, "s.data")}
{common(True)}run 100
""".replace("integrator ab4", f"integrator ab4 warmstart {start}")
                rows[start] = run_lmp(script).thermo()[1:]    # the step solves
        it = {k: sum(r["f_hydro[1]"] for r in v) for k, v in rows.items()}
        stress = {k: sum(r["f_hydro[6]"] for r in v) / len(v) for k, v in rows.items()}
        print(f"warm start over 100 steps (every 5th): {it['extrapolate']:.0f} PCG iterations extrapolated, "
              f"{it['last']:.0f} from the last solve; mean sigma_xy {stress['extrapolate']:.6f} / "
              f"{stress['last']:.6f}")
        self.assertLess(it["extrapolate"], 0.9 * it["last"])    # measured 139 against 173
        self.assertAlmostEqual(stress["extrapolate"] / stress["last"], 1.0, delta=1e-3)


if __name__ == "__main__":
    unittest.main()
