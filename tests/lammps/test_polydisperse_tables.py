"""Polydisperse runs need no hand-made table (issue 13, item 10): pair fcm/lub takes the FCM resistance
functions of the size ratios present from its table file and generates the others at set-up (or when a
near pair first has one), logging which ratio came from where with its fit residual. Velocities of
bidisperse (1.4) and tridisperse runs on 1, 2 and 3 ranks equal, to round-off, those of the same runs
given a table concatenated by hand from the paper's file and tools/fcm_resistance_table's output."""

import os
import re
import subprocess
import unittest

from lmptest import LMP, run_lmp, read_dump

SOURCE = os.environ.get("FCM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TOOL = os.path.join(os.path.dirname(LMP), "tools", "fcm_resistance_table") if LMP else ""


def scene(radii, table=None, extra=""):
    """Spheres of the given radii in a row and a second row, gaps of about 0.1 a, pushed; one solve."""
    lines = ["units lj", "atom_style sphere", "atom_modify map array", "boundary p p p",
             "region box block 0 24 0 24 0 24", "create_box 1 box"]
    x = 4.0
    for k, a in enumerate(radii):
        prev = radii[k - 1] if k else a
        x += (prev + a) * 1.05 if k else 0.0
        y = 12.0 + (0.3 if k % 2 else -0.3)
        lines += [f"create_atoms 1 single {x} {y} 12", f"set atom {k + 1} diameter {2 * a}"]
    res = f" resistance {table}" if table else ""
    lines += [f"pair_style fcm/lub 2.8{res}", "pair_coeff * *",
              "variable fx atom 0.1*(id%3-1)", "variable fy atom 0.05*(id%2)",
              "fix push all addforce v_fx v_fy 0.02",
              "fix hydro all fcm mu 1 grid 48 48 48 tol 1e-11",
              "dump d all custom 1 v.dump id vx vy vz omegax omegay omegaz",
              "dump_modify d format float %.17g", extra + "run 0"]
    return "\n".join(lines) + "\n"


def velocities(run):
    rows = sorted(read_dump(run.path("v.dump")), key=lambda r: r["id"])
    return [[r[k] for k in ("vx", "vy", "vz", "omegax", "omegay", "omegaz")] for r in rows]


def hand_table(ratios):
    """The paper's equal-sphere file followed by the generator's output for each ratio, every digit."""
    with open(os.path.join(SOURCE, "potentials", "fcm_resistance_equal.table")) as fh:
        text = fh.read()
    for lam in ratios:
        out = subprocess.run([TOOL, repr(lam), "--digits", "20"], capture_output=True, text=True, check=True)
        text += out.stdout
    return text


class PolydisperseTables(unittest.TestCase):
    def compare(self, radii, ratios, ranks):
        if not LMP:
            raise unittest.SkipTest("FCM_LMP is not set: run through ctest --test-dir build")
        table = hand_table(ratios)
        for np in ranks:
            auto = run_lmp(scene(radii), nprocs=np)
            hand = run_lmp(scene(radii, "hand.table"), nprocs=np, files={"hand.table": table})
            self.assertIn("from fcm_resistance_equal.table: 1; generated", auto.log)
            for lam in ratios:
                self.assertRegex(auto.log, rf"generated \(fit residual max \|fit - FCM\|, acceptance 2e-03\): "
                                 rf".*\b{re.escape(repr(lam))} \(\d\.\d\de-0[34] [XYZ]\d\d[A-Z]\)")
            self.assertNotIn("WARNING", auto.log)
            self.assertIn("from hand.table: 1, " + ", ".join(repr(r) for r in ratios) + "\n", hand.log)
            self.assertNotIn("generated (fit", hand.log)
            va, vh = velocities(auto), velocities(hand)
            scale = max(abs(c) for row in vh for c in row)
            worst = max(abs(a - b) for ra, rh in zip(va, vh) for a, b in zip(ra, rh))
            self.assertLess(worst, 1e-12 * scale, f"{np} ranks")
            # the near pairs are lubricated: the velocities differ from a run without lubrication
            dry = run_lmp(scene(radii).replace("pair_style fcm/lub 2.8", "pair_style fcm/lub 2.8 lubrication no"),
                          nprocs=np)
            self.assertGreater(max(abs(a - b) for ra, rd in zip(va, velocities(dry)) for a, b in zip(ra, rd)),
                               1e-3 * scale)

    def test_bidisperse_ratio_1_4(self):
        self.compare([1.0, 1.4, 1.0, 1.4, 1.4], [1.4], ranks=(1, 2))

    def test_tridisperse(self):
        # radii 1, 1.4, 2.1: ratios 1.4, 1.5 and 2.1; on 3 ranks most subdomains hold some sizes only
        self.compare([1.0, 1.4, 2.1, 1.0, 2.1, 1.4], [1.4, 2.1, 1.5], ranks=(1, 2, 3))

    def test_ratio_set_in_a_later_run(self):
        # equal spheres first; a diameter set between runs brings ratio 1.4 at the next run's set-up
        script = scene([1.0, 1.0, 1.0]) + "set atom 2 diameter 2.8\nrun 0\n"
        for np in (1, 2):
            log = run_lmp(script, nprocs=np).log
            first, second = log.split("set atom 2 diameter 2.8")[:2]
            self.assertIn("for the size ratios of the radii present: from fcm_resistance_equal.table: 1\n", first)
            self.assertNotIn("generated (fit", first)
            self.assertRegex(second, r"radii present: generated \(fit residual .*\): 1\.4 \(1\.12e-03 X12A\)")

    def test_continuous_polydispersity(self):
        # 12 distinct radii: more ratios than set up at init, so each near pair's ratio is generated at
        # the solve that first meets it, the same on every rank
        radii = [0.6 + 0.03 * k for k in range(12)]
        runs = [run_lmp(scene(radii), nprocs=np) for np in (1, 2)]
        for run in runs:
            self.assertIn("Pair fcm/lub: 12 distinct radii", run.log)
            m = re.search(r"Fix fcm: FCM resistance functions \(eq. 45\) for the near pairs' new size ratios at "
                          r"step 0: generated .*: (\d+) ratios from", run.log)
            self.assertTrue(m, run.log[-3000:])
            self.assertGreater(int(m.group(1)), 8)
        va, vb = (velocities(r) for r in runs)
        scale = max(abs(c) for row in va for c in row)
        self.assertLess(max(abs(a - b) for ra, rb in zip(va, vb) for a, b in zip(ra, rb)), 1e-9 * scale)


if __name__ == "__main__":
    unittest.main()
