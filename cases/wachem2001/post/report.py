#!/usr/bin/env python3
"""The validation report of the wachem2001 bed: the runs of the matrix (the 3D column, the 2D
strategies A, B, C with either coupling, strategy C with the paper's 4080 particles; each at
U = 0.8, 0.9, 1.0 m/s and several seeds) against van Wachem et al. (2001) and its experiment,
every statistic as the mean with its 95 % interval over the runs:

    /usr/bin/python3 cases/wachem2001/post/report.py RUNS... --out docs/validation/wachem2001.md
                     [--json docs/validation/wachem2001.json] [--umf docs/validation/umf.json]

Each RUNS is a run (holding postProcessing/lecosim/bed.csv) or a folder of runs. A run without
plots/summary.json, or with one older than its bed.csv, is post-processed first (plot_run.py).
Runs are grouped by model (run.json: dimension, strategy, particles, coupling) and velocity.
Figures go to the folder named like the page without .md; the records to --json (default: the
page's name with .json). Every statistic comes from bedstats.py, for the runs and the
experiment's digitised series alike; the intervals, differences and goals from intervals.py and
goals.py.
"""
import argparse
import datetime
import json
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bedstats as bs  # noqa: E402
import ensemble  # noqa: E402
import goals  # noqa: E402
import intervals as iv  # noqa: E402
import paper  # noqa: E402
import plot_run  # noqa: E402
import report_figures as rf  # noqa: E402

DISCUSSION_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "discussion.md")
MODEL_ORDER = ("3D", "A", "B", "C", "C4080", "XuYu", "A paper", "B paper", "C paper", "C4080 paper", "XuYu paper")
FIGURE_STATISTICS = ("pressure_drop", "pressure_std_45mm", "pressure_frequency_45mm", "pressure_peak_width_45mm",
                     "pressure_psd_slope_45mm", "solids_fraction_mean_45mm", "solids_fraction_std_45mm",
                     "solids_fraction_frequency_45mm", "bed_height_mean", "bed_height_std", "bed_height_frequency",
                     "bed_height_mean_dense_layer", "bed_height_mean_front_edge", "rotational_over_translational")
RUN_FIGURES = ("fig4_energy.png", "fig5_snapshots.png")


def discussion(section, path=DISCUSSION_FILE):
    """The maintainers' reading of a section, from post/discussion.md (blocks headed
    '<!-- section: NAME -->'); the numbers stay generated, the interpretation is written by hand."""
    try:
        text = open(path, encoding="utf-8").read()
    except OSError:
        return "<!-- discussion of %s: none in %s -->" % (section, path)
    marker = "<!-- section: %s -->" % section
    if marker not in text:
        return "<!-- discussion of %s: none in %s -->" % (section, path)
    return text.split(marker, 1)[1].split("<!-- section:", 1)[0].strip()


def model_key(m):
    return (MODEL_ORDER.index(m) if m in MODEL_ORDER else len(MODEL_ORDER), m)


def label_of(model):
    base, _, coupling = model.partition(" ")
    name = {"3D": "3D column", "C4080": "C, 4080 particles"}.get(base, base)
    if base == "3D":
        return name
    return "%s (%s)" % (name, "paper coupling" if coupling == "paper" else "conservative")


def strategy_of(model):
    return model.split()[0].replace("C4080", "C")


def coupling_of(model):
    if model.startswith("3D"):
        return None
    return "paper" if model.endswith(" paper") else "conservative"


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return out


def cell(x, spec="%.3g"):
    """An interval for a table: 'mean [low, high]', '(blocks)' where over blocks of one run,
    '(1 run)' without an interval, '(*)' when runs were left out as not meaningful."""
    if x is None or x.get("mean") is None:
        return "–"
    t = iv.text(x, spec)
    if x.get("method") == iv.BLOCKS_METHOD:
        t += " (blocks)"
    elif x.get("low") is None and x.get("n") == 1:
        t += " (1 run)"
    if x.get("not_meaningful"):
        t += " (*)"
    return t


SPEC = {"Pa": "%.1f", "Hz": "%.2f", "m": "%.4f", "-": "%.3g"}


def spec_of(statistic):
    return SPEC.get(ensemble.BY_NAME[statistic].unit, "%.3g")


# --------------------------------------------------------------------------- the paper's values
def paper_value(strategy, U, statistic):
    """The paper's simulated value of a statistic (strategy A, B or C), or None."""
    if statistic == "pressure_drop" and U == 0.9:
        return paper.PRESSURE_DROP_0_9[strategy]
    if statistic == "bed_height_mean" and (strategy, U) in paper.TABLE_2:
        return paper.TABLE_2[(strategy, U)][0]
    if statistic == "bed_height_std" and (strategy, U) in paper.TABLE_2:
        return paper.TABLE_2[(strategy, U)][1]
    if statistic == "pressure_frequency_45mm" and U == 0.9:
        return paper.FREQUENCY
    return None


def experiment_value(U, statistic, digitised):
    """The experiment's value: section 5 and Table 2 where they give it, else the digitised series
    (U = 0.9 m/s only): (value, source) or (None, None)."""
    if statistic == "pressure_drop" and U == 0.9:
        return paper.PRESSURE_DROP_0_9["experiment"], "section 5"
    if statistic == "bed_height_mean" and ("experiment", U) in paper.TABLE_2:
        return paper.TABLE_2[("experiment", U)][0], "Table 2"
    if statistic == "bed_height_std" and ("experiment", U) in paper.TABLE_2:
        return paper.TABLE_2[("experiment", U)][1], "Table 2"
    if U == 0.9 and statistic in digitised:
        return digitised[statistic]["mean"], "digitised"
    return None, None


# ------------------------------------------------------------------------------------- records
def json_records(intervals_by, digitised, umf):
    """The records of docs/validation/wachem2001.json (ensemble.record; schema in
    ensemble.validate_records)."""
    out = []
    for (model, U), stats in sorted(intervals_by.items(), key=lambda kv: (model_key(kv[0][0]), kv[0][1])):
        for name, x in stats.items():
            if name in ensemble.HEIGHT_DEFINITIONS:
                base, definition = ensemble.HEIGHT_DEFINITIONS[name]
            elif ensemble.BY_NAME[name].json:
                base, definition = name, ("cells" if name.startswith("bed_height") else None)
            else:
                continue
            if x.get("mean") is None:
                continue
            out.append(ensemble.record(strategy_of(model), U, base, x, ensemble.BY_NAME[name].unit,
                                       coupling=coupling_of(model), particles=x.get("particles"),
                                       definition=definition, source="lecosim runs",
                                       over="blocks of one run" if x.get("method") == iv.BLOCKS_METHOD else "runs"))
    for U in paper.VELOCITIES:
        for name in ensemble.JSON_STATISTICS:
            if name == "umf":
                continue
            v, src = experiment_value(U, name, digitised)
            if v is not None:
                out.append(ensemble.record("experiment", U, name, iv.literature(v), ensemble.BY_NAME[name].unit,
                                           source=src if src != "digitised" else "digitised series, same functions as the runs",
                                           definition="video" if name.startswith("bed_height_m") or name == "bed_height_std" else None))
        if U == 0.9:
            for name in ("bed_height_mean", "bed_height_std"):
                if name in digitised:
                    out.append(ensemble.record("experiment", U, name, digitised[name], "m", definition="video",
                                               source="digitised Fig. 9 (2 s), same functions as the runs"))
        for s in paper.STRATEGIES:
            for name in ("pressure_drop", "bed_height_mean", "bed_height_std", "pressure_frequency_45mm"):
                v = paper_value(s, U, name)
                if v is not None:
                    out.append(ensemble.record("paper " + s, U, name, iv.literature(v), ensemble.BY_NAME[name].unit,
                                               particles=paper.PARTICLES[s],
                                               source={"pressure_drop": "section 5", "pressure_frequency_45mm":
                                                       "section 5: approximately 3 Hz"}.get(name, "Table 2")))
    out.append(ensemble.record("experiment", None, "umf", iv.literature(paper.UMF_MEASURED), "m/s", source="measured (paper)"))
    out.append(ensemble.record("Ergun", None, "umf", iv.literature(paper.UMF_ERGUN), "m/s", source="Ergun's equation (paper)"))
    out += [r for r in umf if r.get("strategy") not in ("experiment", "Ergun")]
    return out


def umf_interval(umf, model):
    """The model's U_mf interval from the umf records (strategy and coupling), or None."""
    for r in umf:
        if r.get("statistic") == "umf" and r.get("strategy") == strategy_of(model) \
                and r.get("coupling") in (None, coupling_of(model)) and not (model.startswith("C4080") != (r.get("particles") == 4080)):
            return {"mean": r["mean"], "low": r.get("low"), "high": r.get("high"), "n": r.get("runs", 0)}
    return None


# --------------------------------------------------------------------------------------- page
def write_report(runs, out, json_path, experiment_dir, umf, transient=None):
    folder = os.path.splitext(out)[0]
    os.makedirs(folder, exist_ok=True)
    rel = os.path.basename(folder)
    log, written = [], []
    collected = ensemble.collect(runs, transient, experiment_dir, log)
    ok = [r for r in collected if r.summary]
    groups = ensemble.group(ok, lambda r: (r.model, r.U))
    models = sorted({m for m, _ in groups}, key=model_key)
    velocities = sorted({U for _, U in groups if U is not None})
    by = {}
    for key, rs in groups.items():
        by[key] = ensemble.intervals_of(rs)
        for x in by[key].values():
            x["particles"] = rs[0].get("particles")
        if len(rs) == 1:   # one run: intervals over blocks of its series where the statistic allows
            for name, b in ensemble.block_intervals(rs[0], [s for s in by[key]]).items():
                if b.get("low") is not None:
                    b["particles"] = rs[0].get("particles")
                    by[key][name] = b
    exp_record, exp_series, exp_spectra = plot_run.experiment_statistics(experiment_dir)
    digitised = ensemble.experiment_values(exp_record)

    L = ["# Validation: the wachem2001 bed against van Wachem et al. (2001)", "",
         "Written by `cases/wachem2001/report` (post/report.py) on %s from %d run(s) in %d group(s); edit the "
         "generator, not the numbers. Paper: van Wachem, van der Schaaf, Schouten, Krishna, van den Bleek, Powder "
         "Technology 2001 (Table 2, section 5, Figs. 4-9). The numbers are also in [%s](%s), one record per model, "
         "velocity and statistic."
         % (datetime.date.today().isoformat(), len(collected), len(groups), os.path.basename(json_path),
            os.path.relpath(json_path, os.path.dirname(out))), ""]
    L += how_section()
    L += goals_section(models, by, digitised, umf)
    L += side_by_side_section(models, by, digitised, velocities, {k: len(v) for k, v in groups.items()})
    L += paper_section(models, by)
    L += figures_section(models, by, digitised, velocities, folder, rel, written, groups, exp_spectra, exp_record, exp_series)
    L += heights_section(models, by, velocities, groups)
    L += run_figures_section(models, groups, folder, rel, written)
    L += runs_section(collected)
    L += short_section(ok)

    with open(out, "w", encoding="utf-8") as fh:
        fh.write("\n".join(L) + "\n")
    ensemble.write_records(json_records(by, digitised, umf), json_path)
    for p in written:
        if os.path.getsize(p) > rf.MAX_FIGURE_BYTES:
            print("report.py: warning: %s is %d kB (> %d kB)" % (p, os.path.getsize(p) // 1024, rf.MAX_FIGURE_BYTES // 1024),
                  file=sys.stderr)
    return log, written


def how_section():
    return ["## How the numbers are made", "",
            "* Runs: each model (the 3D column; the 2D strategies with the conservative or the paper's coupling) at "
            "each velocity is run from independently settled beds (`--seed`: the loose rows the bed settled from), "
            "all else equal. Each run's first %g s (or a quarter of a shorter run) is the start-up and is discarded; "
            "the statistics of the rest come from `bedstats.py`, for the runs and the experiment's digitised series "
            "alike (resampled to %g Hz; Welch spectra with 4 s segments, 0.25 Hz resolution, when 8 s remain, else "
            "three segments of half the series; dominant frequency: the highest peak from %g to %g Hz; FWHM "
            "interpolated; a pure tone is %.2f bins wide)."
            % (bs.DEFAULT_TRANSIENT, bs.RESAMPLE_RATE, bs.MIN_PEAK_FREQUENCY, bs.MAX_PEAK_FREQUENCY, bs.HANN_FWHM_BINS),
            "* Intervals: every statistic is the mean over the runs with its 95 %% interval by Student's t over the "
            "runs' values (mean ± t(0.975, n-1) s/√n); '(1 run)' has none. Where a group has one run, the means and "
            "standard deviations carry an interval over independent blocks of its series instead, marked '(blocks)': "
            "blocks of %g integrated autocorrelation times (Sokal's window), at least %g s (intervals.py)."
            % (iv.BLOCK_FACTOR, iv.MIN_BLOCK_S),
            "* A difference is called real only when its 95 % interval excludes zero: Welch's t interval for two "
            "groups of runs, our interval against a value from the literature. A goal is met when the whole "
            "interval lies inside its band, missed when it lies wholly outside, undecided when it straddles an edge.",
            "* The experiment (U = 0.9 m/s): 480 Pa (section 5), Table 2 (bed height from video over 60 s at all "
            "three velocities) and the digitised series of Figs. 6, 8, 9 (3 s of pressure: 0.67 Hz resolution; 2 s "
            "of solids fraction and height: 1 Hz; above their points' Nyquist frequency, 12-15 Hz, the spectrum is "
            "the interpolation's). They are single measurements: no interval.",
            "* Bed height, three definitions: **cells**, the solver's (bed.csv): from the top down the first height "
            "where the plane average of 1 - eps_g over the rows of gas cells reaches 0.2625 (half the packed 0.525); "
            "**dense layer**: the same criterion on the particles' own solids fraction in slabs one d_p thick "
            "(every 0.1 d_p; 2D: the discs' area fraction against half of 0.7215, the area fraction eq. 17 maps to "
            "0.525); **front edge**: video-like, the bed seen from the front through its depth, the edge where the "
            "coverage smoothed over 3 d_p falls to half the bed's (post/bed_surface.py). The experiment's Table 2 "
            "is from video, closest to the front edge.",
            "* Table 2 at U = 1.0 m/s prints std 0.332, 0.180, 0.298 m for A, B, C; read as 0.032, 0.018, 0.029 m.",
            "* (*): runs whose value of that statistic is flagged not meaningful (too short) were left out.", ""]


def goals_section(models, by, digitised, umf):
    L = ["## Goals against the experiment (issue 17 item 5)", ""]
    if not models:
        return L + ["no runs.", ""]
    for model in models:
        by_U = {U: stats for (m, U), stats in by.items() if m == model}
        rows = goals.evaluate(by_U, digitised, umf_interval(umf, model))
        L += ["### %s" % label_of(model), ""]
        body = []
        for r in rows:
            measured, diff = goals.measured_text(r)
            note = "; ".join(x for x in (r.get("note"), r.get("resolution")) if x)
            body.append(["**%s**" % r["goal"] if r.get("summary") else r["goal"], r.get("target", ""),
                         "" if r.get("summary") else measured, "" if r.get("summary") else diff,
                         "**%s**" % r["verdict"], note])
        L += table(["goal", "target", "measured, mean [95 % interval]", "difference", "verdict", "note"], body) + [""]
    return L + [discussion("goals"), ""]


SIDE_STATISTICS = ("pressure_drop", "pressure_std_45mm", "pressure_frequency_45mm", "pressure_peak_width_45mm",
                   "pressure_psd_slope_45mm", "solids_fraction_mean_45mm", "solids_fraction_std_45mm",
                   "solids_fraction_frequency_45mm", "bed_height_mean", "bed_height_std", "bed_height_frequency",
                   "bed_height_mean_dense_layer", "bed_height_std_dense_layer", "bed_height_mean_front_edge",
                   "bed_height_std_front_edge", "rotational_over_translational")


def side_by_side_section(models, by, digitised, velocities, counts):
    L = ["## Side by side: experiment, the paper's A/B/C, our 2D strategies and our 3D column", ""]
    for U in sorted(set(paper.VELOCITIES) | set(velocities)):
        present = [m for m in models if (m, U) in by]
        header = ["statistic", "experiment"] + ["paper %s" % s for s in paper.STRATEGIES] + [label_of(m) for m in present]
        rows = []
        for name in SIDE_STATISTICS:
            spec = spec_of(name)
            v, src = experiment_value(U, name, digitised)
            e = "–" if v is None else "%s (%s)" % (spec % v, src)
            if U == 0.9 and name in ("bed_height_mean", "bed_height_std") and name in digitised:
                e += "; %s (digitised)" % (spec % digitised[name]["mean"])
            if name == "pressure_frequency_45mm" and U == 0.9:
                res = (digitised.get(name) or {}).get("resolution_hz")
                e += "; ~3 (text)" + ("; resolution %.2f" % res if res else "")
            ps = []
            for s in paper.STRATEGIES:
                pv = paper_value(s, U, name)
                ps.append("–" if pv is None else ("~3" if name == "pressure_frequency_45mm" else spec % pv))
            rows.append(["%s [%s]" % (ensemble.BY_NAME[name].label, ensemble.BY_NAME[name].unit), e] + ps
                        + [cell(by[(m, U)].get(name), spec) for m in present])
        runs = ["runs", ""] + [""] * len(paper.STRATEGIES) + [str(counts[(m, U)]) for m in present]
        rows.append(runs)
        L += ["### U = %.1f m/s" % U, ""] + table(header, rows) + [""]
    return L + [discussion("side_by_side"), ""]


def paper_section(models, by):
    """Issue 19 item 3: the paper's own numbers against our runs with either coupling."""
    L = ["## The paper's own simulations (issue 19): reproduced within the run-to-run interval?", "",
         "A paper value counts as reproduced when it lies inside our 95 % interval (the difference is not real).", ""]
    rows = []
    for s in paper.STRATEGIES:
        for U in paper.VELOCITIES:
            for name in ("pressure_drop", "bed_height_mean", "bed_height_std", "pressure_frequency_45mm"):
                pv = paper_value(s, U, name)
                if pv is None:
                    continue
                for m in [m for m in models if strategy_of(m) == s and not m.startswith("3D")]:
                    x = by.get((m, U), {}).get(name)
                    if not x or x.get("mean") is None:
                        continue
                    d = iv.difference(x, iv.literature(pv))
                    verdict = ("no interval" if d["real"] is None else ("not reproduced" if d["real"] else "reproduced"))
                    spec = spec_of(name)
                    rows.append([s, U, ensemble.BY_NAME[name].label, ("~3" if name == "pressure_frequency_45mm" else spec % pv),
                                 label_of(m), cell(x, spec), iv.text({"mean": d["difference"], "low": d["low"], "high": d["high"]},
                                                                    spec.replace("%", "%+", 1)), verdict])
    if not rows:
        return L + ["no 2D runs.", ""]
    L += table(["strategy", "U [m/s]", "statistic", "paper", "our model", "ours", "ours - paper", "verdict"], rows)
    return L + ["", discussion("paper"), ""]


def figures_section(models, by, digitised, velocities, folder, rel, written, groups, exp_spectra, exp_record, exp_series):
    L = ["## Figures: each statistic against U, with the 95 % intervals", ""]
    if not models:
        return L + ["no runs.", ""]
    for name in FIGURE_STATISTICS:
        fig = rf.quantity_figure(folder, name, by, models, velocities or paper.VELOCITIES, digitised, written, label_of)
        L += ["![%s](%s/%s)" % (name, rel, fig), ""]
    # Figs. 6-9 at 0.9 m/s: the spectra of every run, the series of the lowest seed's, all through
    # plot_run.analyse (the same code as each run's own figures)
    spectra, analysed = {}, []
    for m in models:
        for k, r in enumerate(sorted(groups.get((m, 0.9), []), key=lambda r: r.get("seed", 0))):
            _, series, sp = plot_run.analyse(r.case, r.summary.get("transient_s"))
            spectra.setdefault(m, []).append(sp["pressure_45mm_fluctuation"])
            if k == 0:
                analysed.append((m, r.name, series))
    if analysed:
        fig = rf.series_figure(folder, analysed, exp_series, written, label_of)
        L += ["![series](%s/%s)" % (rel, fig), ""]
    if spectra:
        nyq = (exp_record or {}).get("pressure_45mm_fluctuation_nyquist_hz") or 0.0
        fig = rf.psd_figure(folder, spectra, exp_spectra.get("exp_pressure_45mm_fluctuation"), nyq, written, label_of)
        L += ["![psd](%s/%s)" % (rel, fig), ""]
    return L + [discussion("figures"), ""]


def heights_section(models, by, velocities, groups):
    L = ["## Bed height by definition", "",
         "Cells: the solver's rows of gas cells; dense layer and front edge: from the particle dumps (every 0.02 s; "
         "definitions above). The experiment's Table 2 comes from video.", ""]
    rows = []
    for m in models:
        for U in velocities:
            x = by.get((m, U))
            if not x:
                continue
            e = paper.TABLE_2[("experiment", U)] if ("experiment", U) in paper.TABLE_2 else (None, None)
            rows.append([label_of(m), U] + [cell(x.get(n), "%.4f") for n in (
                "bed_height_mean", "bed_height_mean_dense_layer", "bed_height_mean_front_edge", "bed_height_std",
                "bed_height_std_dense_layer", "bed_height_std_front_edge")]
                + ["%.3f ± %.3f" % e if e[0] is not None else "–"])
            # is the front edge different from the cells' height? The same runs: a paired difference
            d = ensemble.paired_difference(groups[(m, U)], "bed_height_mean_front_edge", "bed_height_mean")
            rows[-1].append(cell(d, "%+.4f") + ("" if d.get("low") is None else (", real" if d["real"] else ", not real")))
    L += table(["model", "U [m/s]", "mean: cells", "dense layer", "front edge", "std: cells", "dense layer", "front edge",
                "experiment (Table 2)", "front edge - cells"], rows)
    return L + ["", discussion("heights"), ""]


def run_figures_section(models, groups, folder, rel, written):
    L = ["## Fig. 4 and Fig. 5 at U = 0.9 m/s (one run per model, the lowest seed)", ""]
    any_ = False
    for m in models:
        rs = sorted(groups.get((m, 0.9), []), key=lambda r: r.get("seed", 0))
        if not rs:
            continue
        r = rs[0]
        L += ["### %s: %s" % (label_of(m), r.name), ""]
        for name in RUN_FIGURES:
            src = os.path.join(r.case, "plots", name)
            if os.path.exists(src):
                dst = os.path.join(folder, "%s_%s" % (r.name, name))
                shutil.copyfile(src, dst)
                written.append(dst)
                L.append("![%s](%s/%s)" % (name, rel, os.path.basename(dst)))
                any_ = True
        sn = r.summary.get("snapshots") or {}
        if sn.get("dump_times"):
            L += ["", "Fig. 5 snapshots at %s s (period %.3f s, %s)." % (
                ", ".join("%.2f" % x for x in sn["dump_times"]), sn["period_s"], sn["period_from"])]
        L.append("")
    if not any_:
        L += ["no run at 0.9 m/s with figures.", ""]
    return L + [discussion("runs"), ""]


def runs_section(collected):
    L = ["## Runs and their cost", ""]
    rows, cpu, wall, per = [], 0.0, 0.0, {}
    for r in collected:
        rec = r.record
        if not r.summary:
            rows.append([r.name, "failed: %s" % r.error] + [""] * 10)
            continue
        c, w, t = rec.get("cpu_seconds"), rec.get("wall_seconds"), rec.get("end_time")
        cpu += c or 0.0
        wall += w or 0.0
        if c and t:
            a = per.setdefault(r.model, [0.0, 0.0])
            a[0] += c
            a[1] += t
        rows.append([r.name, label_of(r.model), r.U, r.get("seed", "?"), r.get("particles"), "%.2f" % r.summary["simulated_time_s"],
                     "%.2f" % r.summary["transient_s"], "%.0f" % w if w else "–", "%.0f" % c if c else "–",
                     "%.1f" % (c / t) if c and t else "–", (rec.get("git_commit") or "")[:10]])
    L += table(["run", "model", "U [m/s]", "seed", "particles", "simulated [s]", "start-up [s]", "wall [s]", "CPU [s]",
                "CPU s per simulated s", "commit"], rows)
    L += ["", "These %d runs took %s of CPU time (%s of wall time added over the runs, which ran side by side); "
          "with two runs at a time on this 2-core machine that is about %s of wall time."
          % (len(collected), duration(cpu), duration(wall), duration(cpu / 2)), ""]
    if per:
        rows = [[label_of(m), "%.1f" % (c / t), duration(c / t * 11 * 9)] for m, (c, t) in sorted(per.items(), key=lambda kv: model_key(kv[0]))]
        L += ["Cost per model (CPU s per simulated s, from run.json) and what the full set of that model costs "
              "(3 velocities x 3 seeds x 11 s):", ""]
        L += table(["model", "CPU s per simulated s", "CPU time of 9 runs of 11 s"], rows) + [""]
    L += ["Cheaper subsets: `cases/wachem2001/report --strategies \"A B C\" --couplings conservative --seeds \"2001 2002 "
          "2003\"` (the 2D matrix of one coupling), `--velocities 0.9` (one velocity), `--time 6` (5 s after the "
          "start-up: 0.4 Hz resolution), `--strategies 3D`; `--list` prints the runs and the estimate without running.", ""]
    return L


def duration(seconds):
    return "%.1f h" % (seconds / 3600.0) if seconds >= 5400 else "%.0f min" % (seconds / 60.0)


def short_section(ok):
    L = ["## Statistics the runs are too short for", ""]
    short = False
    for r in ok:
        for name, note in plot_run.not_meaningful(r.summary):
            if name.startswith("statistics."):
                L.append("* %s, %s: %s" % (r.name, name.split(".", 1)[1], note))
                short = True
    if not short:
        L.append("none")
    return L + [""]


def read_umf(paths):
    out = []
    for p in paths:
        if p and os.path.exists(p):
            with open(p, encoding="utf-8") as f:
                out += json.load(f)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", help="run folders or folders of runs")
    ap.add_argument("--out", required=True, help="the markdown page, e.g. docs/validation/wachem2001.md")
    ap.add_argument("--json", default=None, help="the records (default: the page's name with .json)")
    ap.add_argument("--umf", action="append", default=None,
                    help="U_mf records of umf_sweep (default: umf.json beside the page, if present); repeatable")
    ap.add_argument("--experiment", default=bs.DIGITISED_DIR, help="digitised experiment series (default %(default)s)")
    ap.add_argument("--transient", type=float, default=None, help="start-up discarded [s] for runs post-processed here")
    a = ap.parse_args(argv)
    if not a.out.endswith(".md"):
        print("report.py: --out %s: expected a markdown file name ending in .md" % a.out, file=sys.stderr)
        return 2
    json_path = a.json or os.path.splitext(a.out)[0] + ".json"
    umf_paths = a.umf if a.umf is not None else [os.path.join(os.path.dirname(os.path.abspath(a.out)), "umf.json")]
    try:
        runs = ensemble.find_runs(a.runs)
        if not runs:
            print("report.py: no run (postProcessing/lecosim/bed.csv) in %s" % ", ".join(a.runs), file=sys.stderr)
            return 2
        os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
        log, written = write_report(runs, a.out, json_path, a.experiment, read_umf(umf_paths), a.transient)
    except bs.PostError as e:
        print("report.py: %s" % e, file=sys.stderr)
        return 2
    print("\n".join(log))
    print("report: %s and %s (%d runs, %d figures)" % (a.out, json_path, len(runs), len(written)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
