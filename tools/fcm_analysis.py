#!/usr/bin/python3
"""Particle diffusion and bulk stress of an FCM suspension run (Yeo & Maxey 2010, section 5.3, eq. 78-84).

Run with Debian's Python (/usr/bin/python3: numpy, matplotlib, MDAnalysis >= 2.4 from python3-mdanalysis).

What the dump must contain
--------------------------
A LAMMPS text dump (``dump custom``), every N steps, read through MDAnalysis's LAMMPSDUMP reader unchanged::

    dump d all custom N out.dump id type radius xu yu zu vx vy vz omegax omegay omegaz &
         f_hydro[1] f_hydro[2] f_hydro[3] f_hydro[4] f_hydro[5] f_hydro[6]
    dump_modify d sort id format float %.10g

* **Unwrapped coordinates ``xu yu zu`` are required** for the mean squared displacement (eq. 80). Image flags
  ``ix iy iz`` are not a substitute: MDAnalysis 2.4 unwraps them as ``x + i * (A, B, C)`` with the lengths of
  the cell vectors, which is wrong in a triclinic (sheared, ``fix deform xy``) box, where LAMMPS's own
  ``yu = y + iy*ly + iz*yz`` and ``xu = x + ix*lx + iy*xy + iz*xz``; LAMMPS's ``xu yu zu`` are right in
  every box, and fix deform's flips keep them continuous. Only the y and z components are analysed (in a
  sheared run x holds the imposed flow, and xu the advection by it). Wrapped ``x y z`` may be in the dump as
  well: the reader is told to use the ``unwrapped`` convention (its ``auto`` mode would pick x y z first).
* ``vx vy vz`` are required (eq. 79, 84); ``id`` should be there (MDAnalysis sorts each frame by it).
* ``type`` is optional: MDAnalysis's LAMMPSDUMP *topology* parser needs an ``id`` and a ``type`` column;
  without ``type`` (the README's dump) the trajectory is attached to an empty topology instead
  (``Universe.empty`` + ``load_new``), which reads the same coordinates.
* ``radius`` is optional (the a of eq. 80): MDAnalysis ignores every column it does not know (radius,
  omega, f_hydro[...]), so the radius is read from the first frame here, or given with ``--radius``.

Notes on MDAnalysis's reader: positions and velocities are stored in float32 (about 7 digits) and
shifted so that the box's lower corner (xlo, ylo, zlo) is at the origin; the number of atoms must not
change. A triclinic box comes back as (A, B, C, alpha, beta, gamma). The time between frames is the
step difference times the timestep, which the dump does not hold: ``--dt``, else the ``timestep`` line
of ``--log``, else 0.005 (LAMMPS's lj default).

Estimators (per component i = y, z, averaged over particles and over all time origins)
-------------------------------------------------------------------------------------
* rho_i(tau) = <V_i(t) V_i(t+tau)> / <V_i^2>                   (eq. 79; V_i less its mean over the run)
* MSD_i(tau) = <(Y_i(t+tau) - Y_i(t))^2>, sigma_i = MSD_i / a^2   (eq. 80)
* D_i (VACF) = <V_i^2> T_Li, T_Li = int_0^tc rho_i (trapezoid)    (eq. 83, 84)
* D_i (MSD)  = slope / 2 of a straight-line fit of MSD_i(tau) over [t1, t2]  (eq. 82: sigma ~ 2 D t / a^2,
  i.e. the a^2 of eq. 80 is taken out; the intercept absorbs the early ballistic part, eq. 81)
  Lags go up to half the run; by default t1 = tc = 0.2 and t2 = 1.0 of that lag window.
* the total particle stress from the thermo columns f_<fix>[11..16] of a LAMMPS log (xx yy zz xy xz yz):
  eq. 78's stresslets (f_<fix>[3..8]) plus the interparticle forces' part -(1/V) sum r F (doc/fix_fcm.rst).
  Logs written before fix fcm had those columns hold the stresslet part alone: name its columns with
  --stress-columns f_hydro[3] ... f_hydro[8] (and remember the contact part is missing).

Command line::

    fcm_analysis.py DUMP [--log LOG] [--radius a] [--out PREFIX] [--dt DT] [--gammadot G]
                         [--fix-id hydro] [--fit-start T1] [--fit-end T2] [--tl-max TC]
                         [--stress-columns XX YY ZZ XY XZ YZ] [--type T]

With --type T the statistics (and the default radius) are those of the atoms of type T alone. Errors in
the input (a dump without the columns, a log without the stress columns) end with a message naming what
is missing and exit status 2.

prints D_y, D_z both ways and writes PREFIX_vacf.png, PREFIX_msd.png (and PREFIX_stress.png with --log).

Long runs in parts
------------------
A run continued from restart files writes one dump per part, and a long run's dumps are too large to keep.
Each part can be reduced, as soon as it is written, to the sums the estimators need (a few tens of kB)::

    fcm_analysis.py PART.dump --dt DT --reduce PART.npz [--max-lag T] [--block TB] [--from-step S] [--to-step E]

sums (Y(t+tau) - Y(t))^2, V(t) V(t+tau), V(t), V(t+tau) and their count over particles and the origins t of
the frames S..E, for lags tau up to T (default half the part), in blocks of origins TB long (default T/10).
Give each part its own frames (a continuation's dump repeats the restart step: let one part end and the
next begin there). Then::

    fcm_analysis.py PART1.npz PART2.npz ... [--groups G] [--fit-start T1] [--tl-max TC] [--gammadot G] [--log LOG]

adds the parts' sums (lags stay within a part, and V's mean is over every origin) and prints D_y, D_z as
above; with --groups G, also the standard errors of G consecutive groups of origin blocks (each group
should be several times the longest lag; their correlation makes the errors low, if anything).
"""

import argparse
import re
import sys
import warnings

import numpy as np

COMPONENTS = (("y", 1), ("z", 2))


# ---------------------------------------------------------------------------------------------- reading

def _atoms_header(path):
    with open(path) as fh:
        for _ in range(9):
            line = fh.readline()
    if not line.startswith("ITEM: ATOMS"):
        raise ValueError(f"{path}: not a LAMMPS text dump with one ITEM: ATOMS header at line 9")
    return line.split()[2:]


def read_radius(path, atom_type=None):
    """The radii of the first frame (sorted by id; of one type's atoms with atom_type), or None when the
    dump has no radius column."""
    cols = _atoms_header(path)
    if "radius" not in cols:
        return None
    with open(path) as fh:
        fh.readline(); fh.readline(); fh.readline()
        n = int(fh.readline())
        for _ in range(5):
            fh.readline()
        rows = [fh.readline().split() for _ in range(n)]
    if atom_type is not None and "type" in cols:
        rows = [r for r in rows if r[cols.index("type")] == str(atom_type)]
    rad = np.array([float(r[cols.index("radius")]) for r in rows])
    if "id" in cols:
        rad = rad[np.argsort([int(r[cols.index("id")]) for r in rows])]
    return rad


def load_universe(path):
    """An MDAnalysis Universe on the dump, coordinates in LAMMPS's unwrapped convention (xu yu zu)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # DeprecationWarnings of MDAnalysis 2.4 under Python 3.11
        import MDAnalysis as mda
    cols = _atoms_header(path)
    missing = [c for c in ("xu", "yu", "zu", "vx", "vy", "vz") if c not in cols]
    if missing:
        raise ValueError(f"{path}: the dump lacks {' '.join(missing)} (write xu yu zu vx vy vz; see the docstring)")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # "Guessed all Masses to 1.0"
        if "id" in cols and "type" in cols:
            return mda.Universe(path, format="LAMMPSDUMP", lammps_coordinate_convention="unwrapped")
        with open(path) as fh:
            for _ in range(3):
                fh.readline()
            n = int(fh.readline())
        u = mda.Universe.empty(n, trajectory=False)
        u.load_new(path, format="LAMMPSDUMP", lammps_coordinate_convention="unwrapped")
        return u


def read_trajectory(path, atom_type=None):
    """(steps, positions, velocities, boxes): arrays (F,), (F, N, 3), (F, N, 3), (F, 6) read by MDAnalysis;
    with atom_type, the atoms of that type only (the dump needs a type column)."""
    u = load_universe(path)
    atoms = u.atoms
    if atom_type is not None:
        if "type" not in _atoms_header(path):
            raise ValueError(f"{path}: --type needs a type column in the dump")
        atoms = u.select_atoms(f"type {atom_type}")
        if len(atoms) == 0:
            raise ValueError(f"{path}: no atom of type {atom_type}")
    steps, pos, vel, boxes = [], [], [], []
    for ts in u.trajectory:
        steps.append(ts.data["step"])
        pos.append(atoms.positions.astype(np.float64))
        vel.append(atoms.velocities.astype(np.float64))
        boxes.append(np.array(ts.dimensions, dtype=np.float64))
    return np.array(steps), np.array(pos), np.array(vel), np.array(boxes)


def log_timestep(log_path):
    """The last `timestep` value the log echoes, or None."""
    dt = None
    with open(log_path) as fh:
        for line in fh:
            m = re.match(r"\s*timestep\s+([-+0-9.eE]+)", line)
            if m:
                dt = float(m.group(1))
    return dt


def thermo_rows(text):
    """Every row of every thermo table in a log's text, as dicts keyed by the column names. A line of the
    table's width that is not all numbers ends the table, as "Loop time" does."""
    rows, header = [], None
    for line in text.splitlines():
        words = line.split()
        if words and words[0] == "Step":
            header = words
        elif header and words[:2] == ["Loop", "time"]:
            header = None
        elif header and len(words) == len(header):
            try:
                rows.append({k: float(v) for k, v in zip(header, words)})
            except ValueError:
                header = None
    return rows


def read_stress_log(log_path, fix_id="hydro", columns=None):
    """(step, stress (n, 6)) from every thermo table of the log holding the six stress columns: `columns`
    (xx yy zz xy xz yz, any thermo names: variables, computes), by default f_<fix>[11..16] (the total
    particle stress: eq. 78's stresslets plus the interparticle forces' part)."""
    names = list(columns) if columns else [f"f_{fix_id}[{k}]" for k in range(11, 17)]
    steps, rows = [], []
    with open(log_path) as fh:
        table = thermo_rows(fh.read())
    for row in table:
        if not all(n in row for n in names):
            continue
        if steps and row["Step"] == steps[-1]:   # a new run repeats its first step
            continue
        steps.append(row["Step"])
        rows.append([row[n] for n in names])
    if not rows:
        seen = sorted({k for row in table for k in row})
        raise ValueError(f"{log_path}: no thermo table with the columns {' '.join(names)}; its thermo "
                         f"columns are {' '.join(seen) or '(none)'}: name the six stress columns with "
                         f"--stress-columns, or the fix with --fix-id (a log with f_{fix_id}[3..8] alone "
                         f"has the stresslet part of the stress only, without the contact forces')")
    return np.array(steps), np.array(rows)


# ----------------------------------------------------------------------------------------- statistics

def lag_sums(pos, vel, max_lag, block):
    """The sums over particles and time origins that the estimators need, for lags k = 0..max_lag, one row
    per block of `block` consecutive origin frames: for each component (y, z), msd[b, k] = sum (Y(t+k) -
    Y(t))^2, vv = sum V(t) V(t+k), v0 = sum V(t), v1 = sum V(t+k), and n[b, k] the number of terms (origins
    with t + k in the run, times particles). Sums of separate runs (parts of one run continued from restart
    files) add: their lags stay within a part."""
    nf, n_atoms = pos.shape[:2]
    n_blocks = -(-nf // block)
    out = {}
    for name, i in COMPONENTS:
        y, v = pos[:, :, i], vel[:, :, i]
        sums = {key: np.zeros((n_blocks, max_lag + 1)) for key in ("msd", "vv", "v0", "v1", "n")}
        for k in range(max_lag + 1):
            if k >= nf:
                break
            d2 = ((y[k:] - y[:nf - k]) ** 2).sum(axis=1)
            vv = (v[k:] * v[:nf - k]).sum(axis=1)
            v0, v1 = v[:nf - k].sum(axis=1), v[k:].sum(axis=1)
            origin_block = np.arange(nf - k) // block
            for key, val in (("msd", d2), ("vv", vv), ("v0", v0), ("v1", v1)):
                sums[key][:, k] = np.bincount(origin_block, weights=val, minlength=n_blocks)
            sums["n"][:, k] = np.bincount(origin_block, minlength=n_blocks) * n_atoms
        out[name] = sums
    return out


def correlations(sums):
    """rho(k) (eq. 79, V less its mean over all origins), <V^2>, and MSD(k) (eq. 80) from lag sums (or a
    subset of their blocks)."""
    tot = {key: val.sum(axis=0) for key, val in sums.items()}
    n = np.where(tot["n"] > 0, tot["n"], 1.0)
    m = tot["v0"][0] / n[0]
    c = (tot["vv"] - m * (tot["v0"] + tot["v1"]) + m * m * tot["n"]) / n
    msd_k = tot["msd"] / n
    if c[0] == 0.0:    # particles that never move (a frozen type): no correlation to normalise, D = 0
        return np.zeros_like(c), 0.0, msd_k
    return c / c[0], c[0], msd_k


def diffusivities(tau, rho, v2, m, t1, t2, tc):
    """D (VACF) = <V^2> int_0^tc rho (eq. 83, 84) and D (MSD) = half the slope of MSD over [t1, t2]
    (eq. 82), as a dict with T_L, the fit (t1, t2, slope, intercept) and tc."""
    h = tau[1] - tau[0]
    kc = max(1, int(round(tc / h)))
    t_l = np.trapz(rho[:kc + 1], tau[:kc + 1])
    sel = (tau >= t1 - 1e-12 * h) & (tau <= t2 + 1e-12 * h)
    if sel.sum() < 2:
        sel = tau > 0
    slope, icpt = np.polyfit(tau[sel], m[sel], 1)
    return dict(rho=rho, msd=m, v2=v2, T_L=t_l, D_vacf=v2 * t_l, D_msd=slope / 2.0,
                fit=(tau[sel][0], tau[sel][-1], slope, icpt), tc=tau[kc])


def analyse_sums(sums, h, fit_start=None, fit_end=None, tl_max=None, groups=0):
    """Dict per component ('y', 'z') as `diffusivities` gives it, from lag sums with frame spacing h. The
    windows default to tc = t1 = 0.2 and t2 = 1.0 of the longest lag. With groups > 1, the blocks are also
    split into that many consecutive groups, and D_vacf_err, D_msd_err are the standard errors of the
    groups' estimates (block averaging: each group should be much longer than the longest lag)."""
    max_lag = sums["y"]["n"].shape[1] - 1
    tau = h * np.arange(max_lag + 1)
    t_end = tau[-1]
    t1 = 0.2 * t_end if fit_start is None else fit_start
    t2 = t_end if fit_end is None else min(fit_end, t_end)
    tc = t1 if tl_max is None else min(tl_max, t_end)
    out = {"tau": tau}
    for name, _ in COMPONENTS:
        s = sums[name]
        out[name] = diffusivities(tau, *correlations(s), t1, t2, tc)
        if groups > 1:
            parts = np.array_split(np.arange(s["n"].shape[0]), groups)
            est = np.array([[diffusivities(tau, *correlations({k: v[g] for k, v in s.items()}), t1, t2, tc)[d]
                             for d in ("D_vacf", "D_msd")] for g in parts])
            err = est.std(axis=0, ddof=1) / np.sqrt(len(parts))
            out[name].update(D_vacf_err=err[0], D_msd_err=err[1], groups=len(parts))
    return out


def analyse(steps, pos, vel, dt, fit_start=None, fit_end=None, tl_max=None):
    """Dict per component ('y', 'z') with tau, rho, msd, v2, T_L, D_vacf, D_msd, fit (t1, t2, slope, icpt),
    for the frames of one run: lags up to half the run."""
    if len(steps) < 5:
        raise ValueError("need at least 5 frames")
    dsteps = np.diff(steps)
    if np.any(dsteps != dsteps[0]):
        raise ValueError("frames are not equally spaced in steps")
    sums = lag_sums(pos, vel, (len(steps) - 1) // 2, len(steps))
    return analyse_sums(sums, dsteps[0] * dt, fit_start, fit_end, tl_max)


def save_lag_sums(path, steps, pos, vel, dt, a, max_lag, block):
    """A run's (or one part's) lag sums in a compressed .npz, a few hundred kB however long the part."""
    dsteps = np.diff(steps)
    if len(steps) < 2 or np.any(dsteps != dsteps[0]):
        raise ValueError("frames are not equally spaced in steps")
    sums = lag_sums(pos, vel, max_lag, block)
    np.savez_compressed(path, first_step=steps[0], last_step=steps[-1], dstep=dsteps[0], dt=dt, a=a,
                        n_atoms=pos.shape[1], block=block,
                        **{f"{name}_{key}": val for name, s in sums.items() for key, val in s.items()})


def load_lag_sums(paths):
    """(sums, h, a, summary) of parts saved by save_lag_sums, their blocks in the order given; the parts
    must have the same frame spacing, timestep, atom count and lag range."""
    sums, meta = None, None
    spans = []
    for path in paths:
        z = np.load(path)
        this = tuple(float(z[k]) for k in ("dstep", "dt", "n_atoms")) + (z["y_n"].shape[1],)
        if meta is None:
            meta = this
        elif this != meta:
            raise ValueError(f"{path}: frame spacing, timestep, atoms or lags (dstep, dt, N, lags) {this} differ "
                             f"from the first part's {meta}")
        part = {name: {key: z[f"{name}_{key}"] for key in ("msd", "vv", "v0", "v1", "n")} for name, _ in COMPONENTS}
        if sums is None:
            sums = part
        else:
            sums = {name: {key: np.vstack([sums[name][key], part[name][key]]) for key in part[name]}
                    for name in part}
        spans.append((int(z["first_step"]), int(z["last_step"])))
        a = float(z["a"])
    return sums, meta[0] * meta[1], a, spans


# ---------------------------------------------------------------------------------------------- plots

def pair_distribution_xy(pos, boxes, a, extent=4.0, bins=80, slab=1.0):
    """g(x, y) of the seed's Fig. 13: pairs with separation (dx, dy) in bins over [-extent a, extent a]^2 and
    |dz| < slab a, minimum image in the (sheared) box, normalised by the ideal-gas count, averaged over
    frames. Returns (edges, g)."""
    from MDAnalysis.lib.distances import minimize_vectors
    from MDAnalysis.lib.mdamath import box_volume, triclinic_vectors

    edges = np.linspace(-extent * a, extent * a, bins + 1)
    counts = np.zeros((bins, bins))
    expected = 0.0
    cell = (edges[1] - edges[0]) ** 2 * 2.0 * slab * a
    for x, box in zip(pos, boxes):
        n = len(x)
        i, j = np.triu_indices(n, 1)
        h = triclinic_vectors(box).astype(np.float64)    # rows: the cell vectors
        frac = (x[j] - x[i]) @ np.linalg.inv(h)
        frac -= np.round(frac)                            # unwrapped positions may be many cells apart
        d = minimize_vectors((frac @ h).astype(np.float32), box.astype(np.float32)).astype(np.float64)
        d = np.concatenate([d, -d])    # both orders of each pair
        near = np.abs(d[:, 2]) < slab * a
        hist, _, _ = np.histogram2d(d[near, 0], d[near, 1], bins=[edges, edges])
        counts += hist
        expected += n * (n - 1) / box_volume(box) * cell
    return edges, counts / expected


def plot_pair_distribution(edges, g, a, path):
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5, 4.5))
    mesh = ax.pcolormesh(edges / a, edges / a, g.T, cmap="Greys", shading="flat")
    fig.colorbar(mesh, ax=ax, label="g(x, y)")
    ax.set_xlabel("x / a (flow)")
    ax.set_ylabel("y / a (gradient)")
    ax.set_aspect("equal")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def plot_vacf(res, path):
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for name, _ in COMPONENTS:
        ax.plot(res["tau"], res[name]["rho"], label=fr"$\rho^{{V_{name}}}$, $T_L$={res[name]['T_L']:.3g}")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.axvline(res["y"]["tc"], color="gray", ls=":", lw=0.8)
    ax.set_xlabel(r"$\tau$")
    ax.set_ylabel(r"$\rho(\tau)$ (eq. 79)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_msd(res, a, path):
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for name, _ in COMPONENTS:
        r = res[name]
        line, = ax.plot(res["tau"], r["msd"] / a**2,
                        label=fr"MSD$_{name}(\tau)/a^2 = \langle(Y_{name}(t+\tau)-Y_{name}(t))^2\rangle/a^2$")
        t1, t2, s, c = r["fit"]
        t = np.array([t1, t2])
        ax.plot(t, (s * t + c) / a**2, "--", color=line.get_color(), lw=0.8,
                label=fr"fit $(2 D_{name} \tau + c)/a^2$ on [{t1:.3g}, {t2:.3g}], $D_{name}$ = {r['D_msd']:.3g}")
    ax.set_xlabel(r"$\tau$")
    ax.set_ylabel(r"$\sigma_{Xi}(\tau)$ = MSD$_i / a^2$ (eq. 80)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_stress(steps, stress, dt, path, columns=None):
    """columns: the log's columns when named (--stress-columns), None for the total particle stress"""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for k, lab in enumerate(("xx", "yy", "zz", "xy", "xz", "yz")):
        ax.plot(steps * dt, stress[:, k], label=columns[k] if columns else fr"$\sigma^p_{{{lab}}}$")
    ax.set_xlabel("t")
    ax.set_ylabel("stress (columns of the log)" if columns else
                  r"$\sigma^p = (N_p \langle S\rangle - \sum r F) / V$ (eq. 78 + contacts)")
    ax.legend(ncol=3, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


# ------------------------------------------------------------------------------------------------ CLI

def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("inputs", nargs="+", metavar="DUMP | PART.npz",
                   help="one dump, or the lag sums of a run's parts (written with --reduce), in order")
    p.add_argument("--log", help="LAMMPS log with thermo columns f_<fix>[11..16] (total particle stress)")
    p.add_argument("--radius", type=float, help="a of eq. 80 (default: mean radius column of the dump, else 1)")
    p.add_argument("--out", default="fcm", help="prefix of the PNGs (default fcm)")
    p.add_argument("--dt", type=float, help="timestep (default: the log's timestep line, else 0.005)")
    p.add_argument("--gammadot", type=float, help="shear rate: also print D / (gammadot a^2) (Table 7)")
    p.add_argument("--fix-id", default="hydro", help="ID of fix fcm in the log's thermo columns")
    p.add_argument("--fit-start", type=float, help="start of the MSD fit window (time units)")
    p.add_argument("--fit-end", type=float, help="end of the MSD fit window (time units)")
    p.add_argument("--tl-max", type=float, help="upper limit of the integral of rho for T_L (time units)")
    p.add_argument("--stress-columns", nargs=6, metavar="COL",
                   help="the log's six stress columns, xx yy zz xy xz yz (default f_<fix-id>[11..16], the "
                        "total particle stress; f_<fix-id>[3..8] is its stresslet part alone)")
    p.add_argument("--type", help="analyse the atoms of this type only (e.g. one size of a polydisperse run)")
    p.add_argument("--reduce", metavar="PART.npz",
                   help="write the dump's lag sums to PART.npz instead of analysing it (a part of a long run)")
    p.add_argument("--max-lag", type=float, help="with --reduce: the longest lag (time units; default half the run)")
    p.add_argument("--block", type=float,
                   help="with --reduce: time origins are summed in blocks this long (default a tenth of --max-lag)")
    p.add_argument("--from-step", type=int, help="with --reduce: the first frame's step (default the dump's first)")
    p.add_argument("--to-step", type=int, help="with --reduce: the last frame's step (default the dump's last)")
    p.add_argument("--groups", type=int, default=0,
                   help="with parts: standard errors from this many consecutive groups of origin blocks")
    args = p.parse_args(argv)
    try:
        if args.inputs[0].endswith(".npz"):
            return analyse_parts(args)
        if len(args.inputs) != 1:
            raise ValueError("give one dump, or only .npz parts")
        return reduce_file(args) if args.reduce else analyse_files(args)
    except (ValueError, OSError) as e:
        print(f"fcm_analysis: error: {e}", file=sys.stderr)
        return 2


def timestep(args):
    dt = args.dt
    if dt is None and args.log:
        dt = log_timestep(args.log)
    return 0.005 if dt is None else dt


def radius(args, dump):
    if args.radius is not None:
        return args.radius
    rad = read_radius(dump, args.type)
    return float(np.mean(rad)) if rad is not None else 1.0


def print_diffusivities(res, a, gammadot):
    for name, _ in COMPONENTS:
        r = res[name]
        line = (f"D_{name}  VACF {r['D_vacf']:.6g}  MSD {r['D_msd']:.6g}  "
                f"(<V_{name}^2> {r['v2']:.6g}, T_L {r['T_L']:.6g})")
        if "D_vacf_err" in r:
            line += f"  +- {r['D_vacf_err']:.3g} / {r['D_msd_err']:.3g} ({r['groups']} groups)"
        if gammadot:
            g = gammadot * a * a
            line += f"  normalised: VACF {r['D_vacf'] / g:.4g}  MSD {r['D_msd'] / g:.4g}"
            if "D_vacf_err" in r:
                line += f"  +- {r['D_vacf_err'] / g:.2g} / {r['D_msd_err'] / g:.2g}"
        print(line)


def print_stress(args, dt, written):
    s_steps, stress = read_stress_log(args.log, args.fix_id, args.stress_columns)
    plot_stress(s_steps, stress, dt, f"{args.out}_stress.png", args.stress_columns)
    written.append(f"{args.out}_stress.png")
    what = "columns " + " ".join(args.stress_columns) if args.stress_columns else "total particle stress"
    print(f"mean bulk stress ({what}; xx yy zz xy xz yz): " + " ".join(f"{v:.6g}" for v in stress.mean(axis=0)))


def default_windows_note(res, args):
    if args.tl_max is None or args.fit_start is None:
        print(f"note: default windows: T_L integrates rho to t = {res['y']['tc']:.4g} and the MSD fit starts "
              f"there, a fifth of the longest lag {res['tau'][-1]:.4g}; set --tl-max and --fit-start "
              "where rho has decayed and the MSD is linear (see the VACF and MSD figures)", file=sys.stderr)


def analyse_files(args):
    dump = args.inputs[0]
    dt = timestep(args)
    a = radius(args, dump)
    steps, pos, vel, boxes = read_trajectory(dump, args.type)
    res = analyse(steps, pos, vel, dt, args.fit_start, args.fit_end, args.tl_max)
    default_windows_note(res, args)
    print(f"frames {len(steps)}  atoms {pos.shape[1]}  dt {dt:g}  a {a:g}")
    print_diffusivities(res, a, args.gammadot)
    plot_vacf(res, f"{args.out}_vacf.png")
    plot_msd(res, a, f"{args.out}_msd.png")
    edges, g = pair_distribution_xy(pos, boxes, a)
    plot_pair_distribution(edges, g, a, f"{args.out}_gxy.png")
    print(f"g(x, y) over |x|, |y| < 4 a, |z| < a: mean {g.mean():.4f}, max {g.max():.4f}")
    written = [f"{args.out}_vacf.png", f"{args.out}_msd.png", f"{args.out}_gxy.png"]
    if args.log:
        print_stress(args, dt, written)
    print("wrote " + " ".join(written))
    return 0


def reduce_file(args):
    dump = args.inputs[0]
    dt = timestep(args)
    steps, pos, vel, _ = read_trajectory(dump, args.type)
    keep = np.ones(len(steps), dtype=bool)
    if args.from_step is not None:
        keep &= steps >= args.from_step
    if args.to_step is not None:
        keep &= steps <= args.to_step
    steps, pos, vel = steps[keep], pos[keep], vel[keep]
    if len(steps) < 5:
        raise ValueError(f"{dump}: fewer than 5 frames in the steps asked for")
    h = (steps[1] - steps[0]) * dt
    max_lag = (len(steps) - 1) // 2 if args.max_lag is None else int(round(args.max_lag / h))
    if not 1 <= max_lag < len(steps):
        raise ValueError(f"--max-lag {args.max_lag} is {max_lag} frames of {h:g}; the part has {len(steps)}")
    block = max(1, int(round((args.block if args.block else 0.1 * max_lag * h) / h)))
    save_lag_sums(args.reduce, steps, pos, vel, dt, radius(args, dump), max_lag, block)
    print(f"wrote {args.reduce}: steps {steps[0]}-{steps[-1]}, {len(steps)} frames of {h:g}, lags to "
          f"{max_lag * h:g}, origin blocks of {block * h:g}, {pos.shape[1]} atoms")
    return 0


def analyse_parts(args):
    if not all(x.endswith(".npz") for x in args.inputs):
        raise ValueError("give one dump, or only .npz parts")
    sums, h, a, spans = load_lag_sums(args.inputs)
    if args.radius is not None:
        a = args.radius
    res = analyse_sums(sums, h, args.fit_start, args.fit_end, args.tl_max, args.groups)
    default_windows_note(res, args)
    print("parts " + " ".join(f"{s}-{e}" for s, e in spans) + f"  frame spacing {h:g}  a {a:g}")
    print_diffusivities(res, a, args.gammadot)
    plot_vacf(res, f"{args.out}_vacf.png")
    plot_msd(res, a, f"{args.out}_msd.png")
    written = [f"{args.out}_vacf.png", f"{args.out}_msd.png"]
    if args.log:
        print_stress(args, timestep(args), written)
    print("wrote " + " ".join(written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
