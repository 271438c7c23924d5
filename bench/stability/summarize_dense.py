"""Summary of dense_shear.sh's logs: PCG iterations, smallest gap, overlaps, the stresslet and total
sigma_xy, by strain windows of 1 (500 steps at dt = 2e-3), and fix fcm's timing line."""
import sys
for path in sys.argv[1:]:
    rows = []
    hdr = None
    for line in open(path):
        w = line.split()
        if w and w[0] == "Step": hdr = w; continue
        if hdr and len(w) == len(hdr):
            try: rows.append(dict(zip(hdr, map(float, w))))
            except ValueError: hdr = None
        elif hdr and w[:2] == ["Loop", "time"]: hdr = None
    if not rows: continue
    it = [r["f_hydro[1]"] for r in rows[1:]]
    eps = [r["v_epsmin"] for r in rows]
    ov = [r["c_cp[1]"] for r in rows]
    tot = [r["f_hydro[14]"] for r in rows]
    order = [r["f_hydro[18]"] for r in rows]
    sxy = [r["f_hydro[6]"] for r in rows]
    n = len(rows); last = rows[-1]["Step"]
    def window(a, b): return [r for r in rows if a <= r["Step"] < b]
    print(f"{path.rsplit('/', 1)[-1]}: {n} rows to step {last:.0f}; iterations mean {sum(it)/len(it):.1f} max {max(it):.0f} at maxiter(>=500) {sum(1 for i in it if i>=500)}")
    print(f"   eps_min min {min(eps):.3e}; overlap rows {sum(1 for o in ov if o>0)} max overlapping pairs {max(ov):.0f}; last overlap at step {max([r['Step'] for r in rows if r['c_cp[1]']>0] or [0]):.0f}")
    print(f"   guard: rows with a lowered order {sum(1 for o in order if o < 4)}, stiffness number max {max(r['f_hydro[17]'] for r in rows):.3g}")
    print(f"   sigma_xy stresslet min {min(sxy):.2f} max {max(sxy):.2f}; total min {min(tot):.2f} max {max(tot):.2f}")
    for a, b in ((0, 500), (500, 1000), (1000, 1500), (1500, 2000), (2000, 2501)):
        w = window(a, b)
        if not w: continue
        m = lambda k: sum(r.get(k, float('nan')) for r in w) / len(w)
        print(f"   steps {a}-{b}: it {m('f_hydro[1]'):.1f}, eps_min {min(r['v_epsmin'] for r in w):.2e}, overlaps max {max(r['c_cp[1]'] for r in w):.0f}, sxy stresslet {m('f_hydro[6]'):.2f} total {m('f_hydro[14]'):.2f}")
    for line in open(path):
        if line.startswith("Loop time") or line.startswith("FCM timing") or ("WARNING" in line[:8] and "stiffness" in line): print("  ", line.strip()[:220])
