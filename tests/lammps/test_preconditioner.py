"""fix fcm's precondition keyword: the pairwise preconditioner (pairwise_preconditioner.h) against
eq. 47's on a dense cluster in shear.

A 3 x 3 x 3 cubic cluster of unit spheres at gaps eps ~ 0.04 (each sphere in three to six strongly
lubricated pairs) in simple shear, solved to tol 1e-9 with either preconditioner: the two solve the same
system, so the velocities and the stress must agree to the tolerance, while the pairwise one must need
fewer iterations. A bad value must be refused with the values to use."""

import random
import unittest

from lmptest import error_message, read_dump, run_lmp


def cluster_script(precondition, tol="1e-9", box=12.0, steps=2):
    rng = random.Random(7)
    atoms = []
    for k in range(27):
        at = (k % 3, (k // 3) % 3, k // 9)
        atoms.append([3.0 + 2.04 * c + 0.006 * rng.uniform(-1.0, 1.0) for c in at])
    creates = "\n".join(f"create_atoms 1 single {x!r} {y!r} {z!r}" for x, y, z in atoms)
    return f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
region box block 0 {box} 0 {box} 0 {box}
create_box 1 box
{creates}
set atom * diameter 2.0
pair_style fcm/lub 2.8 contact exp 0.01885 100
pair_coeff * *
fix hydro all fcm mu 1.0 grid 32 32 32 tol {tol} integrator euler flow 0 1 0 0 0 0 0 0 0 precondition {precondition}
timestep 1e-3
dump d all custom {steps} dump.atoms id vx vy vz omegax omegay omegaz
dump_modify d sort id format float %.17g
thermo_style custom step f_hydro[1] f_hydro[14]
thermo_modify norm no format float %.17g
thermo 1
run {steps}
"""


class Preconditioner(unittest.TestCase):
    def test_pairwise_solves_as_eq47_in_fewer_iterations(self):
        runs = {pc: run_lmp(cluster_script(pc)) for pc in ("lubrication", "pairwise")}
        self.assertIn("preconditioner eq. 47", runs["lubrication"].log)
        self.assertIn("preconditioner pairwise", runs["pairwise"].log)
        rows = {pc: run.thermo() for pc, run in runs.items()}
        atoms = {pc: read_dump(run.path("dump.atoms")) for pc, run in runs.items()}
        scale = max(abs(a[c]) for a in atoms["lubrication"] for c in ("vx", "vy", "vz"))
        for a, b in zip(atoms["lubrication"], atoms["pairwise"]):
            for c in ("vx", "vy", "vz", "omegax", "omegay", "omegaz"):
                self.assertAlmostEqual(a[c], b[c], delta=1e-6 * scale)
        for ra, rb in zip(rows["lubrication"][1:], rows["pairwise"][1:]):
            self.assertAlmostEqual(ra["f_hydro[14]"], rb["f_hydro[14]"], delta=1e-6 * abs(ra["f_hydro[14]"]))
            self.assertLess(rb["f_hydro[1]"], ra["f_hydro[1]"])

    def test_unknown_value_is_refused(self):
        run = run_lmp(cluster_script("jacobi"), check=False)
        self.assertNotEqual(run.returncode, 0)
        self.assertIn("use pairwise or lubrication", error_message(run.log))


if __name__ == "__main__":
    unittest.main()
