"""Uncertainty of the wachem2001 statistics: 95 % intervals over independent runs or over independent
blocks of one run, differences between two such values, and goals met or missed.

* Over runs (the default): each run (an independently settled bed, i.e. another --seed) gives one
  value of a statistic (its time average after the start-up, from bedstats.py); the interval is
  Student's t over those n values: mean +- t_{0.975, n-1} s / sqrt(n), s the sample standard
  deviation (ddof 1). One run has no interval (low and high None).
* Over blocks of one run (where stated): the series after the start-up is cut into equal blocks
  longer than its correlation time, the statistic is computed in each block, and the same t
  interval is taken over the block values. The block length is BLOCK_FACTOR times the integrated
  autocorrelation time tau_int = dt (1 + 2 sum_{k>=1} rho_k) (the time over which the series gives
  one independent sample; rho summed up to the first lag M with M dt >= SOKAL_WINDOW tau_int,
  Sokal's automatic window), and at least min_block_s (MIN_BLOCK_S, three bubble cycles at the
  paper's 3 Hz). For an AR(1) series rho_k = phi^k, tau_int = dt (1 + phi) / (1 - phi).
* A difference is called real when its 95 % interval excludes zero: for two sets of values
  (runs or blocks), Welch's t interval of the difference of the means (Welch-Satterthwaite
  degrees of freedom); for a value from the literature (no interval), when it lies outside the
  interval of ours. Where neither side has an interval nothing is called real (None).
* A goal "x within tol of target" is met when the whole 95 % interval of x lies within
  [target - tol, target + tol], missed when the whole interval lies outside, and undecided when
  the interval straddles an edge of the band; one run (no interval) decides by its value alone
  and says so.

Every function returns plain dicts of floats and None (never NaN): they go to JSON as they are.
"""
import math

import numpy as np
from scipy import stats

CONFIDENCE = 0.95
BLOCK_FACTOR = 10.0      # block length in integrated autocorrelation times
SOKAL_WINDOW = 5.0       # Sokal's window: sum rho_k up to M >= SOKAL_WINDOW tau_int / dt
MIN_BLOCK_S = 1.0        # s: at least three bubble cycles at ~3 Hz
MIN_BLOCKS = 2

RUNS_METHOD = "Student's t over the runs' values (independently settled beds)"
BLOCKS_METHOD = "Student's t over independent blocks of one run"


def _finite(values):
    return [float(v) for v in values if v is not None and np.isfinite(v)]


def t_interval(values, confidence=CONFIDENCE, method=RUNS_METHOD):
    """Mean and its `confidence` interval by Student's t over `values` (None and non-finite values
    are left out and counted). Keys: mean, low, high, half_width, sd, n, values, left_out, method,
    note."""
    given = list(values)
    v = _finite(given)
    out = {"mean": None, "low": None, "high": None, "half_width": None, "sd": None, "n": len(v),
           "values": v, "left_out": len(given) - len(v), "method": method, "confidence": confidence,
           "note": None}
    if not v:
        out["note"] = "no value"
        return out
    out["mean"] = float(np.mean(v))
    if len(v) == 1:
        out["note"] = "one value: no interval"
        return out
    sd = float(np.std(v, ddof=1))
    half = float(stats.t.ppf(0.5 + confidence / 2, len(v) - 1) * sd / math.sqrt(len(v)))
    out.update(sd=sd, half_width=half, low=out["mean"] - half, high=out["mean"] + half)
    return out


def literature(value, note=None):
    """A value from the literature (the paper, the experiment): a mean without an interval."""
    return {"mean": None if value is None else float(value), "low": None, "high": None, "half_width": None,
            "sd": None, "n": 0, "values": [], "left_out": 0, "method": "literature value", "confidence": None,
            "note": note}


# ------------------------------------------------------------------------------------ blocks
def autocorrelation(y, max_lag=None):
    """rho_k for k = 0..max_lag of a uniformly sampled series (mean removed, biased estimator
    normalised by rho_0 = 1), by FFT."""
    y = np.asarray(y, float) - np.mean(y)
    n = len(y)
    max_lag = n - 1 if max_lag is None else min(int(max_lag), n - 1)
    f = np.fft.rfft(y, 2 * n)
    acov = np.fft.irfft(f * np.conj(f))[:max_lag + 1]
    if acov[0] <= 0:
        return np.concatenate([[1.0], np.zeros(max_lag)])
    return acov / acov[0]


def integrated_autocorrelation_time(t, y, window=SOKAL_WINDOW):
    """tau_int [s] = dt (1 + 2 sum_{k=1}^{M} rho_k), M the first lag with M >= window tau_int / dt
    (Sokal's automatic window); at least dt (an oscillating rho can sum to less). Also the
    window M dt and whether the window was found within a quarter of the series."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    if len(y) < 8:
        raise ValueError("integrated_autocorrelation_time: %d samples; at least 8 are needed" % len(y))
    dt = float(np.mean(np.diff(t)))
    rho = autocorrelation(y, len(y) // 4)
    partial = 1.0 + 2.0 * np.cumsum(rho[1:])      # tau(M) / dt for M = 1, 2, ...
    lags = np.arange(1, len(rho))
    ok = lags >= window * partial
    found = bool(np.any(ok))
    m = int(lags[np.argmax(ok)]) if found else int(lags[-1])
    tau = max(float(partial[m - 1]), 1.0) * dt
    return {"tau_s": tau, "window_s": m * dt, "window_found": found, "dt_s": dt}


def block_length(t, y, factor=BLOCK_FACTOR, min_block_s=MIN_BLOCK_S):
    """The block length [s] for block intervals: factor tau_int, at least min_block_s."""
    tau = integrated_autocorrelation_time(t, y)
    return {"block_s": max(factor * tau["tau_s"], min_block_s), "tau_s": tau["tau_s"],
            "window_found": tau["window_found"], "factor": factor, "min_block_s": min_block_s}


def block_values(t, y, statistic, block_s):
    """statistic(t_block, y_block) of the consecutive blocks of block_s [s] (the remainder at the
    end left out)."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    dt = float(np.mean(np.diff(t)))
    per = int(round(block_s / dt))
    if per < 2:
        raise ValueError("block_values: a block of %g s holds %d samples" % (block_s, per))
    count = len(y) // per
    return [statistic(t[i * per:(i + 1) * per], y[i * per:(i + 1) * per]) for i in range(count)]


def block_interval(t, y, statistic=None, block_s=None, factor=BLOCK_FACTOR, min_block_s=MIN_BLOCK_S,
                   confidence=CONFIDENCE):
    """The t interval of `statistic` (default: the mean) over independent blocks of one series.
    The block length is block_length(t, y) unless given; with fewer than MIN_BLOCKS blocks there
    is no interval (a note says so). The result adds block_s, blocks and tau_s."""
    statistic = statistic or (lambda tb, yb: float(np.mean(yb)))
    if block_s is None:
        choice = block_length(t, y, factor, min_block_s)
    else:
        choice = {"block_s": float(block_s), "tau_s": None, "window_found": None, "factor": None,
                  "min_block_s": None}
    values = block_values(t, y, statistic, choice["block_s"])
    out = t_interval(values, confidence, BLOCKS_METHOD)
    out.update(block_s=choice["block_s"], blocks=len(values), tau_s=choice["tau_s"])
    if len(values) < MIN_BLOCKS:
        out.update(low=None, high=None, half_width=None,
                   note="%d block(s) of %.3g s in a series of %.3g s: no interval"
                        % (len(values), choice["block_s"], float(t[-1] - t[0])))
    return out


# ------------------------------------------------------------------------------- differences
def has_interval(x):
    return x is not None and x.get("low") is not None and x.get("high") is not None


def _variance_of_mean(x, confidence=CONFIDENCE):
    """(s^2 / n, n) of an interval: from its values, else from its half-width and n; None without."""
    v = x.get("values") or []
    if len(v) >= 2:
        return float(np.var(v, ddof=1)) / len(v), len(v)
    n = int(x.get("n") or 0)
    if n >= 2 and has_interval(x):
        se = 0.5 * (x["high"] - x["low"]) / stats.t.ppf(0.5 + confidence / 2, n - 1)
        return se * se, n
    return None


def difference(a, b, confidence=CONFIDENCE):
    """a - b with its interval and whether it is real (module docstring). a and b: dicts of
    t_interval, block_interval or literature."""
    out = {"difference": None, "low": None, "high": None, "real": None, "rule": None}
    if a is None or b is None or a.get("mean") is None or b.get("mean") is None:
        out["rule"] = "a value is missing"
        return out
    d = a["mean"] - b["mean"]
    out["difference"] = d
    ia, ib = has_interval(a), has_interval(b)
    sa, sb = _variance_of_mean(a), _variance_of_mean(b)
    if ia and ib and sa is not None and sb is not None:
        (va, na), (vb, nb) = sa, sb
        se = math.sqrt(va + vb)
        if se == 0:
            dof = na + nb - 2
        else:
            dof = (va + vb) ** 2 / (va ** 2 / (na - 1) + vb ** 2 / (nb - 1))
        half = float(stats.t.ppf(0.5 + confidence / 2, dof) * se)
        out.update(low=d - half, high=d + half, rule="Welch's t interval of the difference (%.1f degrees of freedom)" % dof)
    elif ia and not ib:
        out.update(low=a["low"] - b["mean"], high=a["high"] - b["mean"], rule="the first value's interval")
    elif ib and not ia:
        out.update(low=a["mean"] - b["high"], high=a["mean"] - b["low"], rule="the second value's interval")
    else:
        out["rule"] = "neither value has an interval"
        return out
    out["real"] = bool(out["low"] > 0 or out["high"] < 0)
    return out


def differs(a, b):
    """True when a - b is real (its interval excludes zero), False when not, None when it cannot
    be said (neither has an interval)."""
    return difference(a, b)["real"]


# -------------------------------------------------------------------------------------- goals
MET, MISSED, UNDECIDED, NO_VALUE = "met", "missed", "undecided", "no value"


def goal_within(x, target, tolerance):
    """Whether x (a dict of t_interval) lies within target +- tolerance (module docstring)."""
    out = {"target": target, "tolerance": tolerance, "mean": None, "low": None, "high": None,
           "difference": None, "difference_low": None, "difference_high": None, "verdict": NO_VALUE,
           "runs": 0, "note": None}
    if x is None or x.get("mean") is None:
        return out
    lo_band, hi_band = target - tolerance, target + tolerance
    out.update(mean=x["mean"], low=x.get("low"), high=x.get("high"), difference=x["mean"] - target,
               runs=x.get("n", 0))
    if has_interval(x):
        out.update(difference_low=x["low"] - target, difference_high=x["high"] - target)
        if x["low"] >= lo_band and x["high"] <= hi_band:
            out["verdict"] = MET
        elif x["high"] < lo_band or x["low"] > hi_band:
            out["verdict"] = MISSED
        else:
            out["verdict"] = UNDECIDED
            out["note"] = "the 95 % interval straddles an edge of the band"
    else:
        out["verdict"] = MET if lo_band <= x["mean"] <= hi_band else MISSED
        out["note"] = "no interval (one run): decided by the value alone"
    return out


def goal_positive(d):
    """Whether a difference (a dict of difference()) is real and positive: met when its interval
    lies above zero, missed when it lies at or below zero, else undecided."""
    out = {"difference": d.get("difference"), "low": d.get("low"), "high": d.get("high"), "verdict": NO_VALUE,
           "note": None}
    if d.get("difference") is None:
        return out
    if d.get("low") is None:
        out["verdict"] = MET if d["difference"] > 0 else MISSED
        out["note"] = "no interval: decided by the value alone"
    elif d["low"] > 0:
        out["verdict"] = MET
    elif d["high"] <= 0:
        out["verdict"] = MISSED
    else:
        out["verdict"] = UNDECIDED
        out["note"] = "the 95 % interval of the growth includes zero"
    return out


def combine(verdicts):
    """One verdict of several (a goal at all three velocities): missed if any is missed, met if all
    are met, undecided otherwise (no value if none has one)."""
    verdicts = list(verdicts)
    vs = [v for v in verdicts if v != NO_VALUE]
    if not vs:
        return NO_VALUE
    if MISSED in vs:
        return MISSED
    if all(v == MET for v in vs) and len(vs) == len(verdicts):
        return MET
    return UNDECIDED


# --------------------------------------------------------------------------------- formatting
def text(x, spec="%.3g", unit=""):
    """'mean [low, high]' (or 'mean' alone, or 'n/a') for tables."""
    if x is None or x.get("mean") is None:
        return "n/a"
    u = " " + unit if unit else ""
    if has_interval(x):
        return "%s [%s, %s]%s" % (spec % x["mean"], spec % x["low"], spec % x["high"], u)
    return spec % x["mean"] + u
