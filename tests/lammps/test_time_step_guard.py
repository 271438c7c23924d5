"""fix fcm's time-step guard (fcm::stiffest_gap, doc/stability.md section 4).

Two lubricated spheres pressed together by P = 500 mu a^2 / time and held apart by the exponential contact
of eq. 76 at the paper's F_ref and tau settle where the contact balances the push, F_c(eps*) = P, i.e.
eps* = ln(1 + F_ref tau / P) / tau (the spheres come to rest, so the forces balance exactly). There the gap
mode decays at lambda k / a = 2 eps* k / (3 pi mu a^2), about 108 per time unit, so dt = 5e-3 lies beyond
the stability interval of Adams-Bashforth 4 (0.3 / 108 = 2.8e-3) but inside Euler's. With the guard the
run must settle on eps* with lowered orders and no overlap; without it the same run must not (and warn)."""

import math
import os
import unittest

from lmptest import run_lmp

FREF, TAU, PUSH, DT = 0.06 * math.pi, 100.0, 500.0, 5e-3
EPS_STAR = math.log(1.0 + FREF * TAU / PUSH) / TAU


def pressed_pair(guard, steps=150, eps0=0.02, box=10.0):
    x1, x2 = 0.5 * box - 0.5 * (2.0 + eps0), 0.5 * box + 0.5 * (2.0 + eps0)
    return f"""units lj
atom_style sphere
atom_modify map array
boundary p p p
region box block 0 {box} 0 {box} 0 {box}
create_box 1 box
create_atoms 1 single {x1!r} {0.5 * box} {0.5 * box}
create_atoms 1 single {x2!r} {0.5 * box} {0.5 * box}
set atom * diameter 2.0
group one id 1
group two id 2
pair_style fcm/lub 2.8 contact exp {FREF!r} {TAU}
pair_coeff * *
compute cp all pair fcm/lub
fix push1 one addforce {PUSH} 0.0 0.0
fix push2 two addforce {-PUSH} 0.0 0.0
fix hydro all fcm mu 1.0 grid 30 30 30 tol 1e-10 integrator ab4 guard {guard}
timestep {DT}
thermo_style custom step c_cp[3] c_cp[1] f_hydro[17] f_hydro[18]
thermo_modify norm no format float %.17g
thermo 1
run {steps}
"""


class TimeStepGuard(unittest.TestCase):
    def test_guarded_pair_settles_on_the_contact_balance(self):
        rows = run_lmp(pressed_pair("yes")).thermo()
        self.assertEqual(max(r["c_cp[1]"] for r in rows), 0.0)    # never an overlap
        self.assertLess(min(r["f_hydro[18]"] for r in rows), 4)    # the guard lowered the order
        self.assertTrue(all(r["f_hydro[17]"] < 2.0 for r in rows))    # within Euler's interval
        self.assertAlmostEqual(rows[-1]["c_cp[3]"] / EPS_STAR, 1.0, delta=1e-3)
        # the stiffness number at rest is the gap mode's rate, lambda k dt with k = -dF/deps of eq. 76
        x = TAU * EPS_STAR
        k = FREF * TAU * TAU * math.exp(x) / math.expm1(x) ** 2
        rate = 2.0 * EPS_STAR * k / (3.0 * math.pi)
        self.assertAlmostEqual(rows[-1]["f_hydro[17]"] / (rate * DT), 1.0, delta=0.02)

    def test_unguarded_pair_does_not_settle_and_is_warned_about(self):
        run = run_lmp(pressed_pair("no"), check=False)
        self.assertIn("fix fcm guard yes", run.log)
        rows = run.thermo()
        settled = run.returncode == 0 and rows and abs(rows[-1]["c_cp[3]"] / EPS_STAR - 1.0) < 1e-2 \
            and max(r["c_cp[1]"] for r in rows) == 0.0
        self.assertFalse(settled)


if __name__ == "__main__":
    unittest.main()
