"""Table of tolerance.sh: iterations and seconds a step, and the velocity error against the first
tolerance given (the reference), in units of gammadot a and relative to the RMS disturbance velocity."""
import argparse
import sys

import numpy as np

sys.path.insert(0, __file__.rsplit("/bench/", 1)[0] + "/tools")
from fcm_analysis import thermo_rows  # noqa: E402


def frames(path):
    """{step: (box lines, array of id x y z vx vy vz wx wy wz sorted by id)} of a LAMMPS text dump."""
    out, lines = {}, open(path).read().split("ITEM: TIMESTEP\n")[1:]
    for block in lines:
        rows = block.splitlines()
        step, n = int(rows[0]), int(rows[2])
        ylo = float(rows[5].split()[0])
        data = np.array([[float(v) for v in r.split()] for r in rows[8:8 + n]])
        out[step] = (ylo, data[np.argsort(data[:, 0])])
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("tols", nargs="+", help="tolerances, the reference first")
    p.add_argument("--a", type=float, required=True)
    p.add_argument("--ranks", type=int, default=1)
    p.add_argument("--restart", default="")
    args = p.parse_args()
    ref = frames(f"vel.{args.tols[0]}.dump")
    steps = sorted(ref)
    first, last = steps[1], steps[-1]
    ylo, r1 = ref[first]
    u_dist = r1[:, 4:7].copy()
    u_dist[:, 0] -= r1[:, 2] - ylo    # gammadot = 1, u_x = gammadot (y - ylo)
    rms_dist = np.sqrt((u_dist ** 2).sum(1).mean())
    print(f"# bench/sheared/tolerance.sh from {args.restart} (step {steps[0]}), {len(steps) - 1} steps, "
          f"{args.ranks} ranks, a = {args.a}")
    print(f"# RMS disturbance velocity |V - u_inf| at step {first}: {rms_dist:.4g} = {rms_dist / args.a:.4g} "
          f"gammadot a")
    print("# errors: RMS over the spheres of |V - V_ref| (and |Omega - Omega_ref| a) in units of gammadot a, "
          "after the first step (one solve from the same state) and after the last step")
    print(f"{'tol':>6} {'iter/step':>9} {'iter(1st)':>9} {'s/step':>7} {'V err 1st':>10} {'V/Vdist':>9} "
          f"{'Omega err':>10} {'V err last':>10} {'eps_min last':>12}")
    for tol in args.tols:
        rows = [r for r in thermo_rows(open(f"log.{tol}").read()) if r["Step"] > steps[0]]
        its = np.mean([r["f_hydro[1]"] for r in rows])
        secs = (rows[-1]["CPU"] - rows[0]["CPU"]) / max(1, len(rows) - 1)
        f = frames(f"vel.{tol}.dump")
        e1 = f[first][1]
        dv = np.sqrt(((e1[:, 4:7] - r1[:, 4:7]) ** 2).sum(1).mean())
        dw = np.sqrt(((e1[:, 7:10] - r1[:, 7:10]) ** 2).sum(1).mean()) * args.a
        el = f[last][1]
        dvl = np.sqrt(((el[:, 4:7] - ref[last][1][:, 4:7]) ** 2).sum(1).mean())
        print(f"{tol:>6} {its:9.2f} {rows[0]['f_hydro[1]']:9.0f} {secs:7.3f} {dv / args.a:10.3e} "
              f"{dv / rms_dist:9.2e} {dw / args.a:10.3e} {dvl / args.a:10.3e} {rows[-1]['c_cp[3]']:12.4e}")


if __name__ == "__main__":
    main()
