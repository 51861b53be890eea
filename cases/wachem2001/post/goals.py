"""The goals of issue 17 item 5 against the experiment, each met, missed or undecided by the rules of
intervals.py (met: the whole 95 % interval inside the band; missed: wholly outside; undecided:
straddling an edge; one run: by its value, said so):

  pressure drop at U = 0.9 m/s within 5 % of 480 Pa (section 5);
  dominant pressure frequency at 45 mm within 0.3 Hz of the experiment's (the digitised 3 s of
    Fig. 6 through the same functions; both resolutions stated); beside it, against the paper's
    "approximately 3 Hz" (section 5, on Fig. 7), for information;
  standard deviation of the pressure at 45 mm within 20 % of the experiment's (the digitised
    series: 82 Pa);
  bed height within 5 % of Table 2 at each of 0.8, 0.9, 1.0 m/s (0.114, 0.120, 0.138 m), met when
    met at all three; growing with U: the growth from 0.8 to 1.0 m/s real and positive (Welch);
    its standard deviation within 30 % of Table 2's (0.009, 0.019, 0.019 m) at each velocity;
  U_mf within 10 % of 0.72 m/s (measured; Ergun 0.74 m/s) from cases/wachem2001/umf_sweep.
"""
import intervals as iv
import paper

EXPERIMENT_PRESSURE_DROP = paper.PRESSURE_DROP_0_9["experiment"]
EXPERIMENT_HEIGHT = {U: paper.TABLE_2[("experiment", U)] for U in paper.VELOCITIES}
EXPERIMENT_UMF = paper.UMF_MEASURED
PAPER_FREQUENCY = paper.FREQUENCY
PRESSURE_DROP_TOLERANCE = 0.05
FREQUENCY_TOLERANCE = 0.3               # Hz
PRESSURE_STD_TOLERANCE = 0.20
HEIGHT_TOLERANCE = 0.05
HEIGHT_STD_TOLERANCE = 0.30
UMF_TOLERANCE = 0.10
GOAL_U = 0.9


def _row(goal, target, result, unit, spec, resolution=None):
    return {"goal": goal, "target": target, "verdict": result["verdict"], "note": result.get("note"),
            "mean": result.get("mean"), "low": result.get("low"), "high": result.get("high"),
            "difference": result.get("difference"), "difference_low": result.get("difference_low"),
            "difference_high": result.get("difference_high"), "runs": result.get("runs"), "unit": unit, "spec": spec,
            "resolution": resolution}


def evaluate(by_U, experiment, umf=None):
    """The goals for one model. by_U: {U: {statistic: interval}} (ensemble.intervals_of per
    velocity); experiment: {statistic: literature} of the digitised series (ensemble.
    experiment_values); umf: an interval of the model's U_mf, or None. Returns [row]."""
    rows = []
    at = by_U.get(GOAL_U, {})
    dp = at.get("pressure_drop")
    rows.append(_row("pressure drop at 0.9 m/s within 5 % of 480 Pa", "480 ± 24 Pa",
                     iv.goal_within(dp, EXPERIMENT_PRESSURE_DROP, PRESSURE_DROP_TOLERANCE * EXPERIMENT_PRESSURE_DROP),
                     "Pa", "%.1f"))
    f_exp = (experiment.get("pressure_frequency_45mm") or {}).get("mean")
    f = at.get("pressure_frequency_45mm")
    res_sim = (f or {}).get("resolution_hz")
    res_exp = (experiment.get("pressure_frequency_45mm") or {}).get("resolution_hz")
    resolution = "resolution: runs %s Hz, experiment %s Hz" % (_fmt(res_sim, "%.2f"), _fmt(res_exp, "%.2f"))
    if f_exp is not None:
        rows.append(_row("dominant pressure frequency at 45 mm within 0.3 Hz of the experiment's",
                         "%.2f ± 0.3 Hz (digitised Fig. 6)" % f_exp, iv.goal_within(f, f_exp, FREQUENCY_TOLERANCE),
                         "Hz", "%.2f", resolution))
    rows.append(_row("(for information) the same against the paper's ~3 Hz", "3.0 ± 0.3 Hz (section 5)",
                     iv.goal_within(f, PAPER_FREQUENCY, FREQUENCY_TOLERANCE), "Hz", "%.2f", resolution))
    s_exp = (experiment.get("pressure_std_45mm") or {}).get("mean")
    if s_exp is not None:
        rows.append(_row("pressure std at 45 mm within 20 % of the experiment's", "%.1f ± %.1f Pa (digitised Fig. 6)"
                         % (s_exp, PRESSURE_STD_TOLERANCE * s_exp),
                         iv.goal_within(at.get("pressure_std_45mm"), s_exp, PRESSURE_STD_TOLERANCE * s_exp), "Pa", "%.1f"))
    heights, stds = [], []
    for U, (h, s) in sorted(EXPERIMENT_HEIGHT.items()):
        x = by_U.get(U, {})
        r = iv.goal_within(x.get("bed_height_mean"), h, HEIGHT_TOLERANCE * h)
        heights.append(r["verdict"])
        rows.append(_row("bed height at %.1f m/s within 5 %% of Table 2" % U, "%.3f ± %.4f m" % (h, HEIGHT_TOLERANCE * h),
                         r, "m", "%.4f"))
        r = iv.goal_within(x.get("bed_height_std"), s, HEIGHT_STD_TOLERANCE * s)
        stds.append(r["verdict"])
        rows.append(_row("bed height std at %.1f m/s within 30 %% of Table 2" % U, "%.3f ± %.4f m" % (s, HEIGHT_STD_TOLERANCE * s),
                         r, "m", "%.4f"))
    rows.append({"goal": "bed height within 5 % of Table 2 at all three velocities", "target": "", "summary": True,
                 "verdict": iv.combine(heights), "unit": "m", "spec": "%.4f"})
    rows.append({"goal": "bed height std within 30 % of Table 2 at all three velocities", "target": "", "summary": True,
                 "verdict": iv.combine(stds), "unit": "m", "spec": "%.4f"})
    growth = iv.difference(by_U.get(1.0, {}).get("bed_height_mean"), by_U.get(0.8, {}).get("bed_height_mean"))
    g = iv.goal_positive(growth)
    exp_growth = EXPERIMENT_HEIGHT[1.0][0] - EXPERIMENT_HEIGHT[0.8][0]
    rows.append({"goal": "bed height grows with U (1.0 against 0.8 m/s)", "target": "> 0 (experiment: +%.3f m)" % exp_growth,
                 "verdict": g["verdict"], "note": g.get("note"), "mean": growth.get("difference"),
                 "low": growth.get("low"), "high": growth.get("high"), "difference": growth.get("difference"),
                 "difference_low": growth.get("low"), "difference_high": growth.get("high"), "unit": "m", "spec": "%+.4f"})
    rows.append(_row("U_mf within 10 % of 0.72 m/s", "0.72 ± 0.072 m/s (measured; Ergun 0.74)",
                     iv.goal_within(umf, EXPERIMENT_UMF, UMF_TOLERANCE * EXPERIMENT_UMF), "m/s", "%.3f"))
    return rows


def _fmt(x, spec):
    return "n/a" if x is None else spec % x


def measured_text(row):
    """'mean [low, high]' and 'difference [low, high]' of a goal row."""
    spec = row.get("spec", "%.3g")
    if row.get("mean") is None:
        return "n/a", "n/a"
    m = iv.text({"mean": row["mean"], "low": row.get("low"), "high": row.get("high")}, spec)
    if row.get("difference") is None:
        return m, ""
    dspec = spec if spec.startswith("%+") else spec.replace("%", "%+", 1)
    d = iv.text({"mean": row["difference"], "low": row.get("difference_low"), "high": row.get("difference_high")}, dspec)
    return m, d
