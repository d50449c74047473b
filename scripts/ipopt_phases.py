#!/usr/bin/env python3
"""Where the iterations of an IPOPT solve go, read from its ipopt.log: restoration iterations,
full and short primal steps, the iteration at which the objective first stays within 1 % of
its final value, at which the primal infeasibility first stays below 1e-4, and at which the
barrier parameter reaches its last value. Usage: scripts/ipopt_phases.py ipopt.log [...]"""
import re, sys

ROW = re.compile(r"^\s*(\d+)(r?)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+?)([a-zA-Z]?)\s+(\d+)")


def rows(path):
    out = []
    for line in open(path, errors="replace"):
        m = ROW.match(line)
        if not m:
            continue
        it, resto, obj, inf_pr, inf_du, lg_mu, d, lg_rg, a_du, a_pr, ls_kind, ls = m.groups()
        try:
            out.append(dict(it=int(it), resto=bool(resto), obj=float(obj), inf_pr=float(inf_pr),
                            inf_du=float(inf_du), lg_mu=float(lg_mu), alpha_pr=float(a_pr)))
        except ValueError:
            continue
    return out


def stays_from(rs, ok):
    """The first iteration from which ok(row) holds until the end (None if never)."""
    first = None
    for r in rs:
        if ok(r):
            first = r["it"] if first is None else first
        else:
            first = None
    return first


for path in sys.argv[1:]:
    rs = rows(path)
    if not rs:
        print(f"{path}: no iterations"); continue
    final = rs[-1]
    n = final["it"]
    print(f"{path}: {n} iterations, final objective {final['obj']:.7g}")
    print(f"  restoration iterations: {sum(r['resto'] for r in rs)}")
    print(f"  full primal steps (alpha_pr = 1): {sum(r['alpha_pr'] == 1.0 for r in rs)}; "
          f"below 0.1: {sum(r['alpha_pr'] < 0.1 for r in rs[1:])}")
    for label, ok in [("objective within 1 % of the final", lambda r: abs(r["obj"] - final["obj"]) <= 0.01 * abs(final["obj"])),
                      ("objective within 0.1 % of the final", lambda r: abs(r["obj"] - final["obj"]) <= 0.001 * abs(final["obj"])),
                      ("inf_pr below 1e-2", lambda r: r["inf_pr"] < 1e-2),
                      ("inf_pr below 1e-4", lambda r: r["inf_pr"] < 1e-4),
                      ("barrier at its final value", lambda r: r["lg_mu"] == final["lg_mu"])]:
        f = stays_from(rs, ok)
        print(f"  {label} from iteration {f} ({'—' if f is None else f'{100 * (n - f) / max(n, 1):.0f} % of the iterations after'})")
    mus = [r["lg_mu"] for r in rs]
    print(f"  barrier lg(mu): max {max(mus):.1f}, final {final['lg_mu']:.1f}")
