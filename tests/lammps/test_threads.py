"""Threads inside a rank (DESIGN.md: the thread count follows OMP_NUM_THREADS; results do not depend on it
beyond round-off): a small sheared suspension with lubrication and contact forces (phi = 0.3, fix deform,
AB4, tight PCG tolerance, FFTW's estimated plans to keep the planning short) run for a few steps on 1 rank
x 1 thread, 1 rank x 2 threads and 2 ranks x 2 threads. Positions, velocities, stresslets and the thermo
output agree to round-off amplified by the PCG; the set-up line names the thread count, which is 1 when
OMP_NUM_THREADS is unset."""

import math
import os
import subprocess
import sys
import tempfile
import unittest

from lmptest import read_dump, run_lmp

SOURCE = os.environ.get("FCM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
N = 64
L = 2.0 * math.pi
A = (0.3 * L**3 * 3.0 / (4.0 * math.pi * N)) ** (1.0 / 3.0)    # phi = 0.3, a/dx 2.5 on 24^3
STEPS = 3

SCRIPT = f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
read_data suspension.data
variable fref equal 6.0*PI*{A!r}^2/100.0
pair_style fcm/lub 2.8 contact exp ${{fref}} 100
pair_coeff * *
neighbor 0.3 bin
fix shear all deform 1 xy erate 1.0 remap v
fix hydro all fcm mu 1.0 grid 24 24 24 tol 1e-9 integrator ab4 fft estimate
timestep 0.005
thermo_style custom step f_hydro[1] f_hydro[2] f_hydro[3] f_hydro[6] f_hydro[10]
thermo_modify format float %.17g
thermo 1
dump d all custom {STEPS} out.dump id x y z vx vy vz omegax omegay omegaz f_hydro[1] f_hydro[4]
dump_modify d format float %.17g sort id
run {STEPS}
"""


class Threads(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.data = os.path.join(tempfile.mkdtemp(prefix="fcmthreads-"), "suspension.data")
        subprocess.run([sys.executable, os.path.join(SOURCE, "tools", "make_suspension.py"), str(N), repr(A),
                        repr(L), cls.data, "--triclinic", "--gap", "0.02", "--seed", "12"],
                       check=True, capture_output=True)
        with open(cls.data) as fh:
            cls.files = {"suspension.data": fh.read()}

    def run_layout(self, nprocs, threads):
        # passive waiting: on a loaded machine (the tests run beside others) spinning threads wait for a
        # descheduled sibling at every parallel region; the results are the same either way
        env = {"OMP_NUM_THREADS": threads, "OMP_WAIT_POLICY": None if threads is None else "passive"}
        run = run_lmp(SCRIPT, nprocs=nprocs, files=self.files, env=env)
        shown = "1" if threads is None else threads
        self.assertIn(f"on {nprocs} rank(s) (z-slabs) x {shown} thread(s)", run.log)
        return run

    def test_thread_and_rank_counts_change_only_round_off(self):
        # 2 x 2 covers 2 ranks and ranks x threads at once (3 runs keep the test short)
        runs = {layout: self.run_layout(*layout) for layout in ((1, None), (1, 2), (2, 2))}
        reference = runs[(1, None)]
        thermo_ref = reference.thermo()
        dump_ref = read_dump(reference.path("out.dump"))
        self.assertEqual(len(thermo_ref), STEPS + 1)
        self.assertGreater(thermo_ref[-1]["f_hydro[10]"], 20)    # lubricated pairs in the solve
        vscale = max(abs(a[k]) for a in dump_ref for k in ("vx", "vy", "vz"))
        sscale = max(abs(a[k]) for a in dump_ref for k in ("f_hydro[1]", "f_hydro[4]"))
        for layout, run in runs.items():
            if run is reference:
                continue
            thermo, dump = run.thermo(), read_dump(run.path("out.dump"))
            iterations = [row["f_hydro[1]"] for row in thermo]
            # a last-bit difference may move one solve across the tolerance by an iteration
            for it, it_ref in zip(iterations, (row["f_hydro[1]"] for row in thermo_ref)):
                self.assertLessEqual(abs(it - it_ref), 1, f"{layout}: iterations {iterations}")
            dx = max(abs(a[k] - b[k]) for a, b in zip(dump, dump_ref) for k in ("x", "y", "z"))
            dv = max(abs(a[k] - b[k]) for a, b in zip(dump, dump_ref)
                     for k in ("vx", "vy", "vz", "omegax", "omegay", "omegaz")) / vscale
            ds = max(abs(a[k] - b[k]) for a, b in zip(dump, dump_ref) for k in ("f_hydro[1]", "f_hydro[4]"))
            ds /= sscale
            stress = max(abs(a["f_hydro[6]"] - b["f_hydro[6]"]) for a, b in zip(thermo, thermo_ref))
            stress /= max(abs(b["f_hydro[6]"]) for b in thermo_ref)
            print(f"{layout[0]} rank(s) x {layout[1] or 1} thread(s) against 1 x 1 after {STEPS} steps: "
                  f"|dx| {dx:.1e}, velocities {dv:.1e}, stresslets {ds:.1e}, bulk stress xy {stress:.1e} "
                  f"(relative)")
            self.assertLess(dx, 1e-9 * A)
            self.assertLess(dv, 1e-8)
            self.assertLess(ds, 1e-8)
            self.assertLess(stress, 1e-8)


if __name__ == "__main__":
    unittest.main()
