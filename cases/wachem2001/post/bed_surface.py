"""The bed height from the particle dumps, two definitions beside the solver's (bed.csv `bedHeight`:
from the top down, the first height where the plane average of 1 - eps_g over the rows of GAS CELLS
reaches 0.2625, half the packed bed's 0.525; foam_solver/README.md):

* dense layer (`dense_layer_height`): the particles' own plane-averaged solids fraction in
  horizontal slabs one particle diameter thick (slab centres every SLICE = 0.1 d_p); from the top
  down, the highest slab centre where it reaches half the packed bed's value. 3D: the exact volume
  of the spheres in the slab over width x depth, against 0.525 / 2 = 0.2625 (the experiment's
  packed solids fraction, as the solver's criterion). 2D: the discs' exact area in the slab over
  width x d_p, against half of 0.7215, the area fraction that eq. 17 maps to the packed 0.525 (the
  translation of strategy A). Unlike the gas cells (6.5 d_p high) it resolves the surface to a
  tenth of a diameter.
* front edge (`front_edge_height`), video-like: the bed seen from the front as the experiment's
  camera saw it (25 frames/s, through the whole 8 mm depth). Pixels of PIXEL = d_p / 4 across the
  column are covered where a particle's outline, projected through the depth, covers their centre;
  the coverage is smoothed over a box of VIDEO_BOX = 3 d_p square (a camera tells dense from sparse,
  not single particles); the bed's own coverage is the 95th percentile of the smoothed image
  (BED_COVERAGE_PERCENTILE); in each pixel column the edge is the highest height where the
  smoothed coverage reaches half of it; the bed height is the mean of the edges across the width
  (columns without particles count at the floor).

Both ignore particles thrown above the bed: in the paper's column a single particle adds 0.2 %
(3D) or 1.4 % (2D) to a slab's solids fraction and at most 9 % to a video box's coverage. `dump_heights(case)` applies both to
every dump of a run (post/particles_*.vtk, every 0.02 s) and caches the series in
CASE/plots/dump_bed_heights.csv (recomputed when a dump is newer).
"""
import os

import numpy as np
from scipy import ndimage

import bedstats as bs

SLICE = 0.1                       # d_p: the slab centres' spacing
PACKED_SOLIDS_FRACTION = 0.525    # the experiment's packed bed (voidage 0.475)
HOOMANS_PREFACTOR = 2.0 / np.sqrt(np.pi * np.sqrt(3.0))  # eq. (17)
PACKED_AREA_FRACTION = (PACKED_SOLIDS_FRACTION / HOOMANS_PREFACTOR) ** (2.0 / 3.0)  # 0.7215
PIXEL = 0.25                      # d_p
VIDEO_BOX = 3.0                   # d_p
BED_COVERAGE_PERCENTILE = 95.0
CACHE = "dump_bed_heights.csv"


def _check(points, radius):
    points, radius = np.asarray(points, float), np.asarray(radius, float)
    if points.ndim != 2 or points.shape[1] != 3 or len(points) != len(radius):
        raise bs.PostError("bed_surface: points of shape %s and %d radii; expected (n, 3) and n"
                           % (points.shape, len(radius)))
    if len(points) == 0:
        raise bs.PostError("bed_surface: no particles")
    return points, radius


def _below(u, r, dimension):
    """Volume (3D: of a sphere, per nothing) or area (2D: of a disc) below the height u from its
    centre, u clipped to [-r, r]."""
    u = np.clip(u, -r, r)
    if dimension == 3:
        return np.pi * (r * r * (u + r) - (u ** 3 + r ** 3) / 3.0)
    s = u / r
    return r * r * (0.5 * np.pi + np.arcsin(s) + s * np.sqrt(np.maximum(0.0, 1.0 - s * s)))


def solids_profile(points, radius, width, depth, dimension, diameter=None):
    """(y, fraction): the slab centres y [m] (every SLICE d_p from 0) and the particles' solids
    fraction in the slab one d_p thick around each (3D: volume over width x depth x d_p; 2D: area
    over width x d_p)."""
    points, radius = _check(points, radius)
    d = float(diameter if diameter is not None else 2 * np.median(radius))
    h = SLICE * d
    top = float((points[:, 1] + radius).max())
    n = int(np.ceil(top / h)) + 12
    yc, r = points[:, 1], radius
    first = np.floor((yc - r) / h).astype(int)
    span = int(np.ceil(2 * r.max() / h)) + 2
    fine = np.zeros(n + span + 1)
    for j in range(span):
        lo = (first + j) * h
        part = _below(lo + h - yc, r, dimension) - _below(lo - yc, r, dimension)
        idx = first + j
        ok = (idx >= 0) & (part > 0)
        fine += np.bincount(idx[ok], weights=part[ok], minlength=len(fine))[:len(fine)]
    per = int(round(1.0 / SLICE))   # fine slices per slab of one d_p
    slab = np.convolve(fine, np.ones(per), mode="full")[:len(fine)]   # slab [y - d, y) ends at edge k+1
    # slab k covers fine slices k-per+1..k, i.e. [(k - per + 1) h, (k + 1) h): centre (k + 1 - per / 2) h
    y = (np.arange(len(fine)) + 1 - per / 2.0) * h
    cross = width * (depth if dimension == 3 else 1.0) * d
    return y, slab / cross


def dense_layer_height(points, radius, width, depth, dimension, diameter=None):
    """The highest slab centre where the particles' solids fraction reaches half the packed bed's
    (module docstring); 0 when no slab does."""
    y, frac = solids_profile(points, radius, width, depth, dimension, diameter)
    threshold = 0.5 * (PACKED_SOLIDS_FRACTION if dimension == 3 else PACKED_AREA_FRACTION)
    above = np.nonzero(frac >= threshold)[0]
    if len(above) == 0:
        return 0.0
    k = int(above[-1])
    if k + 1 >= len(frac):
        return float(y[k])
    # between slab centres k (>= threshold) and k + 1 (below), linearly
    w = (frac[k] - threshold) / (frac[k] - frac[k + 1]) if frac[k] > frac[k + 1] else 0.0
    return float(y[k] + w * (y[k + 1] - y[k]))


def front_image(points, radius, width, diameter=None):
    """The front view (x-y, through the whole depth): a boolean image of pixels PIXEL d_p wide,
    rows from y = 0 upward; a pixel is covered where its centre lies inside a particle's outline."""
    points, radius = _check(points, radius)
    d = float(diameter if diameter is not None else 2 * np.median(radius))
    px = PIXEL * d
    nx = max(1, int(round(width / px)))
    px = width / nx
    top = float((points[:, 1] + radius).max())
    ny = int(np.ceil(top / px)) + int(np.ceil(VIDEO_BOX * d / px)) + 2
    image = np.zeros((ny, nx), bool)
    reach = int(np.ceil(radius.max() / px)) + 1
    ci, cj = np.floor(points[:, 0] / px).astype(int), np.floor(points[:, 1] / px).astype(int)
    for di in range(-reach, reach + 1):
        for dj in range(-reach, reach + 1):
            i, j = ci + di, cj + dj
            inside = ((i + 0.5) * px - points[:, 0]) ** 2 + ((j + 0.5) * px - points[:, 1]) ** 2 <= radius ** 2
            ok = inside & (i >= 0) & (i < nx) & (j >= 0) & (j < ny)
            image[j[ok], i[ok]] = True
    return image, px


def front_edge_height(points, radius, width, diameter=None):
    """The video-like bed height (module docstring) [m]."""
    points, radius = _check(points, radius)
    d = float(diameter if diameter is not None else 2 * np.median(radius))
    image, px = front_image(points, radius, width, d)
    box = max(1, int(round(VIDEO_BOX * d / px)))
    smooth = ndimage.uniform_filter(image.astype(float), size=box, mode="reflect")  # the walls mirror
    bed = np.percentile(smooth, BED_COVERAGE_PERCENTILE)
    if bed <= 0:
        return 0.0
    threshold = 0.5 * bed
    heights = np.zeros(image.shape[1])
    for i in range(image.shape[1]):
        col = smooth[:, i]
        rows = np.nonzero(col >= threshold)[0]
        if len(rows) == 0:
            continue
        k = int(rows[-1])
        frac = (col[k] - threshold) / (col[k] - col[k + 1]) if k + 1 < len(col) and col[k] > col[k + 1] else 0.0
        heights[i] = (k + 0.5 + frac) * px
    return float(heights.mean())


def dump_heights(case, width, depth, dimension, particle_dt):
    """{'time', 'dense_layer', 'front_edge'} arrays over the run's dumps (cached, module docstring);
    None when the run has no dumps."""
    dumps = bs.particle_dumps(case)
    if not dumps:
        return None
    cache = os.path.join(case, "plots", CACHE)
    newest = max(os.path.getmtime(p) for _, p in dumps)
    if os.path.exists(cache) and os.path.getmtime(cache) >= newest:
        data = np.loadtxt(cache, delimiter=",", skiprows=1, ndmin=2)
        if len(data) == len(dumps):
            return {"time": data[:, 0], "dense_layer": data[:, 1], "front_edge": data[:, 2]}
    rows = []
    for step, path in dumps:
        frame = bs.read_particle_vtk(path)
        if "radius" not in frame:
            raise bs.PostError("%s has no radius array: the dumps must hold the particles' radius" % path)
        pts, rad = frame["points"], frame["radius"]
        rows.append((step * particle_dt, dense_layer_height(pts, rad, width, depth, dimension),
                     front_edge_height(pts, rad, width)))
    data = np.array(rows)
    os.makedirs(os.path.dirname(cache), exist_ok=True)
    np.savetxt(cache, data, delimiter=",", header="time,dense_layer,front_edge", comments="", fmt="%.8g")
    return {"time": data[:, 0], "dense_layer": data[:, 1], "front_edge": data[:, 2]}
