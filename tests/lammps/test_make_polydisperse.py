"""tools/make_polydisperse.py: the data file it writes, checked here by brute force (counts, radii,
types, every pair's surface gap against gap x a_mean with the minimum image, the volume fraction), read
by LAMMPS and solved by fix fcm with lubrication tables for both sizes; bad species are refused."""

import itertools
import math
import os
import subprocess
import sys
import tempfile
import unittest

from lmptest import run_lmp

SOURCE = os.environ.get("FCM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TOOL = os.path.join(SOURCE, "tools", "make_polydisperse.py")


def read_atoms(path):
    with open(path) as fh:
        lines = fh.read().splitlines()
    k = lines.index("Atoms # sphere")
    return [tuple(float(w) for w in line.split()) for line in lines[k + 2:] if line.strip()]


class MakePolydisperse(unittest.TestCase):
    def test_packing_and_lammps_reads_it(self):
        work = tempfile.mkdtemp(prefix="fcmpoly-")
        path = os.path.join(work, "bi.data")
        out = subprocess.run([sys.executable, TOOL, "12", path, "60:1.0", "10:2.0", "--gap", "0.02",
                              "--triclinic", "--seed", "4"], capture_output=True, text=True, timeout=120)
        self.assertEqual(out.returncode, 0, out.stderr)
        atoms = read_atoms(path)
        self.assertEqual(len(atoms), 70)
        by_type = {t: [a for a in atoms if a[1] == t] for t in (1, 2)}
        self.assertEqual(len(by_type[1]), 60)
        self.assertEqual(len(by_type[2]), 10)
        self.assertTrue(all(a[2] == 2.0 for a in by_type[1]) and all(a[2] == 4.0 for a in by_type[2]))
        l, worst = 12.0, math.inf
        for p, q in itertools.combinations(atoms, 2):
            d = [((p[4 + c] - q[4 + c] + l / 2) % l) - l / 2 for c in range(3)]
            r = math.sqrt(sum(x * x for x in d))
            a1, a2 = p[2] / 2, q[2] / 2
            worst = min(worst, (r - a1 - a2) / (0.5 * (a1 + a2)))
        self.assertGreaterEqual(worst, 0.02 - 1e-9)
        phi = (60 * 4 / 3 * math.pi + 10 * 4 / 3 * math.pi * 8) / l**3
        self.assertIn(f"phi {phi:.4f}", out.stdout)
        # LAMMPS reads it; fix fcm solves it with the tables for the size ratios 1, 2 and 1/2
        script = f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
read_data {path}
pair_style fcm/lub 2.8 resistance fcm_resistance_ratio2.table
pair_coeff * *
fix push all addforce 0 0 1
fix hydro all fcm mu 1.0 grid 36 36 36 tol 1e-6
thermo_style custom step atoms f_hydro[1] f_hydro[10]
run 0
"""
        run = run_lmp(script)
        row = run.thermo()[0]
        self.assertEqual(row["Atoms"], 70)
        self.assertGreater(row["f_hydro[1]"], 0)    # the coupled PCG ran

    def test_bad_species(self):
        for bad, says in (("10", "COUNT:RADIUS"), ("x:1", "COUNT:RADIUS"), ("10:0", "radius positive"),
                          ("5:nan", "radius positive"), ("-1:1.0", "required: species")):
            out = subprocess.run([sys.executable, TOOL, "10", os.devnull, bad], capture_output=True, text=True,
                                 timeout=60)
            self.assertNotEqual(out.returncode, 0, bad)
            self.assertIn(says, out.stderr, bad)
        out = subprocess.run([sys.executable, TOOL, "6", os.devnull, "200:1.0"], capture_output=True, text=True,
                             timeout=120)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("too dense for random sequential addition", out.stderr)


if __name__ == "__main__":
    unittest.main()
