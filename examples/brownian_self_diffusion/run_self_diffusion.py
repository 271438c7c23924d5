#!/usr/bin/env python3
"""Short-time self-diffusion D_s(phi) / D_0 of hard-sphere suspensions with FCM-LUB Brownian motion (issue
14, validation 4). Standard library only (the figure needs matplotlib: run under /usr/bin/python3).

For each volume fraction, K equilibrium hard-sphere configurations of N spheres (a = 1) are written by
tools/make_suspension.py (random placement, then hard-sphere Monte Carlo: at phi <= 0.3 random sequential
addition + 300 sweeps, above that random centres with their overlaps pushed apart + 500 sweeps; smallest gap
1e-4 a). in.self_diffusion runs each one: the high-frequency viscosity mu'/mu of the configuration, then
Brownian steps whose vector 19 samples D_s^N / D_0 (the N-sphere periodic box's value).

Box-size correction (Ladd 1990; Banchio & Brady 2003, eq. 3.2): a sphere in a periodic box of side L is
hindered by its images as a point force in an effective medium of viscosity mu', Hasimoto's -2.837 a / L,
so D_s / D_0 = D_s^N / D_0 + 2.837 (a / L) mu / mu', with this run's own mu' averaged over the configurations.

References printed beside the results (not fitted here):
  low-density expansion  1 - 1.8315 phi + 0.88 phi^2  (Batchelor 1976; Cichocki, Ekiel-Jezewska & Wajnryb
                         1999), exact to O(phi^2)
  a fit to hydrodynamic simulations of hard spheres (Banchio & Naegele 2008), phi <= 0.5:
                         1 - 1.8315 phi (1 + 0.1195 phi - 0.70 phi^2)

usage: run_self_diffusion.py [--phi P ...] [--n N] [--nconf K] [--steps S] [--sweeps M] [--resolution R]
                             [--lmp PATH] [--out DIR] [--plot]
  results go to DIR/results.txt (the FCM_RESULT lines) and DIR/summary.txt (the table); --plot writes
  DIR/self_diffusion.png."""
import argparse
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.normpath(os.path.join(HERE, "..", ".."))
GENERATOR = os.path.join(SOURCE, "tools", "make_suspension.py")
INPUT = os.path.join(HERE, "in.self_diffusion")
HASIMOTO = 2.837297
GAP = 1e-4


def low_density(phi):
    return 1.0 - 1.8315 * phi + 0.88 * phi * phi


def simulation_fit(phi):
    return 1.0 - 1.8315 * phi * (1.0 + 0.1195 * phi - 0.70 * phi * phi)


def box_side(n, phi):
    return (4.0 * math.pi * n / (3.0 * phi)) ** (1.0 / 3.0)


def grid_points(side, resolution=2.5):
    """The smallest even grid of small prime factors with a / dx >= resolution (a = 1)."""
    g = max(24, math.ceil(resolution * side))
    while True:
        if g % 2 == 0:
            m = g
            for p in (2, 3, 5):
                while m % p == 0:
                    m //= p
            if m == 1:
                return g
        g += 1


def generate(phi, n, k, path, sweeps=None):
    placement, default_sweeps = ("rsa", 300) if phi <= 0.3 else ("relax", 500)
    sweeps = default_sweeps if sweeps is None else sweeps
    cmd = [sys.executable, GENERATOR, str(n), "1.0", repr(box_side(n, phi)), path, "--seed",
           str(1000 * round(1000 * phi) + k), "--gap", str(GAP), "--placement", placement, "--sweeps", str(sweeps)]
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.strip()


def run_config(lmp, path, grid, steps, seed, workdir):
    cmd = [lmp, "-in", INPUT, "-log", "none", "-var", "data", path, "-var", "grid", str(grid),
           "-var", "steps", str(steps), "-var", "seed", str(seed)]
    out = os.path.join(workdir, "lmp.out")
    with open(out, "w") as fh:
        proc = subprocess.run(cmd + ["-echo", "none"], stdout=fh, stderr=subprocess.STDOUT, cwd=workdir)
    with open(out) as fh:
        text = fh.read()
    line = next((ln for ln in text.splitlines() if ln.startswith("FCM_RESULT")), None)
    if proc.returncode != 0 or line is None:
        raise SystemExit(f"LAMMPS failed on {path} (exit {proc.returncode}):\n{text[-2000:]}")
    return line


def parse(line):
    words = line.split()[1:]
    return {words[i]: float(words[i + 1]) for i in range(0, len(words) - 1, 2)}


def mean_se(xs):
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, float("nan")
    var = sum((x - m) ** 2 for x in xs) / (len(xs) - 1)
    return m, math.sqrt(var / len(xs))


def summarise(rows):
    """Per volume fraction: (phi, N, K, D^N, its SE, mu', its SE, correction, D, its SE)."""
    table = []
    for phi in sorted({r["phi_nominal"] for r in rows}):
        sel = [r for r in rows if r["phi_nominal"] == phi]
        n = int(sel[0]["N"])
        d_n, e_n = mean_se([r["Ds_over_D0"] for r in sel])
        mu, e_mu = mean_se([r["mu_hf"] for r in sel])
        corr = HASIMOTO / box_side(n, phi) / mu
        e_corr = corr * e_mu / mu
        table.append((phi, n, len(sel), d_n, e_n, mu, e_mu, corr, d_n + corr, math.hypot(e_n, e_corr)))
    return table


def write_summary(table, path):
    lines = ["# D_s/D_0 = D_s^N/D_0 + 2.837 (a/L) mu/mu' (standard errors over the configurations)",
             "# phi    N    K   D^N/D0   +-      mu'/mu   +-      corr     D_s/D0   +-      "
             "low-density  fit(B&N)  (D - fit)/fit"]
    for phi, n, k, d_n, e_n, mu, e_mu, corr, d, e in table:
        fit = simulation_fit(phi)
        lines.append(f"{phi:5.3f} {n:4d} {k:4d}  {d_n:.4f}  {e_n:.4f}  {mu:7.4f}  {e_mu:.4f}  {corr:.4f}  "
                     f"{d:.4f}  {e:.4f}  {low_density(phi):.4f}       {fit:.4f}    {(d - fit) / fit:+.3f}")
    text = "\n".join(lines) + "\n"
    with open(path, "w") as fh:
        fh.write(text)
    return text


def plot(table, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.8))
    phis = [t[0] for t in table]
    ax.errorbar(phis, [t[8] for t in table], yerr=[t[9] for t in table], fmt="o", label="FCM-LUB, box-corrected")
    ax.errorbar(phis, [t[3] for t in table], yerr=[t[4] for t in table], fmt="s", mfc="none",
                label=r"FCM-LUB, $D_s^N$ of the box")
    grid = [0.005 * i for i in range(0, 101)]
    ax.plot(grid, [simulation_fit(p) for p in grid], "k-", lw=0.8, label="fit to simulations (Banchio & Naegele 2008)")
    low = [p for p in grid if p <= 0.2]
    ax.plot(low, [low_density(p) for p in low], "k--", lw=0.8, label=r"$1 - 1.8315\phi + 0.88\phi^2$")
    ax.set_xlabel(r"$\phi$")
    ax.set_ylabel(r"$D_s / D_0$ (short time)")
    ax.set_xlim(0, 0.5)
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--phi", type=float, nargs="+", default=[0.05, 0.1, 0.2, 0.3, 0.4, 0.45])
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--nconf", type=int, default=16)
    ap.add_argument("--steps", type=int, default=8)
    ap.add_argument("--sweeps", type=int, help="Monte Carlo sweeps of every configuration (default 300 / 500)")
    ap.add_argument("--resolution", type=float, default=2.5, help="the grid's a / dx at least (default 2.5)")
    ap.add_argument("--lmp", default=os.path.join(SOURCE, "build", "lmp"))
    ap.add_argument("--out", default=".")
    ap.add_argument("--plot", action="store_true")
    args = ap.parse_args()
    os.makedirs(os.path.join(args.out, "configs"), exist_ok=True)
    results = os.path.join(args.out, "results.txt")
    rows = []
    with open(results, "w") as fh:
        for phi in args.phi:
            grid = grid_points(box_side(args.n, phi), args.resolution)
            for k in range(1, args.nconf + 1):
                path = os.path.abspath(os.path.join(args.out, "configs", f"hs_{phi:g}_{k}.data"))
                msg = generate(phi, args.n, k, path, args.sweeps)
                line = run_config(args.lmp, path, grid, args.steps, 7000 + k, os.path.join(args.out, "configs"))
                os.remove(path)
                fh.write(f"{line} phi_nominal {phi:g} conf {k}\n")
                fh.flush()
                row = parse(line)
                row["phi_nominal"] = phi
                rows.append(row)
                print(f"phi {phi:g} conf {k}: {msg.split(': ', 1)[1]}; D^N/D0 {row['Ds_over_D0']:.4f} "
                      f"mu'/mu {row['mu_hf']:.4f}", flush=True)
    table = summarise(rows)
    print(write_summary(table, os.path.join(args.out, "summary.txt")))
    if args.plot:
        plot(table, os.path.join(args.out, "self_diffusion.png"))


if __name__ == "__main__":
    main()
