#!/usr/bin/env python3
"""U_mf from the sweeps of cases/wachem2001/umf_sweep, and docs/validation/umf.md with its figures
and records (docs/validation/umf.json, the schema of wachem2001.json).

A sweep folder holds one run per velocity and seed, U<U>-s<SEED> (or U<U> of older sweeps, seed
unknown). Per seed: the time-averaged pressure drop of each run (after START_UP = 0.5 s) against
U; the fixed-bed branch is a line through the origin fitted to the points below 90 % of the
plateau; the plateau is the mean of the points above the velocity of the highest pressure drop (a
packed bed breaking loose overshoots its weight), or the highest point alone; U_mf is where they
meet (plateau / slope). Over the seeds: U_mf's mean with the 95 % Student t interval over the
seeds (intervals.py); one seed has none.

Beside it, what the drag law predicts for the sweep's own packed bed, evaluated here independently
of lecosimFoam. The slowest run's last gas-fraction field is read; in each cell the gas feels the
drag of eq. 22,
    dp/dy = phi (beta/eps_s)(eps, |u_g|) u_g / eps,   u_g = U_cell / eps,
with eps the gas fraction the drag law sees (the 2D-to-3D strategy's) and phi the solids volume
per gas-cell volume (2D cells one d_p deep: 2/3 of the 2D area fraction, eq. 17/19 solved for
strategies A, B, C; 1 - eps for XuYu and 3D). How the gas shares the cells is bracketed by two
limits: columns (each column of cells, in 3D each (x, z) column, a channel of its own with one
pressure drop for all; the gas cannot go round a dense cell: an upper bound of the drop) and
layers (rows in series, the gas redistributed freely within each row: a lower bound). The bracket
gives U_mf as the U at which the predicted drop reaches the bed's weight (run.json
weight_per_area), the bed held in the structure it settled into.

usage: umf.py --page docs/validation/umf.md SWEEP_DIR...   (the page from several sweeps)
       umf.py SWEEP_DIR                                      (one sweep: umf.md and umf.png in it)
"""
import argparse
import datetime
import os
import re
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bedstats  # noqa: E402
import ensemble  # noqa: E402
import intervals as iv  # noqa: E402
import paper  # noqa: E402

GRAVITY = 9.81
HOOMANS_PREFACTOR = 2.0 / np.sqrt(np.pi * np.sqrt(3.0))  # eq. (17)
WEN_YU_UMF_0475 = 0.684  # docs/coupler.md, tests/unit/coupler/test_formulas.cpp
START_UP = 0.5           # s discarded of each run
FIXED_FRACTION = 0.9     # points below this fraction of the plateau make the fixed-bed branch
DISCUSSION_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "umf_discussion.md")


def wen_yu_beta_over_solids(eps, slip, rho_g, mu_g, d):
    """beta / eps_s of eqs. 4-6, as lecosim::coupler::WenYu (evaluated here independently)."""
    re_ = d * rho_g * slip / mu_g
    dilute = eps * re_
    cd_re = np.where(dilute < 1000.0, 24.0 / eps * (1.0 + 0.15 * dilute ** 0.687), 0.44 * re_)
    return 0.75 * cd_re * mu_g / d ** 2 * eps ** -1.65


def column_flows(eps, phi, dy, dp, rho_g, mu_g, d):
    """Superficial velocity [m/s] through each column of cells (eps, phi: arrays (rows, columns);
    dy: row heights) under the pressure drop dp [Pa]: bisection on all columns at once."""
    def drop(Uc):
        u = Uc / eps
        return np.sum(dy[:, None] * phi * wen_yu_beta_over_solids(eps, u, rho_g, mu_g, d) * u / eps, axis=0)

    lo, hi = np.zeros(eps.shape[1]), np.ones(eps.shape[1])
    while np.any((drop(hi) < dp) & (hi < 1e6)):  # a column without particles takes any flow
        hi = np.where(drop(hi) < dp, 2.0 * hi, hi)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        below = drop(mid) < dp
        lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
    return 0.5 * (lo + hi)


def column_pressure_drop(eps, phi, dy, U, rho_g, mu_g, d):
    """Pressure drop [Pa] for the superficial inflow U shared among the parallel columns."""
    lo, hi = 0.0, 1.0
    while column_flows(eps, phi, dy, hi, rho_g, mu_g, d).mean() < U:
        hi *= 2.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if column_flows(eps, phi, dy, mid, rho_g, mu_g, d).mean() < U else (lo, mid)
    return 0.5 * (lo + hi)


def layer_pressure_drop(eps, phi, dy, U, rho_g, mu_g, d):
    """Pressure drop [Pa] of the rows in series, the superficial U shared among each row's cells."""
    total = 0.0
    for row in range(eps.shape[0]):
        if np.any(phi[row] <= 0.0):  # an empty cell lets the row's gas through without drag
            continue
        total += column_pressure_drop(eps[row:row + 1], phi[row:row + 1], dy[row:row + 1], U, rho_g, mu_g, d)
    return total


def layer_umf(eps, phi, dy, weight, rho_g, mu_g, d, U_hi):
    lo, hi = 0.0, U_hi
    while layer_pressure_drop(eps, phi, dy, hi, rho_g, mu_g, d) < weight:
        hi *= 2.0
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if layer_pressure_drop(eps, phi, dy, mid, rho_g, mu_g, d) < weight else (lo, mid)
    return 0.5 * (lo + hi)


def uniform_bed_umf(eps, rho_g, mu_g, d=1.545e-3, rho_p=1150.0):
    """U_mf of a uniform 3D bed of gas fraction eps, beta U / eps^2 = (1 - eps)(rho_p - rho_g) g:
    the check of the drag formula against docs/coupler.md."""
    weight = (1.0 - eps) * (rho_p - rho_g) * GRAVITY
    lo, hi = 1e-6, 20.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        beta = (1.0 - eps) * wen_yu_beta_over_solids(eps, mid / eps, rho_g, mu_g, d)
        lo, hi = (mid, hi) if beta * mid / eps ** 2 < weight else (lo, mid)
    return 0.5 * (lo + hi)


def dict_value(path, key):
    m = re.search(r"^\s*%s\s+([^;]+);" % re.escape(key), open(path).read(), re.M)
    return m.group(1).strip().strip('"') if m else None


def latest_time(case):
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d) and d != "0"]
    return max(times, key=float)


def internal_field(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", text)
    if not m:
        raise bedstats.PostError("%s: no nonuniform internalField" % path)
    n = int(m.group(1))
    return np.array(text[m.end():].split(")")[0].split(), dtype=float)[:n]


def packed_bed(case):
    """The fixed bed of a run at its last time: eps and phi per cell (rows, columns; in 3D the
    columns are the (x, z) pairs), the row heights from the lowest pressure probe (the first cell
    centre) up, the bed's weight per area [Pa], the gas's hydrostatic head between that probe and
    the outlet [Pa], and rho_g, mu_g, d_p."""
    run = bedstats.read_run_json(case)
    nx, ny, nz = int(run["cells_x"]), int(run["cells_y"]), int(run.get("cells_z") or 1)
    eps = internal_field(os.path.join(case, latest_time(case), "gasFraction")).reshape(nz, ny, nx)
    eps = np.transpose(eps, (1, 0, 2)).reshape(ny, nz * nx)
    height = float(run["height"])
    dy = np.full(ny, height / ny)
    dy[0] *= 0.5  # from the probe at the first row's centre
    strategy = run["strategy"]
    if strategy in ("A", "B", "C"):
        nu = 1.0
        if strategy == "B":
            nu = float(dict_value(os.path.join(case, "constant", "couplingProperties"), "nu") or 0.89)
        area_fraction = (np.maximum(1.0 - eps, 0.0) / (nu * HOOMANS_PREFACTOR)) ** (2.0 / 3.0)
        phi = 2.0 / 3.0 * area_fraction  # a sphere of diameter d in a slab d deep: 2/3 of its disc
    else:  # XuYu, 3D: eps is the cell's own gas fraction
        phi = 1.0 - eps
    rho_g, mu_g = float(run["gas_density"]), float(run["gas_viscosity"])
    head = rho_g * GRAVITY * (height - 0.5 * height / ny)
    return eps, phi, dy, float(run["weight_per_area"]), head, rho_g, mu_g, float(run["diameter"])


# ---------------------------------------------------------------------------------- one sweep
RUN_NAME = re.compile(r"^U([0-9.]+)(?:-s(\d+))?$")


def sweep_runs(sweep):
    """{seed (None for U<U> folders): {U: run folder}} of the sweep's finished runs."""
    out = {}
    for name in sorted(os.listdir(sweep)):
        m = RUN_NAME.match(name)
        case = os.path.join(sweep, name)
        if not m or not os.path.exists(bedstats.bed_csv_path(case)):
            continue
        if not (bedstats.read_run_json(case) or {}).get("finished"):
            continue
        seed = int(m.group(2)) if m.group(2) else None
        out.setdefault(seed, {})[float(m.group(1))] = case
    return out


def pressure_drop(case):
    d = bedstats.read_bed_csv(case)
    k = d["time"] >= START_UP
    if k.sum() < 2:
        raise bedstats.PostError("%s: fewer than two samples after the %g s start-up" % (case, START_UP))
    return float(d["pressureDrop"][k].mean()), float(d["pressureDrop"][k].std())


def curve_umf(U, dp):
    """(U_mf, plateau, slope, fixed mask) of one pressure-drop curve (module docstring)."""
    U, dp = np.asarray(U, float), np.asarray(dp, float)
    peak = int(np.argmax(dp))
    plateau = dp[peak + 1:].mean() if peak + 1 < len(U) else dp[peak]
    fixed = dp < FIXED_FRACTION * plateau
    if fixed.sum() < 1:
        raise bedstats.PostError("no point below %g %% of the plateau (%.1f Pa); start the sweep at a lower velocity"
                                 % (100 * FIXED_FRACTION, plateau))
    slope = float(np.sum(U[fixed] * dp[fixed]) / np.sum(U[fixed] ** 2))
    return plateau / slope, float(plateau), slope, fixed


def analyse(sweep):
    """A sweep's curves per seed, U_mf per seed and over the seeds, and the drag law's bracket on
    the first seed's slowest run."""
    runs = sweep_runs(sweep)
    if not runs:
        raise bedstats.PostError("%s holds no finished run U<U>-s<SEED>" % sweep)
    seeds = sorted(runs, key=lambda s: (s is None, s))
    curves, umfs = {}, []
    for seed in seeds:
        Us = sorted(runs[seed])
        pts = [pressure_drop(runs[seed][U]) for U in Us]
        c = {"U": Us, "dp": [p[0] for p in pts], "std": [p[1] for p in pts]}
        try:
            c["umf"], c["plateau"], c["slope"], fixed = curve_umf(Us, c["dp"])
            c["fixed"] = [bool(f) for f in fixed]
            umfs.append(c["umf"])
        except bedstats.PostError as e:
            c["note"] = str(e)
        curves[seed] = c
    first = runs[seeds[0]]
    slowest = first[min(first)]
    record = bedstats.read_run_json(slowest)
    out = {"sweep": os.path.abspath(sweep), "name": os.path.basename(os.path.abspath(sweep)), "curves": curves,
           "umf": iv.t_interval(umfs), "strategy": record["strategy"], "dimension": int(record.get("dimension") or 2),
           "particles": int(record["particles"]),
           "coupling": "conservative" if record.get("coupling") in (None, "solver default") else record["coupling"],
           "time": float(record["end_time"]), "commit": record.get("git_commit"),
           # the resting-contact rule of the runs (run.json; wake_acceleration recorded since c24e2cf)
           "rest_velocity": record.get("rest_velocity"), "wake_acceleration": record.get("wake_acceleration")}
    eps, phi, dy, weight, head, rho_g, mu_g, d = packed_bed(slowest)
    check = uniform_bed_umf(0.475, rho_g, mu_g, d)
    if abs(check - WEN_YU_UMF_0475) > 0.005 and abs(d - 1.545e-3) < 1e-9 and abs(rho_g - 1.28) < 1e-9:
        raise bedstats.PostError("the uniform-bed balance gives %.4f m/s at eps 0.475, not %.3f: formula error"
                                 % (check, WEN_YU_UMF_0475))
    bed_rows = np.nonzero(eps.min(axis=1) < 0.999)[0]
    rows = slice(0, bed_rows.max() + 1 if len(bed_rows) else 1)
    U0 = min(first)
    in_bed = eps < 0.9
    out["bracket"] = {"U": U0, "weight": weight, "head": head, "uniform_0475": check,
                      "eps_mean": float(eps[in_bed].mean()) if in_bed.any() else None,
                      "eps_min": float(eps[in_bed].min()) if in_bed.any() else None,
                      "eps_max": float(eps[in_bed].max()) if in_bed.any() else None,
                      "columns_dp": column_pressure_drop(eps, phi, dy, U0, rho_g, mu_g, d) + head,
                      "layers_dp": layer_pressure_drop(eps[rows], phi[rows], dy[rows], U0, rho_g, mu_g, d) + head,
                      "measured_dp": curves[seeds[0]]["dp"][0],
                      "columns_umf": float(column_flows(eps, phi, dy, weight, rho_g, mu_g, d).mean()),
                      "layers_umf": layer_umf(eps[rows], phi[rows], dy[rows], weight, rho_g, mu_g, d, max(first))}
    return out


def model_name(a):
    if a["dimension"] == 3:
        return "3D column"
    base = "C, 4080 particles" if a["strategy"] == "C" and a["particles"] == 4080 else "strategy %s" % a["strategy"]
    return "%s (%s coupling)" % (base, a["coupling"])


def figure(a, path):
    fig, ax = plt.subplots(figsize=(6, 4))
    for k, (seed, c) in enumerate(sorted(a["curves"].items(), key=lambda kv: (kv[0] is None, kv[0]))):
        ax.errorbar(c["U"], c["dp"], yerr=c["std"], fmt="o", ms=4, color="C%d" % k, capsize=2,
                    label="seed %s (mean, std of the series)" % seed)
        if c.get("umf"):
            x = np.linspace(0, c["umf"], 10)
            ax.plot(x, c["slope"] * x, "--", color="C%d" % k, lw=0.7)
            ax.axhline(c["plateau"], color="C%d" % k, ls=":", lw=0.7)
    u = a["umf"]
    if u.get("mean") is not None:
        ax.axvline(u["mean"], color="C3", lw=0.9, label="U_mf = %s m/s" % iv.text(u, "%.3f"))
        if u.get("low") is not None:
            ax.axvspan(u["low"], u["high"], color="C3", alpha=0.15, lw=0)
    b = a["bracket"]
    ax.axvspan(b["columns_umf"], b["layers_umf"], color="C2", alpha=0.2,
               label="drag law on the packed bed: %.2f-%.2f m/s" % (b["columns_umf"], b["layers_umf"]))
    ax.axvline(paper.UMF_MEASURED, color="0.4", lw=0.8, ls="-.", label="measured 0.72 m/s")
    ax.axvline(paper.UMF_ERGUN, color="0.6", lw=0.8, ls=":", label="Ergun 0.74 m/s")
    ax.set_xlabel("superficial velocity U [m/s]")
    ax.set_ylabel("pressure drop [Pa]")
    ax.set_title(model_name(a), fontsize=9)
    ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def discussion(path=DISCUSSION_FILE):
    try:
        return open(path, encoding="utf-8").read().strip()
    except OSError:
        return "<!-- no reading yet: %s -->" % path


def page(analyses, out, json_path):
    """docs/validation/umf.md from several sweeps, figures in umf/, records in json_path."""
    folder = os.path.splitext(out)[0]
    os.makedirs(folder, exist_ok=True)
    rel = os.path.basename(folder)
    L = ["# Minimum fluidization velocity (issue 5, issue 17 item 3)", "",
         "Written by `cases/wachem2001/umf_sweep` (post/umf.py) on %s; edit the generator, not the numbers. Each "
         "sweep runs the bed from its settled state (hard-sphere fix) at a series of superficial velocities, per "
         "seed (an independently settled bed), and averages the pressure drop of each run after %g s. U_mf per "
         "seed: the fixed-bed branch (a line through the origin through the points below %g %% of the plateau) "
         "meets the plateau (the mean of the runs above the velocity of the highest pressure drop). Over the seeds: "
         "the mean with its 95 %% Student t interval; one seed: none. Against the measured 0.72 m/s and Ergun's "
         "0.74 m/s; a difference is real when the reference lies outside our interval (intervals.py)."
         % (datetime.date.today().isoformat(), START_UP, 100 * FIXED_FRACTION), ""]
    rows, records = [], []
    for a in analyses:
        u, b = a["umf"], a["bracket"]
        d = iv.difference(u, iv.literature(paper.UMF_MEASURED))
        verdict = "–" if d["real"] is None else ("differs (real)" if d["real"] else "agrees within the interval")
        rows.append([model_name(a), "%d" % len(a["curves"]), "%g s" % a["time"], "**%s**" % iv.text(u, "%.3f"),
                     iv.text({"mean": d["difference"], "low": d["low"], "high": d["high"]}, "%+.3f") if d["difference"] is not None else "–",
                     verdict, "%.1f + %.1f" % (b["weight"], b["head"]),
                     "%.3f" % b["eps_mean"] if b["eps_mean"] is not None else "–",
                     "%.1f - %.1f / %.1f" % (b["layers_dp"], b["columns_dp"], b["measured_dp"]),
                     "%.3f - %.3f" % (b["columns_umf"], b["layers_umf"]), (a.get("commit") or "")[:10]])
        extra = {"coupling": a["coupling"] if a["dimension"] == 2 else None, "particles": a["particles"],
                 "source": "cases/wachem2001/umf_sweep, %s" % a["name"], "over": "runs"}
        records.append(ensemble.record("3D" if a["dimension"] == 3 else a["strategy"], None, "umf", u, "m/s", **extra))
    L += table(["model", "seeds", "run length", "U_mf [m/s], mean [95 % interval]", "U_mf - 0.72", "against 0.72 m/s",
                "weight + gas head [Pa]", "packed bed: mean eps the drag law sees", "drag law at the lowest U: "
                "predicted (layers - columns) / measured [Pa]", "U_mf predicted by the drag law (columns - layers)",
                "commit"], rows)
    L += ["", "A uniform 3D bed at the paper's eps_mf = 0.475 gives %.3f m/s with the same drag law (Wen-Yu)."
          % analyses[0]["bracket"]["uniform_0475"], ""]
    for a in analyses:
        name = "%s.png" % a["name"]
        figure(a, os.path.join(folder, name))
        L += ["## %s (%s)" % (model_name(a), a["name"]), "", "![%s](%s/%s)" % (a["name"], rel, name), ""]
        if a.get("rest_velocity") is not None:
            wake = a.get("wake_acceleration")
            L += ["The resting-contact rule of the hard-sphere fix in these runs: rest_velocity %g m/s, "
                  "wake_acceleration %s m/s^2." % (a["rest_velocity"], "%g" % wake if wake is not None
                                                   else "1 (the fix's default; not recorded)"), ""]
        Us = sorted({U for c in a["curves"].values() for U in c["U"]})
        header = ["seed"] + ["%.2f" % U for U in Us] + ["U_mf [m/s]"]
        body = []
        for seed, c in sorted(a["curves"].items(), key=lambda kv: (kv[0] is None, kv[0])):
            vals = dict(zip(c["U"], zip(c["dp"], c["std"])))
            body.append([str(seed)] + ["%.1f (%.1f)" % vals[U] if U in vals else "" for U in Us]
                        + ["%.3f" % c["umf"] if c.get("umf") else c.get("note", "–")])
        # the pressure drop at each U over the seeds
        if len(a["curves"]) > 1:
            over = []
            for U in Us:
                x = iv.t_interval([c["dp"][c["U"].index(U)] for c in a["curves"].values() if U in c["U"]])
                over.append(iv.text(x, "%.1f"))
            body.append(["over the seeds"] + over + [iv.text(a["umf"], "%.3f")])
        L += ["Pressure drop [Pa] (mean after %g s, in brackets the std of the series):" % START_UP, ""]
        L += table(header, body) + [""]
    L += ["## Reading", "", discussion(), "",
          "To repeat: `cases/wachem2001/umf_sweep --strategy A --seeds \"2001 2002 2003\" --jobs 2` (and `--strategy B`, "
          "`--strategy 3D`); `--list` prints the runs and the estimate, `--collect-only` re-reads existing runs.", ""]
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n".join(L) + "\n")
    ensemble.write_records(records, json_path)


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return out + ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("sweeps", nargs="+", help="sweep folders (runs U<U>-s<SEED>)")
    ap.add_argument("--page", default=None, help="the page from all sweeps, e.g. docs/validation/umf.md")
    ap.add_argument("--json", default=None, help="records (default: the page's name with .json)")
    a = ap.parse_args(argv)
    try:
        analyses = [analyse(s) for s in a.sweeps]
        if a.page:
            page(analyses, a.page, a.json or os.path.splitext(a.page)[0] + ".json")
            print("umf.py: %s" % a.page)
        else:
            for s, an in zip(a.sweeps, analyses):
                page([an], os.path.join(s, "umf.md"), os.path.join(s, "umf.json"))
                print("umf.py: %s" % os.path.join(s, "umf.md"))
        for an in analyses:
            print("%s: U_mf = %s m/s" % (model_name(an), iv.text(an["umf"], "%.3f")))
    except (bedstats.PostError, OSError, KeyError, ValueError) as e:
        print("umf.py: %s" % e, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
