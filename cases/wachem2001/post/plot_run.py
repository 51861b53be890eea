#!/usr/bin/env python3
"""Figures and statistics of one wachem2001 run, after van Wachem et al. (2001), section 5:

    fig4_energy.png     translational and rotational energy of the particles (Fig. 4)
    fig5_snapshots.png  ten equidistant particle snapshots over one bubble cycle (Fig. 5)
    fig6_pressure.png   pressure fluctuation at 45 mm, a window of up to 3 s (Fig. 6)
    fig7_psd.png        Welch PSD of the pressure at 45 mm (Fig. 7)
    fig8_voidage.png    plane-averaged SOLIDS fraction at 45 mm (Fig. 8)
    fig9_height.png     bed height (Fig. 9)
    wall_time.png       where the wall time of a gas step goes
    summary.json, summary.txt   every statistic (null with a reason where not computable)

At U = 0.9 m/s the experiment's digitised series (bedstats.DIGITISED_DIR) are overlaid and
their statistics computed with the same functions (cases/wachem2001/post/bedstats.py, whose
docstring states the transient, resampling and spectral conventions).

Runs at the end of cases/wachem2001/run and on its own over existing output:

    /usr/bin/python3 cases/wachem2001/post/plot_run.py CASE [--transient T] [--experiment DIR]

Output goes to CASE/plots/.
"""
import argparse
import json
import os
import re
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bedstats as bs  # noqa: E402
import bed_surface  # noqa: E402

DPI = 90
WINDOW = 3.0               # s, the length of the sample windows of Figs. 6, 8, 9 (the paper's ~3 s)
EXPERIMENT_U = 0.9         # m/s, the velocity of the digitised series
PAPER_FREQUENCY = 3.0      # Hz, "approximately 3 Hz" (section 5, on Fig. 7)
EXPERIMENT_PRESSURE_DROP = 480.0  # Pa, section 5
CELLS_DEFINITION = ("the solver's (bed.csv bedHeight): from the top down, the first height where the plane average "
                    "of 1 - eps_g over the rows of gas cells reaches 0.2625, half the packed bed's 0.525")


# --------------------------------------------------------------------------- run description
def _read_text(path):
    try:
        with open(path) as f:
            return f.read()
    except OSError:
        return None


def describe_run(case, d):
    """What the run was: run.json where present, else what the case files say (older runs)."""
    run = bs.read_run_json(case)
    keys = ("name", "strategy", "preset", "U", "collisions", "particles", "particles_strategy_count", "seed", "drag",
            "averaging", "end_time", "dt", "wall_seconds", "cpu_seconds", "git_commit", "started", "finished",
            "dimension", "cells_x", "cells_y", "cells_z", "front_back", "smoothing", "smoothing_length", "coupling",
            "width", "depth", "weight_per_area")
    info = {k: (run or {}).get(k) for k in keys}
    info["name"] = info["name"] or os.path.basename(os.path.abspath(case))
    info["run_json"] = run is not None
    if info.get("strategy") is None:
        m = re.search(r'^\s*porosity\s+"?(\w+)"?\s*;', _read_text(os.path.join(case, "constant", "couplingProperties")) or "", re.M)
        info["strategy"] = m.group(1) if m else None
    if info.get("U") is None:
        m = re.search(r"^\s*superficialVelocity\s+\(\s*\S+\s+(\S+)\s+\S+\s*\)", _read_text(os.path.join(case, "constant", "transportProperties")) or "", re.M)
        info["U"] = float(m.group(1)) if m else None
    if info.get("dt") is None:
        m = re.search(r"^\s*deltaT\s+([-+.\deE]+)\s*;", _read_text(os.path.join(case, "system", "controlDict")) or "", re.M)
        info["dt"] = float(m.group(1)) if m else None
    if info.get("collisions") is None:
        m = re.search(r"^\s*include\s+in\.collisions\.(\w+)", _read_text(os.path.join(case, "in.liggghts")) or "", re.M)
        info["collisions"] = m.group(1) if m else None
    if info.get("particles_strategy_count") is not None and info.get("particles") != info["particles_strategy_count"]:
        info["particles_note"] = ("%s particles; the strategy's count rule gives %s"
                                  % (info.get("particles"), info["particles_strategy_count"]))
    if info.get("particles") is None:
        info["particles"] = int(d["particles"][0])
    for k in ("U", "dt", "end_time", "wall_seconds"):
        if info.get(k) is not None:
            info[k] = float(info[k])
    return info


def particle_timestep(case):
    """LIGGGHTS' timestep [s]: run.json's particle_dt, else the last `timestep` command echoed in
    log.liggghts, else the one in the collisions file that in.liggghts includes; else None."""
    run = bs.read_run_json(case) or {}
    if run.get("particle_dt"):
        return float(run["particle_dt"])
    for text in (_read_text(os.path.join(case, "log.liggghts")), None):
        if text is None:
            m = re.search(r"^\s*include\s+(\S+)", _read_text(os.path.join(case, "in.liggghts")) or "", re.M)
            text = _read_text(os.path.join(case, m.group(1))) if m else None
        found = re.findall(r"^\s*timestep\s+([-+.\deE]+)\s*$", text or "", re.M)
        if found:
            return float(found[-1])
    return None


def column_width(case, points):
    m = re.search(r"^\s*width\s+([-+.\deE]+)\s*;", _read_text(os.path.join(case, "system", "blockMeshDict")) or "", re.M)
    return float(m.group(1)) if m else float(points[:, 0].max())


# ------------------------------------------------------------------------------------ analysis
def series_statistics(t, y):
    """Mean, std and spectral peak of one uniformly sampled series (same for sim and experiment)."""
    spectrum, peak = bs.spectral_peak(t, y)
    return bs.mean_std(t, y), peak, spectrum


def analyse(case, transient=None, experiment_dir=bs.DIGITISED_DIR):
    d = bs.read_bed_csv(case)
    info = describe_run(case, d)
    t_all = d["time"]
    end = float(t_all[-1])
    rule = ("given on the command line" if transient is not None else
            "default: the first %g s, or a quarter of the run if shorter" % bs.DEFAULT_TRANSIENT)
    transient = float(transient) if transient is not None else bs.default_transient(end)
    if transient < 0 or transient >= end:
        raise bs.PostError("--transient %g: must be >= 0 s and below the run's end, %g s" % (transient, end))

    series = {}   # name -> (t, y) uniform, after the transient
    def prepare(name, values):
        tu, yu = bs.resample_uniform(t_all, values)
        series[name] = bs.discard_transient(tu, yu, transient)
        series[name + "_all"] = (tu, yu)

    p45 = d["p_45mm"]
    prepare("pressure_drop", d["pressureDrop"])
    prepare("pressure_45mm", p45)
    p_mean = float(series["pressure_45mm"][1].mean()) if len(series["pressure_45mm"][1]) else float(p45.mean())
    series["pressure_45mm_fluctuation"] = (series["pressure_45mm"][0], series["pressure_45mm"][1] - p_mean)
    series["pressure_45mm_fluctuation_all"] = (series["pressure_45mm_all"][0], series["pressure_45mm_all"][1] - p_mean)
    prepare("solids_fraction_45mm", 1.0 - d["gasFraction_45mm"])
    prepare("bed_height", d["bedHeight"])
    prepare("kinetic_energy", d["kineticEnergy"])
    prepare("rotational_energy", d["rotationalEnergy"])

    stats, spectra = {}, {}
    stats["pressure_drop_pa"] = bs.mean_std(*series["pressure_drop"])
    for key, unit in (("pressure_45mm_fluctuation", "pa"), ("solids_fraction_45mm", "1"), ("bed_height", "m")):
        ms, peak, spectrum = series_statistics(*series[key])
        stats["%s_%s" % (key, unit)] = ms
        stats["%s_spectrum" % key] = peak
        spectra[key] = spectrum
    stats["pressure_45mm_psd_slope"] = bs.psd_slope(spectra["pressure_45mm_fluctuation"])
    stats["gas_fraction_45mm_mean"] = (None if stats["solids_fraction_45mm_1"]["mean"] is None
                                       else 1.0 - stats["solids_fraction_45mm_1"]["mean"])
    ke = bs.mean_std(*series["kinetic_energy"])
    re_ = bs.mean_std(*series["rotational_energy"])
    stats["kinetic_energy_j"], stats["rotational_energy_j"] = ke, re_
    stats["rotational_over_translational"] = (re_["mean"] / ke["mean"] if ke["mean"] else None)
    n = d["particles"]
    stats["particles"] = {"first": int(n[0]), "last": int(n[-1]), "min": int(n.min()),
                          "lost": int(n[0] - n.min())}
    stats["clamped_cells_max"] = int(d["clampedCells"].max())

    # wall time per gas step (s), over the averaged part
    keep = t_all >= transient
    wall = {k: float(d[c][keep].mean()) for k, c in (("gas", "wallGas"), ("particles", "wallParticles"), ("exchange", "wallExchange"))}
    wall["total"] = sum(wall.values())
    wall_info = {"per_gas_step_s": wall, "gas_dt_s": info.get("dt"),
                 "wall_s_per_simulated_s_from_steps": wall["total"] / info["dt"] if info.get("dt") else None,
                 "wall_seconds": info.get("wall_seconds"),
                 "wall_s_per_simulated_s": (info["wall_seconds"] / end) if info.get("wall_seconds") else None}

    # the bed height from the particle dumps, two more definitions (bed_surface.py)
    stats["bed_height_definitions"] = dump_height_statistics(case, info, transient, series)

    # the experiment, same functions, nothing discarded (module docstring of bedstats)
    experiment = None
    if info.get("U") is not None and abs(info["U"] - EXPERIMENT_U) < 1e-9:
        experiment, exp_series, exp_spectra = experiment_statistics(experiment_dir)
        series.update(exp_series)
        spectra.update(exp_spectra)

    summary = {"case": os.path.abspath(case), "run": info, "simulated_time_s": end,
               "transient_s": transient, "transient_rule": rule, "averaged_s": end - transient,
               "sampling_hz": float(1.0 / np.mean(np.diff(t_all))), "resampled_hz": bs.RESAMPLE_RATE,
               "statistics": stats, "experiment": experiment, "wall": wall_info,
               "paper": {"dominant_frequency_hz": PAPER_FREQUENCY,
                         "experiment_pressure_drop_pa": EXPERIMENT_PRESSURE_DROP}}
    return summary, series, spectra


def experiment_statistics(experiment_dir=bs.DIGITISED_DIR):
    """The digitised experiment's statistics through the same functions as a run's, nothing
    discarded: (record, {'exp_' + key: (t, y)}, {'exp_' + key: spectrum})."""
    digitised = bs.read_digitised(experiment_dir)
    if not digitised:
        return {"source": None, "note": "no digitised series in %s" % experiment_dir}, {}, {}
    experiment = {"source": os.path.abspath(experiment_dir), "U": EXPERIMENT_U, "transient_s": 0.0}
    series, spectra = {}, {}
    for key, unit in (("pressure_45mm_fluctuation", "pa"), ("solids_fraction_45mm", "1"), ("bed_height", "m")):
        if key not in digitised:
            continue
        tu, yu = bs.resample_uniform(*digitised[key])
        # above the digitised points' Nyquist frequency the spectrum is that of the
        # linear interpolation, not of the bed
        nyquist = float(0.5 / np.median(np.diff(digitised[key][0])))
        experiment["%s_nyquist_hz" % key] = nyquist
        series["exp_" + key] = (tu, yu)
        ms, peak, spectrum = series_statistics(tu, yu)
        experiment["%s_%s" % (key, unit)] = ms
        experiment["%s_spectrum" % key] = peak
        spectra["exp_" + key] = spectrum
        experiment["%s_span_s" % key] = [float(tu[0]), float(tu[-1])]
        if key == "pressure_45mm_fluctuation":
            experiment["pressure_45mm_psd_slope"] = bs.psd_slope(spectrum, fmax=min(bs.PSD_SLOPE_FMAX, nyquist))
    return experiment, series, spectra


def dump_height_statistics(case, info, transient, series):
    """Mean, std and spectral peak of the bed height by each definition of bed_surface.py from the
    particle dumps (after the transient), beside the solver's; {'note': why not} without dumps."""
    dt_p = particle_timestep(case)
    width, depth = info.get("width"), info.get("depth")
    dimension = int(info.get("dimension") or 2)
    if not bs.particle_dumps(case):
        return {"note": "no particle dumps in %s/post" % case}
    if dt_p is None or width is None or (dimension == 3 and depth is None):
        return {"note": "the dumps' times or the column's width/depth are unknown (run.json particle_dt, width, depth)"}
    heights = bed_surface.dump_heights(case, float(width), float(depth or 0.0), dimension, dt_p)
    out = {"definitions": {"cells": CELLS_DEFINITION,
                           "dense_layer": "particles' plane-averaged solids fraction in slabs of one d_p, from the top down "
                                          "the highest reaching half the packed bed's (post/bed_surface.py)",
                           "front_edge": "video-like edge of the bed seen from the front (post/bed_surface.py)"},
           "dump_interval_s": float(np.median(np.diff(heights["time"]))) if len(heights["time"]) > 1 else None}
    for key in ("dense_layer", "front_edge"):
        t, h = heights["time"], heights[key]
        if len(t) < 2:
            out[key] = {"note": "fewer than two dumps"}
            continue
        tu, hu = bs.resample_uniform(t, h)
        tu, hu = bs.discard_transient(tu, hu, transient)
        series["bed_height_" + key] = (tu, hu)
        if len(tu) < 2:
            out[key] = {"note": "no dump after the transient"}
            continue
        ms, peak, _ = series_statistics(tu, hu)
        out[key] = {"mean": ms["mean"], "std": ms["std"], "note": ms.get("note"), "spectrum": peak}
    return out


def not_meaningful(summary):
    """[(statistic, reason)] of every statistic that carries a note."""
    out = []
    for scope in ("statistics", "experiment"):
        for k, v in (summary.get(scope) or {}).items():
            if isinstance(v, dict) and v.get("note"):
                out.append(("%s.%s" % (scope, k), v["note"]))
            elif isinstance(v, dict) and v.get("fwhm_note"):
                out.append(("%s.%s (peak width)" % (scope, k), v["fwhm_note"]))
    return out


# ------------------------------------------------------------------------------------- figures
def shade_transient(ax, transient):
    ax.axvspan(0, transient, color="0.9", lw=0, label="start-up, not averaged")


def window_of(t, length=WINDOW):
    """The last `length` seconds of t (all of it if shorter)."""
    return t >= max(t[0], t[-1] - length)


def overlay(ax, series, key, scale=1.0, label_sim="lecosim", label_exp="experiment (digitised)"):
    """Simulated window and, if present, the experiment, both against time since their start."""
    t, y = series[key]
    w = window_of(t)
    ax.plot(t[w] - t[w][0], scale * y[w], lw=0.9, color="C0",
            label="%s, %.2f-%.2f s" % (label_sim, t[w][0], t[w][-1]))
    if "exp_" + key in series:
        te, ye = series["exp_" + key]
        ax.plot(te - te[0], scale * ye, lw=0.9, color="k", alpha=0.8,
                label="%s, %.2f-%.2f s" % (label_exp, te[0], te[-1]))
    ax.set_xlabel("time since the start of the window [s]")
    ax.legend(fontsize=7, loc="upper right")


def fig_energy(out, series, summary):
    t, ke = series["kinetic_energy_all"]
    _, rot = series["rotational_energy_all"]
    fig, ax = plt.subplots(figsize=(7, 3.2))
    ax.semilogy(t, np.maximum(ke, 1e-12), lw=0.8, label="translational")
    ax.semilogy(t, np.maximum(rot, 1e-12), lw=0.8, label="rotational")
    shade_transient(ax, summary["transient_s"])
    r = summary["statistics"]["rotational_over_translational"]
    ax.set_title("particle energies (Fig. 4); mean rotational / translational = %s"
                 % ("%.3g" % r if r is not None else "n/a"), fontsize=9)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("energy [J]")
    ax.legend(fontsize=7)
    save(fig, out, "fig4_energy.png")


def series_figure(out, series, key, ylabel, title, name):
    """One simulated series with the experiment's overlaid (Figs. 6 and 9)."""
    fig, ax = plt.subplots(figsize=(7, 3.2))
    overlay(ax, series, key)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    save(fig, out, name)


def fig_pressure(out, series, summary):
    s = summary["statistics"]["pressure_45mm_fluctuation_pa"]
    series_figure(out, series, "pressure_45mm_fluctuation", "p(45 mm) - mean [Pa]",
                  "pressure fluctuation at 45 mm (Fig. 6); lecosim std %s Pa" % fmt(s["std"], "%.1f"),
                  "fig6_pressure.png")


def fig_psd(out, spectra, summary):
    fig, ax = plt.subplots(figsize=(6, 4))
    for key, colour, label, peak in (
            ("pressure_45mm_fluctuation", "C0", "lecosim", summary["statistics"]["pressure_45mm_fluctuation_spectrum"]),
            ("exp_pressure_45mm_fluctuation", "k", "experiment (digitised)",
             (summary.get("experiment") or {}).get("pressure_45mm_fluctuation_spectrum"))):
        s = spectra.get(key)
        if not s or s.get("f") is None:
            continue
        f, p = s["f"][1:], s["psd"][1:]
        if key.startswith("exp_"):
            nyquist = summary["experiment"]["pressure_45mm_fluctuation_nyquist_hz"]
            f, p = f[f <= nyquist], p[f <= nyquist]
            label += " up to its Nyquist %.0f Hz" % nyquist
        ax.loglog(f, p, color=colour, lw=0.9,
                  label="%s (resolution %.2f Hz)" % (label, s["resolution_hz"]))
        if peak and peak.get("frequency_hz"):
            ax.axvline(peak["frequency_hz"], color=colour, ls=":", lw=0.8)
    ax.axvline(PAPER_FREQUENCY, color="C3", ls="--", lw=0.8, label="paper: ~3 Hz")
    ax.set_xlim(0.2, 100)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("PSD of p(45 mm) [Pa$^2$/Hz]")
    note = summary["statistics"]["pressure_45mm_fluctuation_spectrum"].get("note")
    ax.set_title("PSD of the pressure at 45 mm (Fig. 7, Welch)" + ("\n" + wrap(note) if note else ""), fontsize=8)
    ax.legend(fontsize=7)
    save(fig, out, "fig7_psd.png")


def fig_voidage(out, series, summary):
    fig, ax = plt.subplots(figsize=(7, 3.2))
    overlay(ax, series, "solids_fraction_45mm",
            label_sim="lecosim 1 - eps_g (3D gas fraction the gas sees)",
            label_exp="experiment (light intensity)")
    ax.set_ylabel("solids fraction at 45 mm [-]")
    ax.set_title("plane-averaged SOLIDS volume fraction at 45 mm (Fig. 8)", fontsize=9)
    save(fig, out, "fig8_voidage.png")


def fig_height(out, series, summary):
    s = summary["statistics"]["bed_height_m"]
    fig, ax = plt.subplots(figsize=(7, 3.2))
    overlay(ax, series, "bed_height", label_sim="lecosim, cells")
    t0 = series["bed_height"][0][window_of(series["bed_height"][0])][0]
    for key, colour in (("dense_layer", "C1"), ("front_edge", "C2")):
        if "bed_height_" + key in series:
            t, y = series["bed_height_" + key]
            w = t >= t0
            ax.plot(t[w] - t0, y[w], lw=0.8, color=colour, label="lecosim, %s (dumps)" % key.replace("_", " "))
    ax.legend(fontsize=7, loc="upper right")
    ax.set_ylabel("bed height [m]")
    ax.set_title("bed height (Fig. 9); lecosim (cells) %s +- %s m" % (fmt(s["mean"], "%.3f"), fmt(s["std"], "%.3f")), fontsize=9)
    save(fig, out, "fig9_height.png")


def fig_wall(out, d_series, summary):
    w = summary["wall"]["per_gas_step_s"]
    fig, ax = plt.subplots(figsize=(5, 3))
    names = ["gas", "particles", "exchange"]
    ax.bar(names, [1e3 * w[k] for k in names], color=["C0", "C1", "C2"])
    ax.set_ylabel("wall time per gas step [ms]")
    ax.set_title("wall time per gas step, after the start-up: total %.2f ms" % (1e3 * w["total"]), fontsize=9)
    save(fig, out, "wall_time.png")


def fig_snapshots(out, case, series, summary):
    """Ten equidistant snapshots over one bubble cycle (Fig. 5); returns the snapshot record."""
    record = {"times": None, "dump_times": None, "period_s": None, "period_from": None, "note": None}
    dumps = bs.particle_dumps(case)
    dt_p = particle_timestep(case)
    if not dumps:
        record["note"] = "no particle dumps in %s/post" % case
        return record
    if dt_p is None:
        record["note"] = "LIGGGHTS timestep not found in log.liggghts or in.collisions.*: dump times unknown"
        return record
    peak = summary["statistics"]["pressure_45mm_fluctuation_spectrum"]
    spectrum_note = peak.get("note") or ""
    if peak.get("frequency_hz") and not spectrum_note.startswith("not"):
        period, src = 1.0 / peak["frequency_hz"], "1 / dominant frequency of p(45 mm)"
    else:
        period, src = 1.0 / PAPER_FREQUENCY, "1 / the paper's ~3 Hz (this run's spectrum is not meaningful)"
    record["period_s"], record["period_from"] = period, src
    t, h = series["bed_height_all"]
    try:
        times = bs.bubble_cycle(t, h, period, summary["transient_s"])
    except bs.PostError as e:
        record["note"] = str(e)
        return record
    dump_t = np.array([s * dt_p for s, _ in dumps])
    chosen = [int(np.argmin(abs(dump_t - x))) for x in times]
    record["times"] = times.tolist()
    record["dump_times"] = [float(dump_t[i]) for i in chosen]
    record["max_offset_s"] = float(max(abs(dump_t[chosen] - times)))
    if len(set(chosen)) < len(chosen) or max(abs(dump_t[chosen] - times)) > 0.75 * (times[1] - times[0]):
        record["note"] = ("dumps every %.3g s are too sparse for snapshots %.3g s apart: some snapshots "
                          "repeat or stand far from their time" % (np.median(np.diff(dump_t)), times[1] - times[0]))
    frames = [bs.read_particle_vtk(dumps[i][1]) for i in chosen]
    width = column_width(case, frames[0]["points"])
    top = max(0.2, 1.05 * max(float(f["points"][:, 1].max()) for f in frames))
    fig, axes = plt.subplots(1, len(frames), figsize=(1.0 * len(frames), 1.0 * top / width + 0.4))
    for ax, frame, tt in zip(axes, frames, record["dump_times"]):
        xy = frame["points"][:, :2]
        dia = 2 * np.asarray(frame.get("radius", np.full(len(xy), 7.725e-4)))
        # not antialiased: black on white only, which keeps the PNG small
        ax.add_collection(EllipseCollection(dia, dia, np.zeros_like(dia), units="xy", offsets=xy,
                                            transOffset=ax.transData, facecolors="k", edgecolors="none",
                                            antialiased=False))
        ax.set_xlim(0, width)
        ax.set_ylim(0, top)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_xlabel("%.2f" % tt, fontsize=7)
    view = ", seen from the front (x-y, the whole depth)" if (summary["run"].get("dimension") or 2) == 3 else ""
    fig.suptitle("particles over one bubble cycle (Fig. 5)%s, period %.3f s (%s); time [s]"
                 % (view, period, src), fontsize=7)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.08, top=0.9, wspace=0.08)
    save(fig, out, "fig5_snapshots.png", tight=False)
    return record


def fmt(x, f):
    return f % x if x is not None else "n/a"


def wrap(text, width=90):
    words, lines, line = text.split(), [], ""
    for w in words:
        if len(line) + len(w) + 1 > width:
            lines.append(line)
            line = w
        else:
            line = (line + " " + w).strip()
    return "\n".join(lines + [line])


def save(fig, out, name, tight=True):
    if tight:
        fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=DPI)
    plt.close(fig)


# -------------------------------------------------------------------------------------- output
def summary_lines(summary):
    s, e, r = summary["statistics"], summary.get("experiment") or {}, summary["run"]
    L = ["run: %s (strategy %s, U = %s m/s, %s collisions, %s particles, seed %s)"
         % (summary["case"], r.get("strategy"), r.get("U"), r.get("collisions"), r.get("particles"), r.get("seed")),
         "bed: %sD%s, mesh %s x %s x %s cells%s; smoothing %s, coupling %s; weight on the distributor %s Pa"
         % (r.get("dimension") or 2, " (preset %s)" % r["preset"] if r.get("preset") else "",
            r.get("cells_x"), r.get("cells_y"), r.get("cells_z") or 1,
            ", front and back %s" % r["front_back"] if r.get("front_back") not in (None, "empty") else "",
            r.get("smoothing"), r.get("coupling"), fmt(r.get("weight_per_area"), "%.1f")),
         "simulated %.3f s; start-up discarded %.3f s (%s); averaged %.3f s"
         % (summary["simulated_time_s"], summary["transient_s"], summary["transient_rule"], summary["averaged_s"])]
    def ms(x, f):
        return "%s +- %s" % (fmt(x.get("mean"), f), fmt(x.get("std"), f)) if x else "n/a"
    def pk(x):
        if not x:
            return "n/a"
        return "%s Hz (FWHM %s Hz, resolution %s Hz)" % (fmt(x.get("frequency_hz"), "%.2f"), fmt(x.get("fwhm_hz"), "%.2f"), fmt(x.get("resolution_hz"), "%.2f"))
    L += ["pressure drop: %s Pa (experiment %g Pa)" % (ms(s["pressure_drop_pa"], "%.1f"), EXPERIMENT_PRESSURE_DROP),
          "pressure fluctuation at 45 mm: std %s Pa; dominant frequency %s" % (fmt(s["pressure_45mm_fluctuation_pa"]["std"], "%.1f"), pk(s["pressure_45mm_fluctuation_spectrum"])),
          "solids fraction at 45 mm: %s; spectral peak %s" % (ms(s["solids_fraction_45mm_1"], "%.3f"), pk(s["solids_fraction_45mm_spectrum"])),
          "pressure PSD slope %s-%s Hz: %s" % (fmt(s["pressure_45mm_psd_slope"].get("fmin_hz"), "%g"), fmt(s["pressure_45mm_psd_slope"].get("fmax_hz"), "%g"), fmt(s["pressure_45mm_psd_slope"].get("slope"), "%.2f")),
          "bed height (cells): %s m; spectral peak %s" % (ms(s["bed_height_m"], "%.4f"), pk(s["bed_height_spectrum"]))]
    for key in ("dense_layer", "front_edge"):
        b = (s.get("bed_height_definitions") or {}).get(key)
        if b:
            L.append("bed height (%s, from the dumps): %s m; spectral peak %s" % (key.replace("_", " "), ms(b, "%.4f"), pk(b.get("spectrum"))))
    L += [
          "energies: translational %s J, rotational %s J, ratio %s" % (fmt(s["kinetic_energy_j"]["mean"], "%.3g"), fmt(s["rotational_energy_j"]["mean"], "%.3g"), fmt(s["rotational_over_translational"], "%.3g")),
          "particles: %d at the start, %d at the end, %d lost; clamped cells at most %d"
          % (s["particles"]["first"], s["particles"]["last"], s["particles"]["lost"], s["clamped_cells_max"])]
    if e.get("source"):
        L += ["experiment (%s, same functions, nothing discarded):" % e["source"],
              "  pressure fluctuation at 45 mm: std %s Pa; dominant frequency %s" % (fmt(e.get("pressure_45mm_fluctuation_pa", {}).get("std"), "%.1f"), pk(e.get("pressure_45mm_fluctuation_spectrum"))),
              "  solids fraction at 45 mm: %s; spectral peak %s" % (ms(e.get("solids_fraction_45mm_1"), "%.3f"), pk(e.get("solids_fraction_45mm_spectrum"))),
              "  bed height: %s m; spectral peak %s" % (ms(e.get("bed_height_m"), "%.4f"), pk(e.get("bed_height_spectrum"))),
              "  pressure PSD slope %s-%s Hz: %s" % (fmt((e.get("pressure_45mm_psd_slope") or {}).get("fmin_hz"), "%g"), fmt((e.get("pressure_45mm_psd_slope") or {}).get("fmax_hz"), "%.3g"), fmt((e.get("pressure_45mm_psd_slope") or {}).get("slope"), "%.2f"))]
    elif e.get("note"):
        L.append("experiment: %s" % e["note"])
    w = summary["wall"]
    L.append("wall time per gas step: %.3f ms (gas %.3f, particles %.3f, exchange %.3f ms); %s wall s per simulated s; run wall time %s s"
             % tuple([1e3 * w["per_gas_step_s"][k] for k in ("total", "gas", "particles", "exchange")]
                     + [fmt(w["wall_s_per_simulated_s"] or w["wall_s_per_simulated_s_from_steps"], "%.1f"), fmt(w["wall_seconds"], "%.0f")]))
    sn = summary.get("snapshots") or {}
    L.append("snapshots (Fig. 5): %s" % (("at %s s" % ", ".join("%.2f" % x for x in sn["dump_times"])) if sn.get("dump_times") else "none"))
    bad = not_meaningful(summary)
    if bad:
        L.append("not meaningful or not computed:")
        L += ["  %s: %s" % b for b in bad]
    return L


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case")
    ap.add_argument("--transient", type=float, default=None,
                    help="start-up time discarded before averaging [s] (default: %g s, or a quarter "
                         "of the run if shorter)" % bs.DEFAULT_TRANSIENT)
    ap.add_argument("--experiment", default=bs.DIGITISED_DIR,
                    help="folder of the digitised experiment series (default %(default)s)")
    a = ap.parse_args(argv)
    try:
        summary, series, spectra = analyse(a.case, a.transient, a.experiment)
    except bs.PostError as e:
        print("plot_run.py: %s" % e, file=sys.stderr)
        return 2
    out = os.path.join(a.case, "plots")
    os.makedirs(out, exist_ok=True)
    fig_energy(out, series, summary)
    fig_pressure(out, series, summary)
    fig_psd(out, spectra, summary)
    fig_voidage(out, series, summary)
    fig_height(out, series, summary)
    fig_wall(out, series, summary)
    try:
        summary["snapshots"] = fig_snapshots(out, a.case, series, summary)
    except bs.PostError as e:
        summary["snapshots"] = {"times": None, "note": str(e)}
    if summary["snapshots"].get("note"):
        summary["statistics"]["snapshots"] = {"note": summary["snapshots"]["note"]}
    summary["figures"] = sorted(f for f in os.listdir(out) if f.endswith(".png"))
    safe = bs.json_safe(summary)
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(safe, f, indent=1, allow_nan=False)
    lines = summary_lines(safe)
    with open(os.path.join(out, "summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print("plots in %s" % out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
