#!/usr/bin/env python3
"""The page of cases/wachem2001/frequency_study (issue 19 item 4): the study's points (one factor
changed from the reference at a time), each over its seeds, against the reference:

    /usr/bin/python3 cases/wachem2001/post/frequency.py RUNS_DIR --out docs/validation/frequency.md

A run RUNS_DIR/<point>-s<SEED> belongs to the point whose name gives that folder name (POINTS of
the driver). For each point and statistic: the mean over the seeds with its 95 % t interval, and
the difference to the reference with Welch's interval; a factor moves a statistic when that
interval excludes zero (intervals.py). The performance study's single-run claims are confirmed
when their value lies inside the point's interval.
"""
import argparse
import datetime
import importlib.machinery
import importlib.util
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bedstats as bs  # noqa: E402
import ensemble  # noqa: E402
import intervals as iv  # noqa: E402
import report_figures as rf  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DRIVER = os.path.join(os.path.dirname(HERE), "frequency_study")
DISCUSSION_FILE = os.path.join(HERE, "frequency_discussion.md")
DISCUSSION_3D = os.path.join(HERE, "sensitivity_3d_discussion.md")
STUDIED = ("pressure_frequency_45mm", "pressure_peak_width_45mm", "bed_height_mean", "pressure_std_45mm",
           "bed_height_std", "pressure_drop")
# the statistics of the table, the summary and the figures, with their names in the summary
SHOWN = {"pressure_frequency_45mm": "the dominant frequency", "pressure_peak_width_45mm": "the peak width",
         "bed_height_mean": "the bed height", "pressure_std_45mm": "the pressure std",
         "pressure_drop": "the pressure drop"}


def driver():
    """The driver's POINTS and CLAIMS (one list for both)."""
    loader = importlib.machinery.SourceFileLoader("frequency_study", DRIVER)
    spec = importlib.util.spec_from_loader("frequency_study", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def packing_of(run):
    """(area fraction, packed height [m]) of a 2D run's settled bed, measured here from its file as
    ./settle measures it (bedcase/packing.py: the bulk solids fraction over 25-75 % of the top, the
    height where it falls to half); a sphere in a slab one d_p deep fills 2/3 of its disc, so the
    area fraction is 1.5 times the solids fraction. (None, None) for 3D runs or beds not found."""
    bed = run.get("bed")
    if not bed or not os.path.isfile(bed) or int(run.get("dimension", 2)) != 2:
        return None, None
    sys.path.insert(0, os.path.dirname(HERE))
    from bedcase import beddata, packing  # noqa: E402
    b = beddata.BedData(bed)
    m = packing.measure(b.positions, float(run.get("diameter")), float(run.get("width")), float(run.get("diameter")))
    return 1.5 * m["bulk_solids_fraction"], m["height"]


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return out + ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]


def discussion(path=DISCUSSION_FILE):
    try:
        return open(path, encoding="utf-8").read().strip()
    except OSError:
        return "<!-- no reading yet: %s -->" % path


def write(runs_dir, out, column="2D"):
    mod = driver()
    points = mod.POINTS_3D if column == "3D" else mod.POINTS
    by_slug = {mod.slug(p[0]): p for p in points}
    cases = []
    for name in sorted(os.listdir(runs_dir)) if os.path.isdir(runs_dir) else []:
        m = re.match(r"^(.*)-s(\d+)$", name)
        case = os.path.join(runs_dir, name)
        if m and m.group(1) in by_slug and os.path.exists(bs.bed_csv_path(case)) \
                and (bs.read_run_json(case) or {}).get("finished"):
            cases.append(case)
    runs = ensemble.collect(cases)
    groups = ensemble.group(runs, lambda r: by_slug[re.match(r"^(.*)-s\d+$", r.name).group(1)][0])
    stats = {p: ensemble.intervals_of(rs, STUDIED) for p, rs in groups.items()}
    ref = stats.get("reference")
    folder = os.path.splitext(out)[0]
    os.makedirs(folder, exist_ok=True)
    rel = os.path.basename(folder)
    written = []
    times = sorted({r.get("end_time") for r in runs if r.summary})
    res = sorted({(r.stats.get("pressure_45mm_fluctuation_spectrum") or {}).get("resolution_hz") for r in runs if r.summary} - {None})
    title, reference = (("# The 3D column's sensitivity (issue 17 item 4)", "the 3D column at U = 0.9 m/s") if column == "3D"
                        else ("# What sets the dominant frequency (issue 19 item 4)",
                              "the 2D bed, strategy A at U = 0.9 m/s with the conservative coupling"))
    L = [title, "",
         "Written by `cases/wachem2001/frequency_study%s` (post/frequency.py) on %s from %d run(s); edit the generator, "
         "not the numbers. The reference is %s; each "
         "point changes one factor and is run from the same seeds' settled beds. Runs of %s s (the first 1 s is the "
         "start-up), spectral resolution %s Hz. Each statistic is the mean over the seeds with its 95 %% Student t "
         "interval; a factor moves a statistic when Welch's 95 %% interval of the difference to the reference excludes "
         "zero (marked **real**)."
         % (" --column 3D" if column == "3D" else "", datetime.date.today().isoformat(), len(runs), reference,
            "/".join("%g" % t for t in times) or "–",
            "/".join("%.2f" % r for r in res) or "–"), ""]
    rows = []
    moved = {s: [] for s in STUDIED}
    for name, factor, _, bed, what in points:
        x = stats.get(name)
        if x is None:
            rows.append([name, factor, "not run"] + [""] * (len(SHOWN) + 1))
            continue
        row = [name, factor, str(len(groups[name]))]
        for s in SHOWN:
            spec = {"m": "%.4f", "Pa": "%.1f"}.get(ensemble.BY_NAME[s].unit, "%.2f")
            c = iv.text(x[s], spec)
            if ref is not None and name != "reference":
                d = iv.difference(x[s], ref[s])
                if d["difference"] is not None:
                    c += "; %s%s" % (iv.text({"mean": d["difference"], "low": d["low"], "high": d["high"]}, spec.replace("%", "%+", 1)),
                                     " **real**" if d["real"] else "")
                    if d["real"]:
                        moved[s].append("%s (%s)" % (name, (spec.replace("%", "%+", 1)) % d["difference"]))
            row.append(c)
        packs = [packing_of(r) for r in groups[name]]
        packs = [p for p in packs if p[0] is not None]
        row.append("%s / %s m" % (iv.text(iv.t_interval([p[0] for p in packs]), "%.3f"),
                                  iv.text(iv.t_interval([p[1] for p in packs]), "%.4f")) if packs else "–")
        rows.append(row)
    L += table(["point", "factor", "seeds", "dominant frequency [Hz]; minus the reference's",
                "peak FWHM [Hz]; minus the reference's", "bed height (cells) [m]; minus the reference's",
                "pressure std at 45 mm [Pa]; minus the reference's", "pressure drop [Pa]; minus the reference's",
                "settled beds: area fraction / packed height"], rows)
    L += ["", "## Which factors move what, beyond the seed interval", ""]
    for s, label in SHOWN.items():
        L.append("* %s: %s." % (label[0].upper() + label[1:], "; ".join(moved[s]) if moved[s] else
                                "no factor (every difference lies within its interval)"))
    rows = []
    if column != "3D":
        L += ["", "## The performance study's single runs, with seeds", "",
              "Confirmed when the single run's value lies inside the point's 95 % interval over seeds.", ""]
    for name, value in sorted(mod.CLAIMS.items() if column != "3D" else []):
        x = (stats.get(name) or {}).get("pressure_frequency_45mm")
        if not x or x.get("mean") is None:
            rows.append([name, "%.2f" % value, "not run", "", ""])
            continue
        d = iv.difference(x, iv.literature(value))
        verdict = "no interval" if d["real"] is None else ("refuted" if d["real"] else "confirmed")
        r = iv.difference(x, ref["pressure_frequency_45mm"]) if ref else {"real": None}
        rows.append([name, "%.2f" % value, iv.text(x, "%.2f"), verdict,
                     "–" if r["real"] is None else ("yes" if r["real"] else "no")])
    if rows:
        L += table(["point", "single 3 s run [Hz]", "with seeds [Hz]", "the single run's value", "differs from the reference"], rows)
    L += ["", "## Figures", ""]
    order = [p[0] for p in points if p[0] in stats]
    for s in SHOWN:
        name = rf.factor_figure(folder, "%s.png" % s, [(p, stats[p][s]) for p in order], s, written,
                                reference=(ref or {}).get(s))
        L += ["![%s](%s/%s)" % (s, rel, name), ""]
    L += ["## Points", ""] + ["- **%s** (%s): %s." % (p[0], p[1], p[4]) for p in points]
    L += ["", "## Reading", "", discussion(DISCUSSION_3D if column == "3D" else DISCUSSION_FILE), ""]
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n".join(L) + "\n")
    return len(runs), written


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs")
    ap.add_argument("--out", required=True)
    ap.add_argument("--column", default="2D", choices=("2D", "3D"))
    a = ap.parse_args(argv)
    try:
        n, written = write(a.runs, a.out, a.column)
    except bs.PostError as e:
        print("frequency.py: %s" % e, file=sys.stderr)
        return 2
    print("frequency.py: %s (%d runs, %d figures)" % (a.out, n, len(written)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
