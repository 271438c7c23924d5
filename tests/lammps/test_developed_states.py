"""The committed developed states (bench/sheared/developed_phi<phi>.data, issue 12 item 4) are what the
DESIGN says: the seed's Table 6 suspensions (N, a, box 2 pi) with no overlapping pair and a smallest
reduced gap eps_min <= 2e-3, read back by LAMMPS and measured by pair fcm/lub's gap monitor."""

import math
import os
import unittest

from lmptest import run_lmp

SOURCE = os.environ.get("FCM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
STATES = {"0.3": (4337, 0.16), "0.4": (1458, 0.2532)}


def monitor_script(path):
    return f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
read_data {path}
pair_style fcm/lub 2.8 contact none lubrication no
pair_coeff * *
compute cp all pair fcm/lub
thermo_style custom step atoms lx ly lz xy c_cp[1] c_cp[3]
thermo_modify norm no format float %.17g
run 0
"""


class DevelopedStates(unittest.TestCase):
    def test_states_are_the_seed_suspensions_with_small_gaps(self):
        for phi, (n, a) in STATES.items():
            path = os.path.join(SOURCE, "bench", "sheared", f"developed_phi{phi}.data")
            row = run_lmp(monitor_script(path)).thermo()[-1]
            self.assertEqual(row["Atoms"], n, phi)
            volume = row["Lx"] * row["Ly"] * row["Lz"]
            for edge in ("Lx", "Ly", "Lz"):
                self.assertAlmostEqual(row[edge], 2.0 * math.pi, delta=1e-12, msg=phi)
            self.assertAlmostEqual(n * 4.0 / 3.0 * math.pi * a**3 / volume, float(phi), delta=1e-3, msg=phi)
            self.assertEqual(row["c_cp[1]"], 0.0, phi)    # no overlapping pair
            self.assertGreater(row["c_cp[3]"], 0.0, phi)
            self.assertLessEqual(row["c_cp[3]"], 2e-3, phi)


if __name__ == "__main__":
    unittest.main()
