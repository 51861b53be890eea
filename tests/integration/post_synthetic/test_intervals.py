#!/usr/bin/env python3
"""The uncertainty machinery of cases/wachem2001/post against numbers computed here:

* intervals.t_interval: the half-width equals scipy's t interval computed here, and over 4000 draws
  of normal samples (n = 3 and n = 8) the interval covers the true mean 95 % of the time (within
  four binomial standard errors);
* intervals.block_interval of AR(1) series x_k = phi x_{k-1} + e_k: the integrated autocorrelation
  time dt (1 + phi) / (1 - phi) and the standard error of the mean sqrt(var 2 tau_int / (2 T))
  = sqrt(var / (1 - phi^2) (1 + phi) / (1 - phi) / N) are recovered within 15 % (mean over draws);
* intervals.difference: "real" exactly when scipy's Welch test gives p < 0.05; against a literature
  value, real exactly when the value lies outside the interval;
* the goals' logic (met, missed, undecided, one run; combined over velocities; growth);
* ensemble.validate_records / write_records: the schema of docs/validation/wachem2001.json, each
  violation refused with a message naming the field, and strict JSON written;
* bed_surface: the dense-layer and front-edge bed heights of synthetic beds with a known surface
  (2D hexagonal discs, 3D simple cubic spheres, particles thrown above the bed, a bed whose
  surface is tilted), within 0.15 d_p;
* bedstats.psd_slope of series whose spectrum is a power law f^-alpha above 2 Hz: alpha recovered
  within 0.15.

usage: test_intervals.py   (exit code 0: pass)
"""
import json
import os
import sys
import tempfile

import numpy as np
from scipy import signal, stats

HERE = os.path.dirname(os.path.abspath(__file__))
POST = os.path.normpath(os.path.join(HERE, "..", "..", "..", "cases", "wachem2001", "post"))
sys.path.insert(0, POST)
import bed_surface  # noqa: E402
import bedstats as bs  # noqa: E402
import ensemble  # noqa: E402
import goals  # noqa: E402
import intervals as iv  # noqa: E402

failures = []


def check(ok, what):
    print("%s: %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)


def test_t_interval():
    print("-- t intervals")
    rng = np.random.default_rng(11)
    x = rng.normal(3.0, 2.0, 5)
    r = iv.t_interval(x)
    lo, hi = stats.t.interval(0.95, len(x) - 1, loc=np.mean(x), scale=stats.sem(x))
    check(abs(r["low"] - lo) < 1e-12 and abs(r["high"] - hi) < 1e-12, "t interval [%.4f, %.4f] = scipy's [%.4f, %.4f]"
          % (r["low"], r["high"], lo, hi))
    one = iv.t_interval([4.2])
    check(one["mean"] == 4.2 and one["low"] is None and one["high"] is None, "one run: a mean, no interval")
    skip = iv.t_interval([1.0, None, float("nan"), 3.0])
    check(skip["n"] == 2 and skip["left_out"] == 2 and skip["mean"] == 2.0, "None and NaN left out and counted")
    for n in (3, 8):
        draws, mu = 4000, 1.5
        samples = rng.normal(mu, 0.7, (draws, n))
        covered = sum(1 for s in samples if iv.t_interval(s)["low"] <= mu <= iv.t_interval(s)["high"])
        rate = covered / float(draws)
        tol = 4 * np.sqrt(0.95 * 0.05 / draws)
        check(abs(rate - 0.95) <= tol, "n = %d: the 95 %% interval covers the true mean in %.3f of %d draws (0.95 +- %.3f)"
              % (n, rate, draws, tol))


def ar1(rng, phi, n):
    return signal.lfilter([1.0], [1.0, -phi], rng.standard_normal(n))


def test_blocks():
    print("-- block intervals of AR(1) series")
    rng = np.random.default_rng(5)
    dt = 1e-3
    for phi in (0.9, 0.98):
        n = 200000
        tau = dt * (1 + phi) / (1 - phi)
        se = np.sqrt(1.0 / (1 - phi ** 2) * (1 + phi) / (1 - phi) / n)
        taus, ses, blocks = [], [], []
        for _ in range(8):
            y = ar1(rng, phi, n)
            t = np.arange(n) * dt
            b = iv.block_interval(t, y, min_block_s=0.0)
            taus.append(b["tau_s"])
            ses.append(b["sd"] / np.sqrt(b["n"]))
            blocks.append(b["blocks"])
        check(abs(np.mean(taus) / tau - 1) <= 0.15, "phi %.2f: tau_int %.4g s, analytic %.4g s" % (phi, np.mean(taus), tau))
        check(abs(np.mean(ses) / se - 1) <= 0.15, "phi %.2f: block standard error of the mean %.4g, analytic %.4g (%d blocks)"
              % (phi, np.mean(ses), se, int(np.mean(blocks))))
        check(min(blocks) >= 10 and abs(b["block_s"] - iv.BLOCK_FACTOR * b["tau_s"]) < 1e-12,
              "phi %.2f: blocks of %g tau_int (%.3g s)" % (phi, iv.BLOCK_FACTOR, b["block_s"]))
    t = np.arange(1500) * dt
    short = iv.block_interval(t, ar1(rng, 0.9, 1500))
    check(short["low"] is None and short["blocks"] < iv.MIN_BLOCKS and short["note"],
          "a 1.5 s series with blocks of at least %g s: no interval, a note (%s)" % (iv.MIN_BLOCK_S, short["note"]))


def test_differences():
    print("-- differences")
    rng = np.random.default_rng(8)
    agree = 0
    trials = 300
    for _ in range(trials):
        a, b = rng.normal(0, 1, 4), rng.normal(rng.uniform(0, 3), rng.uniform(0.5, 2), 3)
        d = iv.difference(iv.t_interval(a), iv.t_interval(b))
        p = stats.ttest_ind(a, b, equal_var=False).pvalue
        agree += int(d["real"] == (p < 0.05))
    check(agree == trials, "Welch: real exactly when scipy's Welch p < 0.05 (%d of %d)" % (agree, trials))
    x = iv.t_interval([10.0, 12.0, 11.0])
    inside, outside = iv.difference(x, iv.literature(11.5)), iv.difference(x, iv.literature(20.0))
    check(inside["real"] is False and outside["real"] is True and abs(outside["difference"] - (11.0 - 20.0)) < 1e-12,
          "against a literature value: real only when it lies outside [%.2f, %.2f]" % (x["low"], x["high"]))
    check(iv.difference(iv.literature(1.0), iv.literature(2.0))["real"] is None, "two literature values: not decided")


def test_goals():
    print("-- goals")
    def x(m, h, n=3):
        return {"mean": m, "low": m - h, "high": m + h, "n": n}
    check(iv.goal_within(x(480, 10), 480, 24)["verdict"] == iv.MET, "interval inside the band: met")
    check(iv.goal_within(x(530, 5), 480, 24)["verdict"] == iv.MISSED, "interval beyond the band: missed")
    check(iv.goal_within(x(500, 10), 480, 24)["verdict"] == iv.UNDECIDED, "interval across the band's edge: undecided")
    one = iv.goal_within({"mean": 490.0, "low": None, "high": None, "n": 1}, 480, 24)
    check(one["verdict"] == iv.MET and "one run" in one["note"], "one run inside the band: met, said so")
    check(iv.goal_within(None, 480, 24)["verdict"] == iv.NO_VALUE, "no runs: no value")
    check(iv.combine([iv.MET, iv.MET, iv.MET]) == iv.MET and iv.combine([iv.MET, iv.MISSED, iv.MET]) == iv.MISSED
          and iv.combine([iv.MET, iv.UNDECIDED, iv.MET]) == iv.UNDECIDED and iv.combine([iv.MET, iv.NO_VALUE]) == iv.UNDECIDED,
          "combined over velocities: missed if any, met if all")
    by_U = {0.8: {"bed_height_mean": x(0.114, 0.002), "bed_height_std": x(0.009, 0.001)},
            0.9: {"bed_height_mean": x(0.120, 0.002), "bed_height_std": x(0.019, 0.002),
                  "pressure_drop": x(478, 8), "pressure_frequency_45mm": x(2.2, 0.05, 3), "pressure_std_45mm": x(150, 10)},
            1.0: {"bed_height_mean": x(0.138, 0.002), "bed_height_std": x(0.019, 0.002)}}
    experiment = {"pressure_frequency_45mm": {"mean": 2.14, "resolution_hz": 0.67}, "pressure_std_45mm": {"mean": 82.0}}
    rows = {r["goal"]: r for r in goals.evaluate(by_U, experiment, {"mean": 0.40, "low": 0.38, "high": 0.42, "n": 3})}
    check(rows["pressure drop at 0.9 m/s within 5 % of 480 Pa"]["verdict"] == iv.MET, "goals: pressure drop met")
    check(rows["dominant pressure frequency at 45 mm within 0.3 Hz of the experiment's"]["verdict"] == iv.MET,
          "goals: frequency met against the digitised 2.14 Hz")
    check(rows["(for information) the same against the paper's ~3 Hz"]["verdict"] == iv.MISSED, "goals: 2.2 Hz misses ~3 Hz")
    check(rows["pressure std at 45 mm within 20 % of the experiment's"]["verdict"] == iv.MISSED, "goals: pressure std missed")
    check(rows["bed height within 5 % of Table 2 at all three velocities"]["verdict"] == iv.MET, "goals: bed height met at all U")
    check(rows["bed height grows with U (1.0 against 0.8 m/s)"]["verdict"] == iv.MET, "goals: growth real and positive")
    check(rows["U_mf within 10 % of 0.72 m/s"]["verdict"] == iv.MISSED, "goals: U_mf 0.40 m/s missed")
    flat = dict(by_U)
    flat[1.0] = {"bed_height_mean": x(0.114, 0.004), "bed_height_std": x(0.019, 0.002)}
    rows = {r["goal"]: r for r in goals.evaluate(flat, experiment)}
    check(rows["bed height grows with U (1.0 against 0.8 m/s)"]["verdict"] == iv.UNDECIDED, "goals: no growth beyond the intervals: undecided")


def test_records(work):
    print("-- records of wachem2001.json")
    good = [ensemble.record("3D", 0.9, "pressure_drop", {"mean": 480.0, "low": 470.0, "high": 490.0, "n": 3}, "Pa"),
            ensemble.record("A", 0.9, "bed_height_mean", {"mean": 0.1, "low": None, "high": None, "n": 1}, "m", coupling="paper"),
            ensemble.record("experiment", None, "umf", iv.literature(0.72), "m/s")]
    path = os.path.join(work, "records.json")
    ensemble.write_records(good, path)
    back = json.load(open(path), parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
    check(back == good, "records written and read back as strict JSON")
    bad = [({k: v for k, v in good[0].items() if k != "unit"}, "unit"),
           (dict(good[0], statistic="pressure"), "statistic"),
           (dict(good[0], strategy="D"), "strategy"),
           (dict(good[0], U=None), "U must be null"),
           (dict(good[2], U=0.9), "U must be null"),
           (dict(good[0], mean=float("nan")), "mean"),
           (dict(good[0], low=None), "low and high"),
           (dict(good[0], mean=500.0), "outside"),
           (dict(good[0], runs=1), "at least two"),
           (dict(good[1], coupling="both"), "coupling")]
    for r, word in bad:
        try:
            ensemble.validate_records([r])
            check(False, "refused: %s" % word)
        except bs.PostError as e:
            check(word in str(e), "refused with a message naming %r: %s" % (word, str(e)[:110]))


def cubic_bed(d, W, D, layers, nz):
    nx = int(W // d)
    x, y, z = np.meshgrid((np.arange(nx) + 0.5) * d, (np.arange(layers) + 0.5) * d, (np.arange(nz) + 0.5) * d - D / 2, indexing="ij")
    return np.column_stack([x.ravel(), y.ravel(), z.ravel()])


def hex_rows(d, W, rows, tilt=0.0, cut=None):
    """Hexagonal rows of discs; with a tilt, only the centres below the plane y = cut - tilt (x - W/2)."""
    pts = []
    r = d / 2
    for j in range(rows):
        off = r if j % 2 else 0.0
        for i in range(int((W - off - d) // d) + 1):
            pts.append((off + r + i * d, r + j * d * np.sqrt(3) / 2, 0.0))
    p = np.array(pts)
    if tilt:
        p = p[p[:, 1] <= cut - tilt * (p[:, 0] - W / 2)]
    return p


def test_bed_surface(work):
    print("-- bed heights from particles with a known surface")
    d, W, D = 1.545e-3, 0.0898, 0.008
    r = d / 2
    rng = np.random.default_rng(2)
    # 3D: simple cubic spheres 40 layers high (surface 40 d), five across the depth, plus 12 thrown above
    bed = cubic_bed(d, W, D, 40, int(D // d))
    flyers = np.column_stack([rng.uniform(r, W - r, 12), 40 * d + rng.uniform(3 * d, 25 * d, 12), rng.uniform(-D / 2 + r, D / 2 - r, 12)])
    p = np.vstack([bed, flyers])
    rad = np.full(len(p), r)
    _, frac = bed_surface.solids_profile(bed, np.full(len(bed), r), W, D, 3)
    bulk = len(bed) * np.pi / 6 * d ** 3 / (W * D * 40 * d)
    check(abs(frac[len(frac) // 3] - bulk) < 1e-9, "3D: slab solids fraction inside the bed %.6f = N V_p / (W D h) %.6f"
          % (frac[len(frac) // 3], bulk))
    for name, h in (("dense layer", bed_surface.dense_layer_height(p, rad, W, D, 3)),
                    ("front edge", bed_surface.front_edge_height(p, rad, W))):
        check(abs(h - 40 * d) <= 0.15 * d, "3D %s %.5f m = surface %.5f m within 0.15 d_p (%+.3f d_p), 12 particles above"
              % (name, h, 40 * d, (h - 40 * d) / d))
    # 2D: hexagonal rows of discs, surface at the top row's tops
    for tilt in (0.0, 0.2):
        if tilt:
            # centres below a plane rising 0.2 m/m across the width, 0.05 m at mid-width: on average the
            # highest centre of a column lies half a row spacing below the plane, its top r above that
            cut = 0.05
            bed = hex_rows(d, W, 80, tilt, cut)
            surface, tol = cut - 0.5 * d * np.sqrt(3) / 2 + r, 0.35 * d
        else:
            bed = hex_rows(d, W, 60)
            surface, tol = 59 * d * np.sqrt(3) / 2 + d, 0.15 * d   # the top row's tops
        flyers = np.column_stack([rng.uniform(r, W - r, 8), surface + rng.uniform(8 * d, 25 * d, 8), np.zeros(8)])
        p = np.vstack([bed, flyers])
        rad = np.full(len(p), r)
        what = "surface tilted by %g (mean height across the width)" % tilt if tilt else "flat"
        # the dense layer's threshold: half the area fraction that eq. 17 maps to the packed 0.525;
        # across a tilted surface the plane average falls linearly from the hexagonal packing's
        # pi / (2 sqrt 3) to 0, so it crosses the threshold where that share of the width is bed
        threshold = 0.5 * (0.525 / (2 / np.sqrt(np.pi * np.sqrt(3)))) ** (2.0 / 3.0)
        dense = surface + (0.5 - threshold / (np.pi / (2 * np.sqrt(3)))) * tilt * W
        for name, h, expected in (("dense layer", bed_surface.dense_layer_height(p, rad, W, D, 2), dense),
                                  ("front edge", bed_surface.front_edge_height(p, rad, W), surface)):
            check(abs(h - expected) <= tol, "2D %s bed, %s %.5f m = %.5f m within %.2f d_p (%+.3f d_p)"
                  % (what, name, h, expected, tol / d, (h - expected) / d))
    # the heights follow a bed that rises: 30 and 50 rows
    low, high = (bed_surface.front_edge_height(hex_rows(d, W, n), np.full(len(hex_rows(d, W, n)), r), W) for n in (30, 50))
    check(abs((high - low) - 20 * d * np.sqrt(3) / 2) <= 0.15 * d, "2D front edge rises by 20 rows: %.5f m (20 x 0.866 d_p = %.5f m)"
          % (high - low, 20 * d * np.sqrt(3) / 2))
    try:
        bed_surface.dense_layer_height(np.zeros((0, 3)), np.zeros(0), W, D, 3)
        check(False, "no particles refused")
    except bs.PostError as e:
        check("no particles" in str(e), "no particles: %s" % e)


def power_law_series(rng, alpha, n, fs, f0=2.0):
    """White noise shaped to PSD ~ f^-alpha above f0 (flat below)."""
    spec = np.fft.rfft(rng.standard_normal(n))
    f = np.fft.rfftfreq(n, 1.0 / fs)
    spec *= np.where(f > f0, (np.maximum(f, f0) / f0) ** (-alpha / 2.0), 1.0)
    return np.arange(n) / fs, np.fft.irfft(spec, n)


def test_psd_slope():
    print("-- PSD slope")
    rng = np.random.default_rng(4)
    for alpha in (1.5, 3.0):
        t, y = power_law_series(rng, alpha, 10000, 1000.0)
        s = bs.psd_slope(bs.welch_psd(t, y))
        check(s["slope"] is not None and abs(s["slope"] + alpha) <= 0.15,
              "power law f^-%.1f: slope %.3f over %g-%g Hz (%d bands)" % (alpha, s["slope"] or 0, s["fmin_hz"], s["fmax_hz"], s["bands"]))
    t, y = power_law_series(rng, 2.0, 10000, 1000.0)
    s = bs.psd_slope(bs.welch_psd(t, y), fmin=5.0, fmax=4.0)
    check(s["slope"] is None and s["note"], "a range without bands: no slope, a note (%s)" % s["note"])


def main():
    work = tempfile.mkdtemp(prefix="intervals_")
    test_t_interval()
    test_blocks()
    test_differences()
    test_goals()
    test_records(work)
    test_bed_surface(work)
    test_psd_slope()
    if failures:
        print("FAILED: %d check(s):\n  %s" % (len(failures), "\n  ".join(failures)))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
