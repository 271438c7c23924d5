"""fix fcm through LAMMPS's Python module (examples/python_driver, run by build/lmp-python): the fix's
outputs read as numpy arrays against Hasimoto's periodic drag and the dilute stresslet with the simple
cubic lattice's O(phi) image correction (the lattice sum of test_sc_lattice)."""

import math
import os
import re
import subprocess
import unittest

from test_sc_lattice import lattice_sum_coefficients

SOURCE = os.environ.get("FCM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
PYTHON = os.environ.get("FCM_PYTHON", "")


class PythonDriver(unittest.TestCase):
    def test_settle_and_strain_from_python(self):
        if not PYTHON:
            raise unittest.SkipTest("FCM_PYTHON is not set: run through ctest --test-dir build")
        script = os.path.join(SOURCE, "examples", "python_driver", "settle.py")
        proc = subprocess.run([PYTHON, script], capture_output=True, text=True, timeout=120)
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
        settle = re.search(r"FCM_RESULT settling vz (\S+) hasimoto (\S+)", proc.stdout)
        strain = re.search(r"FCM_RESULT strain S_xx (\S+) S_yy (\S+) dilute (\S+) bulk_xx (\S+) volume (\S+)",
                           proc.stdout)
        self.assertTrue(settle and strain, proc.stdout + proc.stderr)
        vz, hasimoto = float(settle.group(1)), float(settle.group(2))
        # Hasimoto's series to (a/L)^6 at a/L = 0.1, a/dx = 3.2: FCM within 5e-4 (measured -2.2e-4)
        self.assertAlmostEqual(vz / hasimoto, 1.0, delta=5e-4)
        sxx, syy, dilute, bulk, volume = (float(strain.group(k)) for k in range(1, 6))
        # one sphere in a periodic cube is a simple cubic lattice: S = (20/3) pi mu a^3 E (1 + c_a phi)
        # for E = diag(e, -e, 0), remainder O(phi^(5/3)) (test_sc_lattice); phi = 4.2e-3
        phi = 4.0 / 3.0 * math.pi / volume
        c_a, _ = lattice_sum_coefficients()
        self.assertAlmostEqual(sxx / (dilute * (1.0 + c_a * phi)), 1.0, delta=5.0 * phi ** (5.0 / 3.0))
        self.assertAlmostEqual(syy, -sxx, delta=1e-9 * abs(sxx))
        self.assertAlmostEqual(bulk, sxx / volume, delta=1e-12 * abs(sxx))    # eq. 78


if __name__ == "__main__":
    unittest.main()
