"""Statistics of the wachem2001 bed, one function per statistic, applied alike to the simulated
series (CASE/postProcessing/lecosim/bed.csv) and to the experiment's digitised series
(cases/wachem2001/experiment/, van Wachem et al. 2001, Figs. 6, 8, 9 at U = 0.9 m/s).

Conventions (the report, docs/validation/wachem2001.md, states them too):

* Start-up transient: the bed starts from rest (falling rows or a packed bed); its first bubble is larger than the
  ones that follow. By default the first DEFAULT_TRANSIENT = 1.0 s (about three bubble cycles at
  the paper's ~3 Hz) is discarded before any statistic, or a quarter of the run if that is
  shorter (default_transient). The experiment's series come from a bed that had long been
  fluidized, so nothing of them is discarded.
* Sampling: every series is resampled by linear interpolation to RESAMPLE_RATE = 1000 Hz (the
  rate of bed.csv and of the experiment's pressure transducers) before any statistic, so the
  simulated and the irregularly digitised series pass through the same code.
* Spectra (Fig. 7): Welch's method (scipy.signal.welch), Hann window, half-overlapping
  segments, mean removed per segment. A segment of 1 / TARGET_RESOLUTION = 4 s gives the
  0.25 Hz resolution; that length is used when the series holds at least MIN_SEGMENTS = 3 such
  segments (8 s). A shorter series is cut into 3 half-overlapping segments of half its length,
  so the resolution is 2 / T, and the result says so. The segments are zero-padded to 16 times
  their length so that the peak and its half-maximum crossings can be interpolated; padding adds
  no resolution. A Hann window alone widens a pure tone to a full width at half maximum of
  about 1.44 resolution bins (HANN_FWHM_BINS): peak widths are only comparable at equal
  resolution, and a width near that floor means "not resolved".
* Dominant frequency: the highest local maximum of the PSD at or above MIN_PEAK_FREQUENCY =
  0.5 Hz and one resolution bin (below lie the mean and slow drifts, not bubbles) and at or below
  MAX_PEAK_FREQUENCY = 50 Hz (bubbles and slugs pass at a few Hz; above lies step-scale noise,
  e.g. centre counting's jumps of the gas fraction when a particle changes cell, whose PSD peaks
  near the 500 Hz Nyquist frequency of the 1000 Hz series), refined by a
  parabola through the three highest points. Peak width: full width at half maximum, each
  crossing interpolated linearly.
* A spectrum is called meaningful when its resolution is at most MAX_MEANINGFUL_RESOLUTION =
  1.5 Hz (a series of at least 1.33 s: the ~3 Hz peak lies two bins or more above 0 Hz); means
  and standard deviations when at least MIN_AVERAGING_TIME = 1 s remains after the transient.
  Outside those limits the functions still return what they can, with a note; they never
  return NaN.
* PSD slope (Fig. 7, "above 5 Hz"): the slope of log10 PSD against log10 f from PSD_SLOPE_FMIN =
  5 Hz to PSD_SLOPE_FMAX = 50 Hz, fitted to the PSD averaged in 10 log-spaced bands per decade
  (psd_slope). For the experiment's digitised series the range ends at their points' Nyquist
  frequency (12-15 Hz): above it the spectrum is that of the linear interpolation.
"""
import json
import os

import numpy as np
from scipy import signal

DEFAULT_TRANSIENT = 1.0          # s, see default_transient
RESAMPLE_RATE = 1000.0           # Hz
TARGET_RESOLUTION = 0.25         # Hz
MIN_SEGMENTS = 3
ZERO_PAD_FACTOR = 16
HANN_FWHM_BINS = 1.44            # FWHM of the Hann window's main lobe in bins of fs / nperseg
MIN_PEAK_FREQUENCY = 0.5         # Hz
MAX_PEAK_FREQUENCY = 50.0        # Hz
MAX_MEANINGFUL_RESOLUTION = 1.5  # Hz: the ~3 Hz peak then lies two bins or more above 0 Hz
MIN_AVERAGING_TIME = 1.0         # s
PSD_SLOPE_FMIN = 5.0             # Hz: Fig. 7's power-law fall-off "above 5 Hz"
PSD_SLOPE_FMAX = 50.0            # Hz: up to MAX_PEAK_FREQUENCY (above: step-scale noise)
PSD_SLOPE_BANDS = 10             # log-spaced bands per decade

BED_COLUMNS = ("time", "p_5mm", "p_45mm", "p_85mm", "p_225mm", "pressureDrop", "gasFraction_45mm",
               "bedHeight", "kineticEnergy", "rotationalEnergy", "particles", "clampedCells",
               "wallGas", "wallParticles", "wallExchange")

# a copy of the project's shared data, with its README (source and licence)
DIGITISED_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "experiment")
# file -> (column in the file, our name, unit); the README of that folder describes them.
DIGITISED_FILES = {
    "relative_pressure.csv": ("p", "pressure_45mm_fluctuation", "Pa"),
    "solids_fraction.csv": ("voidage", "solids_fraction_45mm", "-"),  # values are SOLIDS fractions
    "height.csv": ("h", "bed_height", "m"),
}


class PostError(Exception):
    """Bad or missing input: the message names the file and what would be valid."""


# ---------------------------------------------------------------------------------------- input
def bed_csv_path(case):
    return os.path.join(case, "postProcessing", "lecosim", "bed.csv")


def read_bed_csv(case):
    """The columns of CASE/postProcessing/lecosim/bed.csv as a dict of float arrays."""
    path = bed_csv_path(case)
    if not os.path.exists(path):
        raise PostError("%s not found (did lecosimFoam run in %s?)" % (path, case))
    with open(path) as f:
        header = f.readline().strip().split(",")
    missing = [c for c in BED_COLUMNS if c not in header]
    if missing:
        raise PostError("%s lacks the column(s) %s; expected the header %s"
                        % (path, ", ".join(missing), ",".join(BED_COLUMNS)))
    raw = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if raw.shape[0] < 2:
        raise PostError("%s has %d sample(s); at least two are needed" % (path, raw.shape[0]))
    if not np.all(np.isfinite(raw)):
        rows = np.where(~np.all(np.isfinite(raw), axis=1))[0]
        raise PostError("%s has non-finite values in %d row(s), the first at data row %d"
                        % (path, len(rows), rows[0] + 1))
    d = {name: raw[:, i] for i, name in enumerate(header)}
    if np.any(np.diff(d["time"]) <= 0):
        i = int(np.argmax(np.diff(d["time"]) <= 0))
        raise PostError("%s: time does not increase at data row %d (t = %g after %g)"
                        % (path, i + 2, d["time"][i + 1], d["time"][i]))
    return d


def read_run_json(case):
    """CASE/run.json written by cases/wachem2001/run, or None for runs older than it."""
    path = os.path.join(case, "run.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        try:
            return json.load(f)
        except ValueError as e:
            raise PostError("%s is not valid JSON: %s" % (path, e))


def run_complete(case, end_time):
    """Whether CASE's run.json records a finished run to at least end_time [s] (the reports
    reuse such runs instead of running them again)."""
    try:
        r = read_run_json(case)
        return bool(r and r.get("finished")) and float(r["end_time"]) >= float(end_time) - 1e-9
    except (PostError, KeyError, ValueError):
        return False


def read_digitised(directory=DIGITISED_DIR):
    """The experiment's series as {our name: (t, values)}; {} when the folder is absent.
    Points are sorted by time and points at an equal time averaged (digitising artefacts)."""
    out = {}
    if not os.path.isdir(directory):
        return out
    for fname, (column, name, _unit) in DIGITISED_FILES.items():
        path = os.path.join(directory, fname)
        if not os.path.exists(path):
            continue
        data = np.genfromtxt(path, delimiter=",", names=True)
        if "t" not in data.dtype.names or column not in data.dtype.names:
            raise PostError("%s: expected the columns t,%s, found %s"
                            % (path, column, ",".join(data.dtype.names)))
        t, y = np.asarray(data["t"], float), np.asarray(data[column], float)
        ok = np.isfinite(t) & np.isfinite(y)
        t, y = t[ok], y[ok]
        tu, inverse = np.unique(t, return_inverse=True)
        yu = np.bincount(inverse, weights=y) / np.bincount(inverse)
        if len(tu) < 2:
            raise PostError("%s has fewer than two points" % path)
        out[name] = (tu, yu)
    return out


def read_particle_vtk(path):
    """A LIGGGHTS `dump custom/vtk` file (legacy VTK POLYDATA, ASCII or BINARY), read with VTK's own
    legacy reader (Debian's python3-vtk9): {'points': (n, 3), array name: (n,) or (n, k)}."""
    try:
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkIOLegacy import vtkPolyDataReader
    except ImportError:
        raise PostError("reading %s needs VTK's Python module (Debian package python3-vtk9; ./lecosim setup "
                        "installs it)" % path)
    if not os.path.isfile(path):
        raise PostError("%s not found" % path)
    reader = vtkPolyDataReader()
    reader.SetFileName(path)
    if not reader.IsFilePolyData():
        raise PostError("%s: not a legacy VTK POLYDATA file" % path)
    reader.ReadAllScalarsOn()
    reader.ReadAllVectorsOn()
    reader.ReadAllFieldsOn()
    reader.Update()
    poly = reader.GetOutput()
    if poly.GetPoints() is None:
        raise PostError("%s has no POINTS" % path)
    out = {"points": vtk_to_numpy(poly.GetPoints().GetData()).astype(float).reshape(-1, 3)}
    data = poly.GetPointData()
    for i in range(data.GetNumberOfArrays()):
        array = data.GetArray(i)
        if array is not None:
            out[array.GetName()] = vtk_to_numpy(array).astype(float)
    return out


def particle_dumps(case):
    """[(step, path)] of CASE/post/particles_<step>.vtk, sorted by step."""
    folder = os.path.join(case, "post")
    found = []
    if os.path.isdir(folder):
        for f in os.listdir(folder):
            if f.startswith("particles_") and f.endswith(".vtk"):
                stem = f[len("particles_"):-len(".vtk")]
                if stem.isdigit():
                    found.append((int(stem), os.path.join(folder, f)))
    return sorted(found)


# ------------------------------------------------------------------------------- preparation
def default_transient(run_length):
    """Start-up discarded before averaging [s]: DEFAULT_TRANSIENT, or a quarter of the run if
    that is shorter (module docstring)."""
    return min(DEFAULT_TRANSIENT, 0.25 * run_length)


def resample_uniform(t, y, rate=RESAMPLE_RATE):
    """(t, y) linearly interpolated to a uniform grid of `rate` Hz from t[0] to t[-1]."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    if len(t) < 2 or np.any(np.diff(t) <= 0):
        raise PostError("resample_uniform needs at least two points with increasing time")
    tu = t[0] + np.arange(int(np.floor((t[-1] - t[0]) * rate + 1e-9)) + 1) / rate
    return tu, np.interp(tu, t, y)


def discard_transient(t, y, transient):
    """The part of (t, y) at and after `transient`."""
    keep = np.asarray(t) >= transient
    return np.asarray(t)[keep], np.asarray(y)[keep]


def series_length(t):
    return float(t[-1] - t[0]) if len(t) > 1 else 0.0


# -------------------------------------------------------------------------------- statistics
def mean_std(t, y):
    """Time average and standard deviation of a uniformly sampled series, with a note when the
    series is shorter than MIN_AVERAGING_TIME."""
    y = np.asarray(y, float)
    if len(y) < 2:
        return {"mean": None, "std": None, "samples": int(len(y)),
                "note": "not computed: fewer than two samples after the transient"}
    length = series_length(t)
    note = None
    if length < MIN_AVERAGING_TIME:
        note = ("not meaningful: only %.3g s after the transient (a mean over bubbles needs "
                ">= %g s, about three bubble cycles)" % (length, MIN_AVERAGING_TIME))
    return {"mean": float(y.mean()), "std": float(y.std()), "samples": int(len(y)),
            "length_s": length, "note": note}


def welch_psd(t, y, target_resolution=TARGET_RESOLUTION):
    """Welch PSD of a uniformly sampled series (module docstring for the segment choice).
    Returns f [Hz], psd [unit^2/Hz], the segment length, the resolution, `note` (why the
    spectrum is not meaningful, or None) and `segments_note` (why the resolution is coarser
    than TARGET_RESOLUTION, or None); f and psd are None with the reason when too short."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    if len(t) < 16:
        return {"f": None, "psd": None, "resolution_hz": None,
                "note": "not computed: %d samples after the transient" % len(t)}
    fs = 1.0 / np.mean(np.diff(t))
    wanted = int(round(fs / target_resolution))
    note, segments_note = None, None
    if len(y) >= wanted * (MIN_SEGMENTS + 1) // 2:
        nperseg = wanted
    else:
        nperseg = len(y) // 2
        segments_note = ("series of %.3g s is shorter than the %.3g s needed for %g Hz resolution with %d "
                "segments: %d segments of %.3g s, resolution %.3g Hz"
                % (series_length(t), wanted * (MIN_SEGMENTS + 1) / 2 / fs, target_resolution,
                   MIN_SEGMENTS, MIN_SEGMENTS, nperseg / fs, fs / nperseg))
    resolution = fs / nperseg
    if resolution > MAX_MEANINGFUL_RESOLUTION:
        note = ("not meaningful: a series of %.3g s gives %.3g Hz resolution (> %g Hz; "
                "needs >= %.3g s)" % (series_length(t), resolution, MAX_MEANINGFUL_RESOLUTION,
                                       2.0 / MAX_MEANINGFUL_RESOLUTION))
    f, psd = signal.welch(y, fs=fs, window="hann", nperseg=nperseg, noverlap=nperseg // 2,
                          nfft=ZERO_PAD_FACTOR * nperseg, detrend="constant", scaling="density")
    return {"f": f, "psd": psd, "fs_hz": float(fs), "nperseg": int(nperseg),
            "segment_s": nperseg / fs, "resolution_hz": float(resolution),
            "meaningful": resolution <= MAX_MEANINGFUL_RESOLUTION, "note": note,
            "segments_note": segments_note}


def dominant_frequency(spectrum, fmin=MIN_PEAK_FREQUENCY, fmax=MAX_PEAK_FREQUENCY):
    """The frequency of the PSD's highest local maximum at or above fmin [Hz] and at least one
    resolution bin above 0 Hz (what lies below is leakage of the mean and of slow drifts), and
    at or below fmax [Hz] (what lies above is step-scale noise, not bubbles),
    refined by a parabola through it and its neighbours. None, with the reason, when the PSD
    has no local maximum there (e.g. it falls monotonically: a bed at rest)."""
    f, psd = spectrum.get("f"), spectrum.get("psd")
    if f is None:
        return {"frequency_hz": None, "note": spectrum.get("note")}
    lowest = max(fmin, spectrum["resolution_hz"])
    inner = np.arange(1, len(f) - 1)
    is_max = ((f[inner] >= lowest) & (f[inner] <= fmax) & (psd[inner] > psd[inner - 1])
              & (psd[inner] >= psd[inner + 1]))
    candidates = inner[is_max]
    if len(candidates) == 0:
        return {"frequency_hz": None,
                "note": "not computed: the PSD has no peak between %.3g and %.3g Hz" % (lowest, fmax)}
    k = int(candidates[np.argmax(psd[candidates])])
    a, b, c = psd[k - 1], psd[k], psd[k + 1]
    den = a - 2 * b + c
    fk = f[k] + (0.5 * (a - c) / den * (f[1] - f[0]) if den < 0 else 0.0)
    return {"frequency_hz": float(fk), "index": k, "psd_at_peak": float(psd[k]),
            "resolution_hz": spectrum["resolution_hz"], "note": spectrum.get("note")}


def peak_width(spectrum, peak):
    """Full width at half maximum [Hz] of the peak found by dominant_frequency, each crossing
    of half the peak's height interpolated linearly; None with a reason when the PSD does not
    fall to half on both sides. Also the width in resolution bins (Hann floor ~1.44)."""
    if peak.get("frequency_hz") is None:
        return {"fwhm_hz": None, "note": peak.get("note")}
    f, psd, k = spectrum["f"], spectrum["psd"], peak["index"]
    half = 0.5 * psd[k]
    left = k
    while left > 0 and psd[left] > half:
        left -= 1
    right = k
    while right < len(psd) - 1 and psd[right] > half:
        right += 1
    if psd[left] > half or psd[right] > half:
        return {"fwhm_hz": None,
                "note": "not computed: the PSD does not fall to half the peak on both sides "
                        "(above 0 Hz and below %g Hz)" % f[-1]}
    fl = np.interp(half, [psd[left], psd[left + 1]], [f[left], f[left + 1]])
    fr = np.interp(half, [psd[right], psd[right - 1]], [f[right], f[right - 1]])
    width = float(fr - fl)
    res = spectrum["resolution_hz"]
    return {"fwhm_hz": width, "bins": width / res, "window_floor_hz": HANN_FWHM_BINS * res,
            "note": spectrum.get("note")}


def spectral_peak(t, y):
    """Welch PSD, dominant frequency and its width of one series: the three together."""
    spectrum = welch_psd(t, y)
    peak = dominant_frequency(spectrum)
    width = peak_width(spectrum, peak)
    return spectrum, {"frequency_hz": peak.get("frequency_hz"), "fwhm_hz": width.get("fwhm_hz"),
                      "fwhm_bins": width.get("bins"),
                      "resolution_hz": spectrum.get("resolution_hz"),
                      "segment_s": spectrum.get("segment_s"),
                      "segments_note": spectrum.get("segments_note"),
                      "note": spectrum.get("note") or peak.get("note"),
                      "fwhm_note": width.get("note") if width.get("fwhm_hz") is None else None}


def psd_slope(spectrum, fmin=PSD_SLOPE_FMIN, fmax=PSD_SLOPE_FMAX, bands_per_decade=PSD_SLOPE_BANDS):
    """Slope of log10 PSD against log10 f from fmin to fmax [Hz] (Fig. 7's power-law fall-off above
    5 Hz): the PSD averaged in log-spaced bands (bands_per_decade per decade, so that each decade
    weighs alike), then a least-squares line through log10 of the band means at their log-centre
    frequencies. fmax is cut to the spectrum's last frequency. None, with the reason, when fewer
    than three bands hold a point."""
    f, psd = spectrum.get("f"), spectrum.get("psd")
    out = {"slope": None, "fmin_hz": float(fmin), "fmax_hz": None, "bands": 0, "note": spectrum.get("note")}
    if f is None:
        return out
    fmax = min(float(fmax), float(f[-1]))
    out["fmax_hz"] = fmax
    if fmax <= fmin:
        out["note"] = "not computed: the spectrum ends at %.3g Hz, below %.3g Hz" % (f[-1], fmin)
        return out
    edges = 10 ** np.linspace(np.log10(fmin), np.log10(fmax),
                              max(2, int(round(bands_per_decade * np.log10(fmax / fmin)))) + 1)
    x, y = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        inside = (f >= lo) & (f < hi) & (psd > 0)
        if inside.any():
            x.append(0.5 * (np.log10(lo) + np.log10(hi)))
            y.append(np.log10(psd[inside].mean()))
    out["bands"] = len(x)
    if len(x) < 3:
        out["note"] = "not computed: %d band(s) with a point between %.3g and %.3g Hz" % (len(x), fmin, fmax)
        return out
    out["slope"] = float(np.polyfit(x, y, 1)[0])
    return out


def bubble_cycle(t, bed_height, period, start_after, count=10):
    """`count` equidistant times over one bubble cycle of length `period` [s]: the cycle starts
    at the lowest bed height (the bed collapsed, a bubble forming at the distributor) within the
    first period after `start_after`, and the last time is one step before the cycle closes."""
    if period is None or not np.isfinite(period) or period <= 0:
        raise PostError("bubble_cycle: period must be > 0 s, got %r" % (period,))
    t, h = np.asarray(t, float), np.asarray(bed_height, float)
    window = (t >= start_after) & (t < start_after + period)
    if window.sum() < 2:
        raise PostError("bubble_cycle: no samples between %.3g s and %.3g s (the run ends at "
                        "%.3g s)" % (start_after, start_after + period, t[-1]))
    t0 = t[window][np.argmin(h[window])]
    times = t0 + period * np.arange(count) / count
    if times[-1] > t[-1]:
        raise PostError("bubble_cycle: the cycle from %.3g s needs the run to reach %.3g s; it "
                        "ends at %.3g s" % (t0, times[-1], t[-1]))
    return times


# ------------------------------------------------------------------------------------ output
def json_safe(x):
    """x with every NaN/inf replaced by None and numpy scalars by Python ones (no NaN in JSON)."""
    if isinstance(x, dict):
        return {k: json_safe(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [json_safe(v) for v in x]
    if isinstance(x, np.ndarray):
        return json_safe(x.tolist())
    if isinstance(x, (np.bool_,)):
        return bool(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x) if np.isfinite(x) else None
    return x
