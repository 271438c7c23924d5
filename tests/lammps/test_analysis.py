"""tools/fcm_analysis.py (eq. 78-84): diffusivities from a synthetic dump with a known answer, and a real
sheared run read by MDAnalysis unchanged.

Standard library only: the tool runs under /usr/bin/python3 (numpy, matplotlib, MDAnalysis) as a subprocess;
the tests skip when that interpreter or MDAnalysis is missing."""

import math
import os
import random
import re
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lmptest import run_lmp  # noqa: E402

SOURCE = os.environ.get("FCM_SOURCE_DIR", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
TOOL = os.path.join(SOURCE, "tools", "fcm_analysis.py")
PY = "/usr/bin/python3"
COLUMNS = ("id type radius x y z xu yu zu vx vy vz omegax omegay omegaz "
           "f_hydro[1] f_hydro[2] f_hydro[3] f_hydro[4] f_hydro[5] f_hydro[6]")


def need_tool():
    if not os.path.exists(PY):
        raise unittest.SkipTest(f"{PY} missing (Debian python3 with numpy, matplotlib, MDAnalysis)")
    probe = subprocess.run([PY, "-c", "import numpy, matplotlib, MDAnalysis"], capture_output=True, text=True)
    if probe.returncode != 0:
        raise unittest.SkipTest(f"{PY} lacks numpy/matplotlib/MDAnalysis (apt-get install python3-mdanalysis): "
                                + probe.stderr.strip().splitlines()[-1])


def run_tool(args, cwd):
    proc = subprocess.run([PY, TOOL] + args, cwd=cwd, capture_output=True, text=True, timeout=120)
    if proc.returncode != 0:
        raise AssertionError(f"fcm_analysis.py failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}")
    return proc.stdout


def parse_stats(out):
    """{component: dict(D_vacf, D_msd, v2, T_L)} from the tool's D_ lines."""
    stats = {}
    for name in ("y", "z"):
        m = re.search(rf"^D_{name}\s+VACF\s+(\S+)\s+MSD\s+(\S+)\s+\(<V_{name}\^2>\s+(\S+),\s+T_L\s+([^)\s]+)\)",
                      out, re.M)
        stats[name] = dict(zip(("D_vacf", "D_msd", "v2", "T_L"), map(float, m.groups())))
    return stats


def estimate(frames, h):
    """The estimators of eq. 79-84 as the tool's docstring states them, written out here with the standard
    library: frames is a list of per-frame lists of (y, z, vy, vz) (unwrapped positions). Per component:
    V less its mean over the run; rho(k) = <V(t) V(t+k)> / <V^2> over particles and origins; T_L = trapezoid
    of rho up to tc; D_vacf = <V^2> T_L; D_msd = half the least-squares slope of MSD(tau) over [t1, t2];
    lags up to half the run, t1 = tc = 0.2 and t2 = 1.0 of that window."""
    nf, n = len(frames), len(frames[0])
    max_lag = (nf - 1) // 2
    kc = max(1, int(round(0.2 * max_lag)))
    out = {}
    for name, ip, iv in (("y", 0, 2), ("z", 1, 3)):
        mean = sum(row[iv] for fr in frames for row in fr) / (nf * n)
        v = [[row[iv] - mean for row in fr] for fr in frames]
        c = []
        for k in range(kc + 1):
            c.append(sum(a * b for f in range(nf - k) for a, b in zip(v[f], v[f + k])) / ((nf - k) * n))
        rho = [ck / c[0] for ck in c]
        t_l = h * (sum(rho) - 0.5 * (rho[0] + rho[-1]))
        taus, msds = [], []
        for k in range(kc, max_lag + 1):
            acc = 0.0
            for f in range(nf - k):
                acc += sum((a[ip] - b[ip]) ** 2 for a, b in zip(frames[f + k], frames[f]))
            taus.append(k * h)
            msds.append(acc / ((nf - k) * n))
        tm, mm = sum(taus) / len(taus), sum(msds) / len(msds)
        slope = (sum((t - tm) * (m - mm) for t, m in zip(taus, msds)) / sum((t - tm) ** 2 for t in taus))
        out[name] = dict(D_vacf=c[0] * t_l, D_msd=slope / 2.0, v2=c[0], T_L=t_l)
    return out


def read_frames(path):
    """(y, z, vy, vz) rows of every frame of a LAMMPS text dump, read here (not by MDAnalysis)."""
    frames = []
    with open(path) as fh:
        snaps = fh.read().split("ITEM: TIMESTEP")[1:]
    for snap in snaps:
        lines = snap.splitlines()
        k = next(i for i, w in enumerate(lines) if w.startswith("ITEM: ATOMS"))
        cols = lines[k].split()[2:]
        rows = [dict(zip(cols, map(float, r.split()))) for r in lines[k + 1:] if r.strip()]
        rows.sort(key=lambda r: r["id"])
        frames.append([(r["yu"], r["zu"], r["vy"], r["vz"]) for r in rows])
    return frames


def parse_d(out):
    d = {}
    for name in ("y", "z"):
        m = re.search(rf"^D_{name}\s+VACF\s+(\S+)\s+MSD\s+(\S+)", out, re.M)
        d[name] = (float(m.group(1)), float(m.group(2)))
    return d


# Ornstein-Uhlenbeck velocity sampled every h, exactly (V' = r V + sqrt(v2 (1 - r^2)) xi, r = exp(-h/T)),
# positions Y' = Y + V h (so V = displacement / h, as LAMMPS's Euler step writes them). For this sampled
# process both estimators converge to D = h v2 (1/2 + sum_k r^k) = v2 (h/2) coth(h/2T), = v2 T (1 + h^2/12T^2).
V2, T, H, NP, NF, BOX = 1.0, 1.0, 0.25, 200, 1001, 20.0
D_TRUE = V2 * (H / 2.0) / math.tanh(H / (2.0 * T))
# Statistical error of one estimate (per component; seed-to-seed sd over 16 seeds x 2 components with this
# N = 200, run length 250 T and the tool's default windows: T_L integral to 25 T, MSD fit over 25-125 T):
# VACF 4.2%, MSD 7.9%, means 0.995 and 0.995 of D_TRUE (no bias). Tolerance: 4 sd.
TOL_VACF, TOL_MSD = 0.17, 0.32


def write_synthetic(path, seed=12345, np_=NP, nf=NF):
    NP, NF = np_, nf
    rng = random.Random(seed)
    r = math.exp(-H / T)
    s = math.sqrt(V2 * (1.0 - r * r))
    sd = math.sqrt(V2)
    pos = [[rng.uniform(0, BOX) for _ in range(3)] for _ in range(NP)]
    vel = [[0.0] + [rng.gauss(0.0, sd) for _ in range(2)] for _ in range(NP)]
    with open(path, "w") as fh:
        for f in range(NF):
            fh.write(f"ITEM: TIMESTEP\n{f}\nITEM: NUMBER OF ATOMS\n{NP}\n"
                     f"ITEM: BOX BOUNDS pp pp pp\n0 {BOX}\n0 {BOX}\n0 {BOX}\nITEM: ATOMS {COLUMNS}\n")
            rows = []
            for k in range(NP):
                p, v = pos[k], vel[k]
                w = [c % BOX for c in p]
                rows.append(f"{k + 1} 1 0.5 {w[0]:.6f} {w[1]:.6f} {w[2]:.6f} {p[0]:.6f} {p[1]:.6f} {p[2]:.6f} "
                            f"0 {v[1]:.6f} {v[2]:.6f} 0 0 0 0 0 0 0 0 0\n")
            fh.write("".join(rows))
            for k in range(NP):
                p, v = pos[k], vel[k]
                for i in (1, 2):
                    p[i] += v[i] * H
                    v[i] = r * v[i] + s * rng.gauss(0.0, 1.0)


class Synthetic(unittest.TestCase):
    def test_ou_diffusivity(self):
        need_tool()
        work = tempfile.mkdtemp(prefix="fcmana-")
        write_synthetic(os.path.join(work, "ou.dump"))
        out = run_tool(["ou.dump", "--dt", str(H), "--out", "ou"], work)
        print(out)
        d = parse_d(out)
        print(f"true D = {D_TRUE:.5f}")
        for name in ("y", "z"):
            d_vacf, d_msd = d[name]
            self.assertLess(abs(d_vacf / D_TRUE - 1.0), TOL_VACF, f"D_{name} from the VACF: {d_vacf}")
            self.assertLess(abs(d_msd / D_TRUE - 1.0), TOL_MSD, f"D_{name} from the MSD: {d_msd}")
        self.assertIn("a 0.5", out)   # radius column read
        # the numbers behind the figures: <V^2> -> V2 (4 sd of the sample variance of this OU run: the
        # V^2 correlation r^(2k) gives sd^2 = 2 V2^2 coth(h/T) / (NF NP), sd 0.64 %: bound 3 %), and the
        # integral T_L -> the trapezoid of exp(-t/T) on the h grid, D_TRUE / V2 (statistical error as D_VACF)
        stats = parse_stats(out)
        for name in ("y", "z"):
            self.assertLess(abs(stats[name]["v2"] / V2 - 1.0), 0.03, f"<V_{name}^2>: {stats[name]['v2']}")
            self.assertLess(abs(stats[name]["T_L"] / (D_TRUE / V2) - 1.0), TOL_VACF, f"T_L{name}")
            self.assertAlmostEqual(stats[name]["D_vacf"], stats[name]["v2"] * stats[name]["T_L"],
                                   delta=1e-5 * stats[name]["D_vacf"])
        for png in ("ou_vacf.png", "ou_msd.png", "ou_gxy.png"):
            self.assertGreater(os.path.getsize(os.path.join(work, png)), 1000)

    def test_estimators_against_a_second_implementation(self):
        # a small OU trajectory (20 spheres, 201 frames): the tool (MDAnalysis reader, numpy) against the
        # estimators written out in this file on the same dump, read here. Differences: float32 storage in
        # MDAnalysis (1e-7 relative of positions up to 1e2: 1e-5 absolute, MSD of order 10) and 6 printed
        # digits: bound 1e-4 relative.
        need_tool()
        work = tempfile.mkdtemp(prefix="fcmana-")
        path = os.path.join(work, "small.dump")
        write_synthetic(path, seed=99, np_=20, nf=201)
        out = run_tool(["small.dump", "--dt", str(H), "--out", "small"], work)
        got, want = parse_stats(out), estimate(read_frames(path), H)
        for name in ("y", "z"):
            for key in ("v2", "T_L", "D_vacf", "D_msd"):
                print(f"{key}_{name}: tool {got[name][key]:.6g}, written out here {want[name][key]:.6g}")
                self.assertAlmostEqual(got[name][key] / want[name][key], 1.0, delta=1e-4, msg=f"{key}_{name}")

    def test_one_type_of_two(self):
        # 20 OU spheres of type 1 (radius 0.5) and 10 of type 2 (radius 2) that never move: --type 1 gives the
        # estimators written out here on the type-1 frames alone, --type 2 exactly zero, and the radius is
        # the type's own
        need_tool()
        work = tempfile.mkdtemp(prefix="fcmana-")
        path = os.path.join(work, "two.dump")
        write_synthetic(path, seed=5, np_=20, nf=101)
        with open(path) as fh:
            snaps = fh.read().split("ITEM: TIMESTEP")[1:]
        still = "".join(f"{21 + k} 2 2.0 {k:.1f} 1.0 1.0 {k:.1f} 1.0 1.0 0 0 0 0 0 0 0 0 0 0 0 0\n" for k in range(10))
        with open(path, "w") as fh:
            for snap in snaps:
                fh.write("ITEM: TIMESTEP" + snap.replace("NUMBER OF ATOMS\n20\n", "NUMBER OF ATOMS\n30\n") + still)
        one = run_tool(["two.dump", "--dt", str(H), "--out", "one", "--type", "1"], work)
        frames = [[row for row in fr[:20]] for fr in read_frames(path)]
        want = estimate(frames, H)
        got = parse_stats(one)
        for name in ("y", "z"):
            for key in ("v2", "D_vacf", "D_msd"):
                self.assertAlmostEqual(got[name][key] / want[name][key], 1.0, delta=1e-4, msg=f"{key}_{name}")
        self.assertIn("atoms 20", one)
        self.assertIn("a 0.5", one)
        two = run_tool(["two.dump", "--dt", str(H), "--out", "two", "--type", "2"], work)
        self.assertIn("atoms 10", two)
        self.assertIn("a 2", two)
        for name in ("y", "z"):
            self.assertEqual(parse_d(two)[name], (0.0, 0.0))


def estimate_parts(parts, h, max_lag):
    """The same estimators over the parts of one run (lists of frames, a part's last frame repeated as the
    next one's first, as a continuation from a restart file writes it): pairs of frames within a part only,
    V less its mean over every frame of every part, the tool's default windows on lags up to max_lag."""
    kc = max(1, int(round(0.2 * max_lag)))
    n = len(parts[0][0])
    out = {}
    for name, ip, iv in (("y", 0, 2), ("z", 1, 3)):
        vals = [row[iv] for frames in parts for fr in frames for row in fr]
        mean = sum(vals) / len(vals)
        c, msds = [], []
        for k in range(max_lag + 1):
            acc_v = acc_m = 0.0
            count = 0
            for frames in parts:
                for f in range(len(frames) - k):
                    acc_v += sum((a[iv] - mean) * (b[iv] - mean) for a, b in zip(frames[f], frames[f + k]))
                    acc_m += sum((a[ip] - b[ip]) ** 2 for a, b in zip(frames[f + k], frames[f]))
                    count += n
            c.append(acc_v / count)
            msds.append(acc_m / count)
        rho = [ck / c[0] for ck in c[:kc + 1]]
        t_l = h * (sum(rho) - 0.5 * (rho[0] + rho[-1]))
        taus = [k * h for k in range(kc, max_lag + 1)]
        mm, tm = sum(msds[kc:]) / len(taus), sum(taus) / len(taus)
        slope = (sum((t - tm) * (m - mm) for t, m in zip(taus, msds[kc:])) / sum((t - tm) ** 2 for t in taus))
        out[name] = dict(D_vacf=c[0] * t_l, D_msd=slope / 2.0, v2=c[0], T_L=t_l)
    return out


def split_dump(path, first, last, out):
    """Frames first..last (inclusive) of a dump written by write_synthetic, to another file."""
    with open(path) as fh:
        snaps = fh.read().split("ITEM: TIMESTEP")[1:]
    with open(out, "w") as fh:
        fh.write("".join("ITEM: TIMESTEP" + s for s in snaps[first:last + 1]))


class Parts(unittest.TestCase):
    def test_parts_against_a_second_implementation(self):
        # one OU run of 20 spheres, 161 frames, cut in two parts that share frame 80 (a run continued from a
        # restart file): each part's lag sums (--reduce, lags to 10 frames) and their combination against
        # the estimators written out here over the pairs within each part; bound 1e-4 as above
        need_tool()
        work = tempfile.mkdtemp(prefix="fcmana-")
        path = os.path.join(work, "run.dump")
        write_synthetic(path, seed=31, np_=20, nf=161)
        split_dump(path, 0, 80, os.path.join(work, "p1.dump"))
        split_dump(path, 80, 160, os.path.join(work, "p2.dump"))
        for k in (1, 2):
            out = run_tool([f"p{k}.dump", "--dt", str(H), "--reduce", f"p{k}.npz", "--max-lag", str(10 * H)], work)
            self.assertIn("81 frames", out)
        out = run_tool(["p1.npz", "p2.npz", "--out", "parts"], work)
        frames = read_frames(path)
        want = estimate_parts([frames[:81], frames[80:]], H, 10)
        got = parse_stats(out)
        for name in ("y", "z"):
            for key in ("v2", "T_L", "D_vacf", "D_msd"):
                print(f"{key}_{name}: parts {got[name][key]:.6g}, written out here {want[name][key]:.6g}")
                self.assertAlmostEqual(got[name][key] / want[name][key], 1.0, delta=1e-4, msg=f"{key}_{name}")
        self.assertIn("parts 0-80 80-160", out)

    def test_parts_error_bars_cover_the_known_diffusivity(self):
        # the long OU run in two parts, lags to 25 T (tc 5 T, MSD fit over 5-25 T), errors from 10 groups of
        # origins (each 12.5 T, half the longest lag: the groups' estimates are correlated, so the error is
        # an underestimate, if anything): D within 4 of its standard errors of D_TRUE, and the errors
        # nonzero; the parts must agree in frame spacing (a third part with another --dt is refused)
        need_tool()
        work = tempfile.mkdtemp(prefix="fcmana-")
        path = os.path.join(work, "run.dump")
        write_synthetic(path, seed=77)
        split_dump(path, 0, 500, os.path.join(work, "p1.dump"))
        split_dump(path, 500, 1000, os.path.join(work, "p2.dump"))
        for k in (1, 2):
            run_tool([f"p{k}.dump", "--dt", str(H), "--reduce", f"p{k}.npz", "--max-lag", str(100 * H),
                      "--block", str(25 * H)], work)
        out = run_tool(["p1.npz", "p2.npz", "--groups", "10", "--out", "err"], work)
        print(out)
        for name in ("y", "z"):
            m = re.search(rf"^D_{name}\s+VACF\s+(\S+)\s+MSD\s+(\S+).*\+-\s+(\S+)\s+/\s+(\S+)\s+\(10 groups\)",
                          out, re.M)
            d_vacf, d_msd, e_vacf, e_msd = map(float, m.groups())
            self.assertGreater(e_vacf, 0.0)
            self.assertGreater(e_msd, 0.0)
            self.assertLess(abs(d_vacf - D_TRUE), 4 * e_vacf, f"D_{name} VACF {d_vacf} +- {e_vacf}")
            self.assertLess(abs(d_msd - D_TRUE), 4 * e_msd, f"D_{name} MSD {d_msd} +- {e_msd}")
        run_tool(["p2.dump", "--dt", str(2 * H), "--reduce", "p3.npz", "--max-lag", str(200 * H)], work)
        proc = subprocess.run([PY, TOOL, "p1.npz", "p3.npz"], cwd=work, capture_output=True, text=True)
        self.assertEqual(proc.returncode, 2)
        self.assertIn("differ from the first part", proc.stderr)


class Messages(unittest.TestCase):
    def test_missing_stress_columns_and_named_ones(self):
        # a log whose stress columns are not f_hydro[11..16]: a message naming what is there (no traceback),
        # and the same numbers through --stress-columns; the default windows are said
        need_tool()
        work = tempfile.mkdtemp(prefix="fcmana-")
        write_synthetic(os.path.join(work, "ou.dump"), seed=3, np_=20, nf=101)
        rows = [(s, 0.1 * s, -0.2, 0.05 * s * s, 1.5 + s, 0.0, -s) for s in range(0, 101, 10)]
        with open(os.path.join(work, "log.lammps"), "w") as fh:
            fh.write("timestep 0.25\n   Step          v_sxx     v_syy     v_szz     v_sxy     v_sxz     v_syz\n")
            for r in rows:
                fh.write(" ".join(str(v) for v in r) + "\n")
            fh.write("Loop time of 1.0 on 1 procs for 100 steps with 20 atoms\n")
        proc = subprocess.run([PY, TOOL, "ou.dump", "--log", "log.lammps", "--out", "m"], cwd=work,
                              capture_output=True, text=True, timeout=120)
        self.assertEqual(proc.returncode, 2, proc.stdout + proc.stderr)
        self.assertNotIn("Traceback", proc.stderr)
        self.assertIn("no thermo table with the columns f_hydro[11]", proc.stderr)
        self.assertIn("v_sxy", proc.stderr)
        self.assertIn("--stress-columns", proc.stderr)
        proc = subprocess.run([PY, TOOL, "ou.dump", "--log", "log.lammps", "--out", "m", "--stress-columns",
                               "v_sxx", "v_syy", "v_szz", "v_sxy", "v_sxz", "v_syz"], cwd=work,
                              capture_output=True, text=True, timeout=120)
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
        mean = re.search(r"mean bulk stress \(columns v_sxx .*; xx yy zz xy xz yz\): (.*)$", proc.stdout, re.M).group(1).split()
        for k, v in enumerate(mean):
            expect = sum(r[k + 1] for r in rows) / len(rows)
            self.assertAlmostEqual(float(v), expect, delta=1e-5 * max(1.0, abs(expect)), msg=f"column {k}")
        self.assertIn("note: default windows", proc.stderr)


class PairDistribution(unittest.TestCase):
    def test_ideal_gas_in_a_sheared_box(self):
        # independent uniform positions in a tilted cell: g(x, y) = 1, the minimum image taken across the tilt
        need_tool()
        rng = random.Random(7)
        n, frames, l, tilt = 300, 20, 12.0, 5.0
        work = tempfile.mkdtemp(prefix="fcmgxy-")
        with open(os.path.join(work, "gas.dump"), "w") as fh:
            for f in range(frames):
                fh.write(f"ITEM: TIMESTEP\n{f}\nITEM: NUMBER OF ATOMS\n{n}\n"
                         f"ITEM: BOX BOUNDS xy xz yz pp pp pp\n0 {l + tilt} {tilt}\n0 {l} 0\n0 {l} 0\n"
                         f"ITEM: ATOMS {COLUMNS}\n")
                for k in range(n):
                    u, v, w = rng.random(), rng.random(), rng.random()
                    x, y, z = u * l + v * tilt, v * l, w * l
                    fh.write(f"{k + 1} 1 0.5 {x:.6f} {y:.6f} {z:.6f} {x:.6f} {y:.6f} {z:.6f} "
                             "0 0 0 0 0 0 0 0 0 0 0 0\n")
        out = run_tool(["gas.dump", "--dt", "1", "--out", "gas"], work)
        g_mean = float(out.split("g(x, y)")[1].split("mean")[1].split(",")[0])
        # about 830 pairs a frame fall in the window: 20 frames give a 0.8 % standard error
        self.assertAlmostEqual(g_mean, 1.0, delta=0.03, msg=out)


SHEAR = """units lj
atom_style sphere
atom_modify map array
boundary p p p
region box prism 0 12 0 12 0 12 0 0 0
create_box 1 box
create_atoms 1 random 20 4321 NULL overlap 2.2 maxtry 1000
set type 1 diameter 2.0
pair_style fcm/lub 2.8 contact exp 0.2 100
pair_coeff * *
fix shear all deform 1 xy erate 1.0 remap v flip yes
fix hydro all fcm mu 1.0 grid 24 24 24 tol 1e-4
timestep 0.01
thermo 1
thermo_style custom step f_hydro[1] f_hydro[11] f_hydro[12] f_hydro[13] f_hydro[14] f_hydro[15] f_hydro[16]
dump d all custom 1 out.dump {columns}
dump_modify d sort id format float %.10g
run 20
"""


class RealRun(unittest.TestCase):
    def test_sheared_run_read_unchanged(self):
        need_tool()
        run = run_lmp(SHEAR.format(columns=COLUMNS))
        with open(run.path("out.dump")) as fh:
            text = fh.read()
        frames = text.split("ITEM: TIMESTEP")[1:]
        self.assertEqual(len(frames), 21)
        last = frames[-1].splitlines()
        lo = [float(last[k].split()[0]) for k in (5, 6, 7)]   # xlo_bound, ylo, zlo (tilts here are >= 0)
        cols = last[8].split()[2:]
        rows = [dict(zip(cols, map(float, r.split()))) for r in last[9:] if r.strip()]
        self.assertEqual(len(rows), 20)
        # MDAnalysis's view of the same file: frames, atoms, unwrapped positions (float32, shifted by lo)
        probe = f"""
import sys; sys.path.insert(0, {os.path.join(SOURCE, 'tools')!r})
import fcm_analysis as fa
u = fa.load_universe('out.dump')
print('frames', u.trajectory.n_frames, 'atoms', u.atoms.n_atoms)
ts = u.trajectory[-1]
print('step', ts.data['step'])
for p, v in zip(ts.positions, ts.velocities):
    print(*('%.9g' % c for c in p), *('%.9g' % c for c in v))
"""
        proc = subprocess.run([PY, "-c", probe], cwd=run.workdir, capture_output=True, text=True, timeout=120)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        lines = proc.stdout.splitlines()
        self.assertEqual(lines[0], "frames 21 atoms 20")
        self.assertEqual(lines[1], "step 20")
        for row, line in zip(rows, lines[2:]):
            got = [float(w) for w in line.split()]
            want = [row["xu"] - lo[0], row["yu"] - lo[1], row["zu"] - lo[2], row["vx"], row["vy"], row["vz"]]
            for g, w in zip(got, want):
                self.assertAlmostEqual(g, w, delta=1e-5 * max(1.0, abs(w)))
        # the tool runs on it, with the log's total stress columns (its default)
        out = run_tool(["out.dump", "--log", "log.lammps", "--out", "shear", "--gammadot", "1"], run.workdir)
        print(out)
        self.assertIn("dt 0.01", out)
        self.assertIn("a 1", out)
        # the numbers behind the figures: D, <V^2>, T_L from the dump by the estimators written out here
        # (bound 1e-4 relative as above), and the mean bulk stress from the log's own thermo table
        got, want = parse_stats(out), estimate(read_frames(run.path("out.dump")), 0.01)
        for name in ("y", "z"):
            for key in ("v2", "T_L", "D_vacf", "D_msd"):
                self.assertAlmostEqual(got[name][key], want[name][key], delta=1e-4 * abs(want[name][key]) + 1e-12,
                                       msg=f"{key}_{name}")
        rows = run.thermo()
        self.assertEqual(len(rows), 21)
        mean = [sum(r[f"f_hydro[{k}]"] for r in rows) / len(rows) for k in range(11, 17)]
        printed = [float(w) for w in
                   out.split("mean bulk stress (total particle stress; xx yy zz xy xz yz):")[1].split()[:6]]
        scale = max(abs(m) for m in mean)
        self.assertGreater(scale, 0.0)
        for k, (p, m) in enumerate(zip(printed, mean)):
            self.assertAlmostEqual(p, m, delta=1e-5 * scale, msg=f"stress component {k}")
        for png in ("shear_vacf.png", "shear_msd.png", "shear_stress.png"):
            self.assertGreater(os.path.getsize(run.path(png)), 1000)


if __name__ == "__main__":
    unittest.main()
