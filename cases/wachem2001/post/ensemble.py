"""Many runs as one set of numbers: each run's statistics (plots/summary.json of post/plot_run.py,
made first where missing or older than the run's bed.csv), the runs grouped by model and
velocity (or any key a driver gives), and per group every statistic as the mean with its 95 %
interval over the runs (intervals.py). The experiment's digitised series pass through the same
statistics (plot_run.experiment_statistics).

STATISTICS names each statistic once: its key in docs/validation/wachem2001.json, its unit, its
label, and where plot_run.py puts it (the same path in a run's "statistics" and in its
"experiment" record).
"""
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import bedstats as bs  # noqa: E402
import intervals as iv  # noqa: E402


class Statistic:
    """name: the JSON name; path: keys into summary['statistics'] (or the experiment record);
    kind: 'mean' (a time average), 'std', 'frequency' (a spectral peak: also its resolution),
    'other'; block: how one run's series gives it per block (None: no block interval)."""

    def __init__(self, name, unit, label, path, kind, series=None, json=True):
        self.name, self.unit, self.label, self.path, self.kind = name, unit, label, path, kind
        self.series, self.json = series, json

    def value(self, stats):
        d = stats
        for k in self.path:
            if not isinstance(d, dict) or d.get(k) is None:
                return None
            d = d[k]
        return float(d) if isinstance(d, (int, float)) else None

    def note(self, stats):
        """The not-meaningful note of the statistic's record, if any."""
        d = stats
        for k in self.path[:-1]:
            if not isinstance(d, dict):
                return None
            d = d.get(k)
        if isinstance(d, dict):
            n = d.get("note")
            return n if n and n.startswith("not") else None
        return None


def _dump(key, field):
    return ("bed_height_definitions", key, field)


def _dump_peak(key):
    return ("bed_height_definitions", key, "spectrum", "frequency_hz")


STATISTICS = [
    Statistic("pressure_drop", "Pa", "time-averaged pressure drop", ("pressure_drop_pa", "mean"), "mean", "pressure_drop"),
    Statistic("pressure_std_45mm", "Pa", "pressure at 45 mm: std", ("pressure_45mm_fluctuation_pa", "std"), "std",
              "pressure_45mm_fluctuation"),
    Statistic("pressure_frequency_45mm", "Hz", "pressure at 45 mm: dominant frequency",
              ("pressure_45mm_fluctuation_spectrum", "frequency_hz"), "frequency", "pressure_45mm_fluctuation"),
    Statistic("pressure_peak_width_45mm", "Hz", "pressure at 45 mm: peak FWHM", ("pressure_45mm_fluctuation_spectrum", "fwhm_hz"),
              "other", json=False),
    Statistic("pressure_psd_slope_45mm", "-", "pressure at 45 mm: PSD slope above 5 Hz", ("pressure_45mm_psd_slope", "slope"),
              "other", json=False),
    Statistic("solids_fraction_mean_45mm", "-", "solids fraction at 45 mm: mean", ("solids_fraction_45mm_1", "mean"), "mean",
              "solids_fraction_45mm"),
    Statistic("solids_fraction_std_45mm", "-", "solids fraction at 45 mm: std", ("solids_fraction_45mm_1", "std"), "std",
              "solids_fraction_45mm"),
    Statistic("solids_fraction_frequency_45mm", "Hz", "solids fraction at 45 mm: dominant frequency",
              ("solids_fraction_45mm_spectrum", "frequency_hz"), "frequency", json=False),
    Statistic("bed_height_mean", "m", "bed height (cells): mean", ("bed_height_m", "mean"), "mean", "bed_height"),
    Statistic("bed_height_std", "m", "bed height (cells): std", ("bed_height_m", "std"), "std", "bed_height"),
    Statistic("bed_height_frequency", "Hz", "bed height (cells): dominant frequency", ("bed_height_spectrum", "frequency_hz"),
              "frequency"),
    Statistic("bed_height_mean_dense_layer", "m", "bed height (dense layer, dumps): mean", _dump("dense_layer", "mean"), "mean",
              "bed_height_dense_layer", json=False),
    Statistic("bed_height_std_dense_layer", "m", "bed height (dense layer, dumps): std", _dump("dense_layer", "std"), "std",
              "bed_height_dense_layer", json=False),
    Statistic("bed_height_frequency_dense_layer", "Hz", "bed height (dense layer, dumps): dominant frequency",
              _dump_peak("dense_layer"), "frequency", json=False),
    Statistic("bed_height_mean_front_edge", "m", "bed height (front edge, dumps): mean", _dump("front_edge", "mean"), "mean",
              "bed_height_front_edge", json=False),
    Statistic("bed_height_std_front_edge", "m", "bed height (front edge, dumps): std", _dump("front_edge", "std"), "std",
              "bed_height_front_edge", json=False),
    Statistic("bed_height_frequency_front_edge", "Hz", "bed height (front edge, dumps): dominant frequency",
              _dump_peak("front_edge"), "frequency", json=False),
    Statistic("rotational_over_translational", "-", "rotational / translational energy (Fig. 4)",
              ("rotational_over_translational",), "other", json=False),
]
BY_NAME = {s.name: s for s in STATISTICS}
# the bed-height statistics by definition, for the JSON field "definition"
HEIGHT_DEFINITIONS = {"bed_height_mean_dense_layer": ("bed_height_mean", "dense layer"),
                      "bed_height_std_dense_layer": ("bed_height_std", "dense layer"),
                      "bed_height_frequency_dense_layer": ("bed_height_frequency", "dense layer"),
                      "bed_height_mean_front_edge": ("bed_height_mean", "front edge"),
                      "bed_height_std_front_edge": ("bed_height_std", "front edge"),
                      "bed_height_frequency_front_edge": ("bed_height_frequency", "front edge")}


# ------------------------------------------------------------------------------------ runs
class Run:
    """One run: its folder, run.json and plots/summary.json."""

    def __init__(self, case, summary, record, error=None):
        self.case, self.summary, self.record, self.error = case, summary, record or {}, error

    @property
    def name(self):
        return os.path.basename(self.case)

    @property
    def stats(self):
        return (self.summary or {}).get("statistics") or {}

    def get(self, key, default=None):
        v = self.record.get(key)
        if v is None and self.summary:
            v = self.summary.get("run", {}).get(key)
        return default if v is None else v

    @property
    def U(self):
        U = self.get("U")
        return round(float(U), 3) if U is not None else None

    @property
    def coupling(self):
        c = self.get("coupling", "solver default")
        return "conservative" if c in ("solver default", None) else c

    @property
    def model(self):
        """The model's short name: 3D, A, B, C, XuYu, C4080 (strategy C with the paper's 4080), each
        with ' paper' appended for the paper coupling."""
        strategy = self.get("strategy")
        if int(self.get("dimension", 2)) == 3:
            base = "3D"
        elif strategy == "C" and int(self.get("particles", 0)) == 4080:
            base = "C4080"
        else:
            base = strategy
        return base + (" paper" if self.coupling == "paper" else "")


def load_summary(case, transient=None, experiment_dir=bs.DIGITISED_DIR, log=None):
    """plots/summary.json of a run, made by plot_run.py first when missing or older than bed.csv."""
    path = os.path.join(case, "plots", "summary.json")
    if not os.path.exists(bs.bed_csv_path(case)):
        return None, "no %s" % bs.bed_csv_path(case)
    stale = not os.path.exists(path) or os.path.getmtime(path) < os.path.getmtime(bs.bed_csv_path(case))
    if stale:
        cmd = [sys.executable, os.path.join(HERE, "plot_run.py"), case, "--experiment", experiment_dir]
        if transient is not None:
            cmd += ["--transient", str(transient)]
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        if log is not None:
            log.append("plot_run.py %s: exit %d" % (case, p.returncode))
        if p.returncode != 0:
            return None, p.stdout.strip().splitlines()[-1] if p.stdout.strip() else "plot_run.py failed"
    with open(path, encoding="utf-8") as f:
        return json.load(f), None


def collect(cases, transient=None, experiment_dir=bs.DIGITISED_DIR, log=None):
    """[Run] of the run folders (each with postProcessing/lecosim/bed.csv)."""
    out = []
    for case in cases:
        summary, error = load_summary(case, transient, experiment_dir, log)
        out.append(Run(os.path.abspath(case), summary, bs.read_run_json(case), error))
    return out


def find_runs(paths):
    """The run folders among paths: a run itself, or the runs one level below a folder."""
    runs = []
    for p in paths:
        if os.path.exists(bs.bed_csv_path(p)):
            runs.append(os.path.abspath(p))
        elif os.path.isdir(p):
            for sub in sorted(os.listdir(p)):
                if os.path.exists(bs.bed_csv_path(os.path.join(p, sub))):
                    runs.append(os.path.abspath(os.path.join(p, sub)))
        else:
            raise bs.PostError("%s is neither a run (no postProcessing/lecosim/bed.csv) nor a folder" % p)
    return runs


def group(runs, key):
    """{key(run): [runs]} of the runs with a summary, in the order first seen."""
    out = {}
    for r in runs:
        if r.summary:
            out.setdefault(key(r), []).append(r)
    return out


# ------------------------------------------------------------------------------- intervals
def interval(runs, statistic):
    """The statistic over the runs: iv.t_interval of the runs' values; values flagged not
    meaningful by bedstats are left out and counted (key 'not_meaningful'). For frequencies also
    the runs' spectral resolution (key 'resolution_hz', the largest)."""
    st = BY_NAME[statistic] if isinstance(statistic, str) else statistic
    values, flagged, resolution = [], 0, []
    for r in runs:
        v = st.value(r.stats)
        if v is not None and st.note(r.stats):
            flagged += 1
            continue
        values.append(v)
        if st.kind == "frequency":
            res = _resolution(r.stats, st)
            if res is not None:
                resolution.append(res)
    out = iv.t_interval(values)
    out["not_meaningful"] = flagged
    out["resolution_hz"] = max(resolution) if resolution else None
    out["runs"] = [r.name for r in runs]
    return out


def _resolution(stats, st):
    d = stats
    for k in st.path[:-1]:
        if not isinstance(d, dict):
            return None
        d = d.get(k)
    return d.get("resolution_hz") if isinstance(d, dict) else None


def intervals_of(runs, names=None):
    """{statistic name: interval(runs, name)} for every statistic (or the names given)."""
    return {s.name: interval(runs, s) for s in STATISTICS if names is None or s.name in names}


def paired_difference(runs, a, b):
    """Statistic a minus statistic b of the same runs (e.g. two bed-height definitions): the t
    interval over the runs' differences, with 'real' when it excludes zero (None without one)."""
    sa, sb = BY_NAME[a], BY_NAME[b]
    diffs = []
    for r in runs:
        va, vb = sa.value(r.stats), sb.value(r.stats)
        if va is not None and vb is not None and not sa.note(r.stats) and not sb.note(r.stats):
            diffs.append(va - vb)
    out = iv.t_interval(diffs, method="Student's t over the runs' paired differences")
    out["real"] = None if out["low"] is None else bool(out["low"] > 0 or out["high"] < 0)
    return out


def experiment_values(experiment):
    """{statistic name: iv.literature(value)} of the digitised experiment's record of plot_run
    (its resolution beside each frequency)."""
    out = {}
    for s in STATISTICS:
        v = s.value(experiment or {})
        if v is None:
            continue
        x = iv.literature(v, "digitised series (cases/wachem2001/experiment), same functions as the runs")
        if s.kind == "frequency":
            x["resolution_hz"] = _resolution(experiment, s)
        out[s.name] = x
    return out


def block_intervals(run, names):
    """For one run: {statistic name: iv.block_interval} of the mean- and std-kind statistics among
    names, over blocks of its series after the start-up (block length from the series'
    autocorrelation, intervals.py); statistics without a series are left out."""
    import plot_run  # noqa: E402 (matplotlib; only when needed)
    _, series, _ = plot_run.analyse(run.case, run.summary.get("transient_s"))
    out = {}
    for name in names:
        st = BY_NAME[name]
        if st.series is None or st.series not in series or st.kind not in ("mean", "std"):
            continue
        t, y = series[st.series]
        if len(t) < 16:
            continue
        f = (lambda tb, yb: float(np.mean(yb))) if st.kind == "mean" else (lambda tb, yb: float(np.std(yb)))
        out[name] = iv.block_interval(t, y, f)
    return out


# ---------------------------------------------------------------------------------- records
RECORD_KEYS = ("strategy", "U", "statistic", "mean", "low", "high", "runs", "unit")
STRATEGY_NAMES = ("3D", "A", "B", "C", "XuYu", "paper A", "paper B", "paper C", "experiment", "Ergun")


def record(strategy, U, statistic, x, unit, **extra):
    """One record of docs/validation/wachem2001.json from an interval dict x (mean, low, high, n)."""
    r = {"strategy": strategy, "U": None if U is None else float(U), "statistic": statistic,
         "mean": x.get("mean"), "low": x.get("low"), "high": x.get("high"), "runs": int(x.get("n") or 0), "unit": unit}
    r.update({k: v for k, v in extra.items() if v is not None})
    return bs.json_safe(r)


JSON_STATISTICS = ("pressure_drop", "pressure_std_45mm", "pressure_frequency_45mm", "solids_fraction_mean_45mm",
                   "solids_fraction_std_45mm", "bed_height_mean", "bed_height_std", "bed_height_frequency", "umf")


def validate_records(records):
    """The schema of docs/validation/wachem2001.json; raises PostError naming the record and field."""
    if not isinstance(records, list):
        raise bs.PostError("the records must be a list, got %s" % type(records).__name__)
    for i, r in enumerate(records):
        where = "record %d (%s)" % (i, json.dumps(r)[:120])
        for k in RECORD_KEYS:
            if k not in r:
                raise bs.PostError("%s lacks the field '%s'" % (where, k))
        if r["statistic"] not in JSON_STATISTICS:
            raise bs.PostError("%s: statistic '%s' is not one of %s" % (where, r["statistic"], ", ".join(JSON_STATISTICS)))
        if r["strategy"] not in STRATEGY_NAMES:
            raise bs.PostError("%s: strategy '%s' is not one of %s" % (where, r["strategy"], ", ".join(STRATEGY_NAMES)))
        if (r["U"] is None) != (r["statistic"] == "umf"):
            raise bs.PostError("%s: U must be null for umf and a velocity otherwise" % where)
        for k in ("mean", "low", "high"):
            v = r[k]
            if v is not None and (not isinstance(v, (int, float)) or isinstance(v, bool) or not np.isfinite(v)):
                raise bs.PostError("%s: %s = %r is not a finite number or null" % (where, k, v))
        if (r["low"] is None) != (r["high"] is None):
            raise bs.PostError("%s: low and high are both null or both numbers" % where)
        if r["low"] is not None and not (r["low"] <= r["mean"] <= r["high"]):
            raise bs.PostError("%s: mean %g outside [low, high] = [%g, %g]" % (where, r["mean"], r["low"], r["high"]))
        if r["low"] is not None and r["runs"] < 2:
            raise bs.PostError("%s: an interval needs at least two runs (or blocks), runs = %d" % (where, r["runs"]))
        if "coupling" in r and r["coupling"] not in ("conservative", "paper"):
            raise bs.PostError("%s: coupling '%s' is not conservative or paper" % (where, r["coupling"]))
    return records


def write_records(records, path):
    validate_records(records)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(records, f, indent=1, allow_nan=False)
        f.write("\n")
