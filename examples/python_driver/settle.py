"""fix fcm driven from Python through LAMMPS's own module (build/lmp-python settle.py): one sphere
settling in a periodic cube, then the same sphere in a pure strain; the fix's outputs are read as numpy
arrays and compared with Hasimoto's periodic drag and the dilute stresslet (20/3) pi mu a^3 E (eq. 34).

Run as `build/lmp-python examples/python_driver/settle.py [nprocs-independent]`; prints one FCM_RESULT line
per check."""

import math
import os

from lammps import LMP_STYLE_ATOM, LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY, LMP_TYPE_VECTOR, lammps

L, A, MU, F = 10.0, 1.0, 1.0, 1.0
SETUP = f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
region box block 0 {L} 0 {L} 0 {L}
create_box 1 box
create_atoms 1 single 5.0 5.0 5.0
set atom 1 diameter {2 * A}
"""


def solve(lmp, fix_args, force):
    lmp.commands_string(SETUP)
    lmp.command(f"fix push all addforce 0 0 {force}")
    lmp.command(f"fix hydro all fcm mu {MU} grid 32 32 32 tol 1e-10 {fix_args}")
    lmp.command("run 0")
    v = lmp.numpy.extract_atom("v")                                            # (nlocal, 3)
    stress = lmp.numpy.extract_fix("hydro", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)    # (nlocal, 6)
    vector = [lmp.extract_fix("hydro", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, i) for i in range(10)]
    return v.copy(), stress.copy(), vector


def main():
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    lmp.command(f"plugin load {os.environ.get('FCM_PLUGIN', 'fcmplugin.so')}")
    v, _, vector = solve(lmp, "", F)
    c = A / L
    hasimoto = F / (6 * math.pi * MU * A) * (1 - 2.837297 * c + 4.18879 * c**3 - 27.36 * c**6)
    print(f"FCM_RESULT settling vz {v[0, 2]:.10g} hasimoto {hasimoto:.10g} iterations {vector[0]:g}")
    lmp.command("clear")
    lmp.command(f"plugin load {os.environ.get('FCM_PLUGIN', 'fcmplugin.so')}")
    e = 0.1    # u = (e x, -e y, 0): E_xx = e, E_yy = -e
    _, stress, vector = solve(lmp, f"flow {e} 0 0 0 {-e} 0 0 0 0", 0.0)
    dilute = 20.0 / 3.0 * math.pi * MU * A**3 * e
    print(f"FCM_RESULT strain S_xx {stress[0, 0]:.10g} S_yy {stress[0, 1]:.10g} dilute {dilute:.10g} "
          f"bulk_xx {vector[2]:.10g} volume {L**3:g}")
    lmp.close()


if __name__ == "__main__":
    main()
