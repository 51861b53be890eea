"""The named beds of the case: the paper's pseudo-2D bed (van Wachem et al. 2001, Table 1), the same
bed with strategy C's literal 4080 particles, and the real 3D column of the experiment.

A preset gives the bed (column, particles, gas) and the porosity strategy; every value of it can be
overridden by an option of the run (or a --case file). Particle counts: None means "the count of
the strategy's rule" (lecosim-bed-count, the coupler's arithmetic, docs/coupler.md).
"""

# Table 1 and section 5 of the paper; the 3D column's 39 g and 8 mm from the experiment
# (/work/shared/notes/3d_and_parallel.md).
COLUMN_WIDTH = 0.0898      # m, the paper's D_T (the experiment's column is 90 mm wide)
COLUMN_HEIGHT = 0.5        # m
COLUMN_DEPTH_3D = 0.008    # m, the experiment's column depth
PARTICLE_DIAMETER = 1.545e-3   # m
PARTICLE_DENSITY = 1150.0      # kg/m3, polystyrene
GAS_DENSITY = 1.28             # kg/m3, air (Table 1)
GAS_VISCOSITY = 1.7e-5         # Pa s
BED_MASS_3D = 0.039            # kg: 39 g, 17,562 spheres of 1.545 mm
PARTICLES_2D = 3110            # Table 1, strategies A and B
PARTICLES_C_PAPER = 4080       # Table 1, strategy C as printed (the ideal packing gives 3910)

# Cells across the 8 mm depth of the 3D column by default: one (10 x 8 mm cells, 6.5 x 5.2 d_p).
# Measured on the settled bed at 0.3 m/s: two cells give the same pressure drop (288.5 against
# 288.4 Pa) at about 1.5 times the gas and exchange cost, and 4 mm cells (2.6 d_p) are below the
# ~3 d_p where cloud-in-cell averaging alone holds (docs/history.md, 2026-12-17).
DEFAULT_DEPTH_CELLS_3D = 1

STRATEGIES = ("A", "B", "C", "XuYu", "3D")

PRESETS = {
    "paper-2D": {
        "what": "the paper's pseudo-2D bed (Table 1): 0.0898 x 0.5 m, spheres moving in a plane, gas cells "
                "one particle diameter deep; 3110 particles (A, B, XuYu) or the strategy's count (C: 3910)",
        "dimension": 2, "strategy": "A", "width": COLUMN_WIDTH, "height": COLUMN_HEIGHT, "depth": None,
        "diameter": PARTICLE_DIAMETER, "density": PARTICLE_DENSITY, "particles": None, "mass": None,
        "gas_density": GAS_DENSITY, "gas_viscosity": GAS_VISCOSITY,
    },
    "paper-C-4080": {
        "what": "the paper's 2D bed with strategy C and the paper's literal 4080 particles (Table 1; the "
                "ideal 2D packing of the bed gives 3910, docs/coupler.md)",
        "run_name": "C4080",   # the default run name's first part (other presets: the strategy)
        "dimension": 2, "strategy": "C", "width": COLUMN_WIDTH, "height": COLUMN_HEIGHT, "depth": None,
        "diameter": PARTICLE_DIAMETER, "density": PARTICLE_DENSITY, "particles": PARTICLES_C_PAPER, "mass": None,
        "gas_density": GAS_DENSITY, "gas_viscosity": GAS_VISCOSITY,
    },
    "column-3D": {
        "what": "the experiment's column in 3D: 0.0898 m wide (the paper's D_T; the column is 90 mm), "
                "0.008 m deep, 0.5 m high; 39 g = 17,562 spheres; true volume fraction (strategy 3D)",
        "dimension": 3, "strategy": "3D", "width": COLUMN_WIDTH, "height": COLUMN_HEIGHT, "depth": COLUMN_DEPTH_3D,
        "diameter": PARTICLE_DIAMETER, "density": PARTICLE_DENSITY, "particles": None, "mass": BED_MASS_3D,
        "gas_density": GAS_DENSITY, "gas_viscosity": GAS_VISCOSITY,
    },
}


def preset_for(strategy, dimension):
    """The preset a run without --preset starts from: the 3D column for strategy 3D or dimension 3,
    else the paper's 2D bed."""
    return "column-3D" if strategy == "3D" or dimension == 3 else "paper-2D"
