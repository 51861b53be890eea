"""Figures of the validation report (post/report.py): one figure per statistic against U with the
95 % intervals drawn, the experiment and the paper's values beside the models; the PSD of the
pressure at 45 mm (Fig. 7) averaged over each model's runs at 0.9 m/s.
"""
import os

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import ensemble  # noqa: E402
import paper  # noqa: E402

DPI = 90
MAX_FIGURE_BYTES = 150 * 1024
COLOURS = {"3D": "C3", "A": "C0", "B": "C1", "C": "C2", "C4080": "C4", "XuYu": "C5"}


def colour(model):
    return COLOURS.get(model.split()[0], "C7")


def marker(model):
    return "^" if model.endswith(" paper") else ("D" if model.startswith("3D") else "s")


def save(fig, folder, name, written):
    fig.tight_layout()
    path = os.path.join(folder, name)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    written.append(path)
    return name


def _bar(x):
    """yerr of an interval dict (zero-length bars where there is none)."""
    m = x["mean"]
    if x.get("low") is None:
        return [[0.0], [0.0]]
    return [[m - x["low"]], [x["high"] - m]]


def quantity_figure(folder, statistic, by_model, models, velocities, experiment, written, label_of):
    """statistic against U: each model's mean and 95 % interval over its runs (filled markers;
    a hollow marker: one run, no interval), the experiment (black) and the paper's A/B/C (open
    circles) where they give the statistic."""
    st = ensemble.BY_NAME[statistic]
    fig, ax = plt.subplots(figsize=(7.2, 4.2))
    n = max(1, len(models))
    drawn = False
    for k, model in enumerate(models):
        off = -0.03 + 0.06 * (k + 0.5) / n   # the models side by side right of the paper's points
        for U in velocities:
            x = by_model.get((model, U), {}).get(statistic)
            if not x or x.get("mean") is None:
                continue
            single = x.get("low") is None
            ax.errorbar([U + off], [x["mean"]], yerr=_bar(x), fmt=marker(model), color=colour(model), capsize=2,
                        ms=5, mfc="none" if single else colour(model), label=label_of(model))
            drawn = True
    # the experiment
    exp = []
    if statistic == "bed_height_mean":
        exp = [(U, paper.TABLE_2[("experiment", U)][0], "Table 2") for U in paper.VELOCITIES]
    elif statistic == "bed_height_std":
        exp = [(U, paper.TABLE_2[("experiment", U)][1], "Table 2") for U in paper.VELOCITIES]
    elif statistic == "pressure_drop":
        exp = [(0.9, paper.PRESSURE_DROP_0_9["experiment"], "section 5")]
    if statistic in experiment and statistic not in ("bed_height_mean", "bed_height_std"):
        exp.append((0.9, experiment[statistic]["mean"], "digitised"))
    elif statistic in ("bed_height_mean", "bed_height_std") and statistic in experiment:
        exp.append((0.9 - 0.05, experiment[statistic]["mean"], "digitised Fig. 9"))
    for U, v, src in exp:
        ax.plot([U], [v], "*", color="k", ms=10, label="experiment (%s)" % src)
        drawn = True
    # the paper's simulations
    for s in paper.STRATEGIES:
        pts = []
        if statistic == "bed_height_mean":
            pts = [(U, paper.TABLE_2[(s, U)][0]) for U in paper.VELOCITIES]
        elif statistic == "bed_height_std":
            pts = [(U, paper.TABLE_2[(s, U)][1]) for U in paper.VELOCITIES]
        elif statistic == "pressure_drop":
            pts = [(0.9, paper.PRESSURE_DROP_0_9[s])]
        for U, v in pts:
            ax.plot([U - 0.04], [v], "o", mfc="none", color=colour(s), ms=7, label="paper %s" % s)
            drawn = True
    if statistic == "pressure_frequency_45mm":
        ax.axhline(paper.FREQUENCY, color="k", ls="--", lw=0.8, label="paper: ~3 Hz")
    if statistic == "rotational_over_translational":
        ax.axhline(paper.ROTATIONAL_RATIO, color="k", ls="--", lw=0.8, label="paper: ~0.1 (Fig. 4)")
    h, l = ax.get_legend_handles_labels()
    uniq = dict(zip(l, h))
    if uniq:
        ax.legend(uniq.values(), uniq.keys(), fontsize=6, ncol=2, loc="best")
    ax.set_xlabel("superficial velocity U [m/s]")
    ax.set_ylabel("%s [%s]" % (st.label, st.unit))
    ticks = sorted(set(paper.VELOCITIES) | set(velocities))
    ax.set_xticks(ticks)
    ax.set_xlim(min(ticks) - 0.06, max(ticks) + 0.06)
    ax.set_title("%s: mean and 95 %% interval over runs (hollow: one run)" % st.label, fontsize=8)
    if not drawn:
        ax.text(0.5, 0.5, "no values", transform=ax.transAxes, ha="center")
    return save(fig, folder, "%s.png" % statistic, written)


def psd_figure(folder, spectra_by_model, experiment_spectrum, experiment_nyquist, written, label_of, U=0.9):
    """The PSD of p(45 mm) at U: each model's mean over its runs (a band from the lowest to the
    highest run), against the experiment's digitised series (up to its Nyquist frequency)."""
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for model, spectra in spectra_by_model.items():
        spectra = [s for s in spectra if s.get("f") is not None]
        if not spectra:
            continue
        f = spectra[0]["f"]
        same = [s["psd"] for s in spectra if len(s["f"]) == len(f) and np.allclose(s["f"], f)]
        p = np.array(same)
        m = f > 0
        ax.loglog(f[m], p.mean(axis=0)[m], lw=0.9, color=colour(model),
                  label="%s (%d run%s, res. %.2f Hz)" % (label_of(model), len(same), "s" if len(same) > 1 else "",
                                                         spectra[0]["resolution_hz"]))
        if len(same) > 1:
            ax.fill_between(f[m], p.min(axis=0)[m], p.max(axis=0)[m], color=colour(model), alpha=0.15, lw=0)
    if experiment_spectrum and experiment_spectrum.get("f") is not None:
        f, p = experiment_spectrum["f"], experiment_spectrum["psd"]
        m = (f > 0) & (f <= experiment_nyquist)
        ax.loglog(f[m], p[m], color="k", lw=1.0, label="experiment (res. %.2f Hz)" % experiment_spectrum["resolution_hz"])
    ax.axvline(paper.FREQUENCY, color="k", ls="--", lw=0.7, label="paper ~3 Hz")
    ax.axvline(5.0, color="0.6", ls=":", lw=0.7)
    ax.set_xlim(0.3, 100)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("PSD of p(45 mm) [Pa$^2$/Hz]")
    ax.set_title("U = %.1f m/s: PSD of the pressure at 45 mm (Fig. 7), mean of each model's runs" % U, fontsize=8)
    ax.legend(fontsize=6)
    return save(fig, folder, "psd_U%.1f.png" % U, written)


def factor_figure(folder, name, rows, statistic, written, reference=None, title=None):
    """A study's statistic against factor level: rows [(label, interval)], the reference's interval
    as a band."""
    st = ensemble.BY_NAME[statistic]
    fig, ax = plt.subplots(figsize=(max(6.0, 0.45 * len(rows) + 2), 4.0))
    xs = np.arange(len(rows))
    for i, (label, x) in enumerate(rows):
        if not x or x.get("mean") is None:
            continue
        single = x.get("low") is None
        ax.errorbar([i], [x["mean"]], yerr=_bar(x), fmt="s", color="C0", capsize=3, mfc="none" if single else "C0")
    if reference and reference.get("low") is not None:
        ax.axhspan(reference["low"], reference["high"], color="C0", alpha=0.12, lw=0, label="reference, 95 % interval")
        ax.legend(fontsize=7)
    if statistic == "pressure_frequency_45mm":
        ax.axhline(paper.FREQUENCY, color="k", ls="--", lw=0.8)
    ax.set_xticks(xs)
    ax.set_xticklabels([r[0] for r in rows], rotation=60, ha="right", fontsize=7)
    ax.set_ylabel("%s [%s]" % (st.label, st.unit), fontsize=8)
    ax.set_title(title or "%s by factor level: mean and 95 %% interval over seeds" % st.label, fontsize=8)
    return save(fig, folder, name, written)


SERIES = (("pressure_45mm_fluctuation", "p(45 mm) - mean [Pa]", "Fig. 6"),
          ("solids_fraction_45mm", "solids fraction at 45 mm [-]", "Fig. 8"),
          ("bed_height", "bed height (cells) [m]", "Fig. 9"))


def series_figure(folder, analysed, experiment_series, written, label_of, window=3.0, U=0.9):
    """Figs. 6, 8, 9 at U: the last `window` seconds of one run per model (analysed: [(model, run
    name, series of plot_run.analyse)]) beside the experiment's digitised series."""
    fig, axes = plt.subplots(len(SERIES), 1, figsize=(8, 7))
    for ax, (key, label, figname) in zip(axes, SERIES):
        for model, name, series in analysed:
            if key not in series:
                continue
            t, y = series[key]
            w = t >= max(t[0], t[-1] - window)
            ax.plot(t[w] - t[w][0], y[w], lw=0.8, color=colour(model), label="%s (%s)" % (label_of(model), name))
        exp = experiment_series.get("exp_" + key)
        if exp is not None:
            ax.plot(exp[0] - exp[0][0], exp[1], lw=1.0, color="k", label="experiment (digitised)")
        ax.set_ylabel(label, fontsize=8)
        ax.set_title(figname, fontsize=8)
        ax.legend(fontsize=6, loc="upper right")
    axes[-1].set_xlabel("time since the start of each window [s] (the last %g s of each run; the experiment's own)" % window)
    fig.suptitle("U = %.1f m/s: one run per model (the lowest seed) against the experiment" % U, fontsize=9)
    return save(fig, folder, "series_U%.1f.png" % U, written)
