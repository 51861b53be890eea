"""Writes a run's case folder from its settings: the gas mesh, boundary conditions, gas properties
and decomposition as structured OpenFOAM dictionaries (foamdict), the dictionaries kept in
template/ (controlDict, couplingProperties, fvSchemes, fvSolution) with their @KEY@ values filled
in, the LIGGGHTS scripts (liggghts_script) and the initial bed.

Mesh contract with lecosimFoam: one hex block, simpleGrading (1 1 1), cells numbered x fastest;
patches inlet (bottom, superficial-velocity inlet), outlet (top, 1.013e5 Pa), walls (x faces),
frontAndBack (z faces): empty in 2D (one cell deep), wall in 3D with noSlip or slip gas.
"""
import os
import re
import shutil

from . import foamdict as fd
from . import beddata, decomposition, liggghts_script, loose_bed
from .foamdict import Comment, Dict, List, Raw
from .validation import CaseError

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TEMPLATE = os.path.join(HERE, "template")
OUTLET_PRESSURE = 101300.0   # Pa, section 5: 1.013e5 Pa
WRITER = "case_writer.py"
TEMPLATE_FILES = ("system/controlDict", "constant/couplingProperties", "system/fvSchemes", "system/fvSolution")


def write_block_mesh(case, s):
    zlo, zhi = -s.depth / 2, s.depth / 2
    if s.dimension == 3:
        note = ("The 3D column: %d x %d x %d cells of %.4g x %.4g x %.4g mm; front and back are walls."
                % (s.cells, s.rows, s.depth_cells, 1e3 * s.cell_width, 1e3 * s.cell_height, 1e3 * s.cell_depth))
    else:
        note = ("One cell deep: the 2D bed (%d x %d cells of %.4g x %.4g mm). The cells are one particle diameter deep:\n"
                "the solids of a cell then have the volume fraction the gas sees (as eq. 18 of Xu & Yu assumes), and the\n"
                "gas carries the weight of the 2D bed, N m_p g / (W d_p), the pressure drop of the real column."
                % (s.cells, s.rows, 1e3 * s.cell_width, 1e3 * s.cell_height))
    front_back = "wall" if s.dimension == 3 else "empty"
    content = Dict(
        Comment("Column %.6g m wide, %.6g m high, %.6g m deep. Cell ordering x fastest, as lecosim's coupler requires.\n%s"
                % (s.width, s.height, s.depth, note)),
        ("width", s.width), ("height", s.height), ("depth", s.depth), ("zlo", zlo), ("zhi", zhi), ("scale", 1),
        ("vertices", List(Raw("(0      0       $zlo)"), Raw("($width 0       $zlo)"), Raw("($width $height $zlo)"),
                          Raw("(0      $height $zlo)"), Raw("(0      0       $zhi)"), Raw("($width 0       $zhi)"),
                          Raw("($width $height $zhi)"), Raw("(0      $height $zhi)"))),
        ("blocks", List(Raw("hex (0 1 2 3 4 5 6 7) (%d %d %d) simpleGrading (1 1 1)" % (s.cells, s.rows, s.depth_cells)))),
        ("boundary", List(
            Dict(("inlet", Dict(("type", "patch"), ("faces", Raw("((1 5 4 0))"), "distributor")))),
            Dict(("outlet", Dict(("type", "patch"), ("faces", Raw("((3 7 6 2))"), "top, 1.013e5 Pa")))),
            Dict(("walls", Dict(("type", "wall"), ("faces", Raw("((0 4 7 3) (2 6 5 1))"), "side walls, x")))),
            Dict(("frontAndBack", Dict(("type", front_back), ("faces", Raw("((0 3 2 1) (4 5 6 7))"),
                                        "z faces: %s" % ("walls of the 3D column" if s.dimension == 3 else "2D"))))))))
    fd.write(os.path.join(case, "system", "blockMeshDict"), "dictionary", "blockMeshDict", content,
             liggghts_script.describe(s), WRITER)


def write_fields(case, s):
    inlet_u = ("inlet", Dict(("type", "fixedValue"), ("value", Raw("uniform (0 %s 0)" % fd.number(s.U)))),
               "set to U/eps_g each step")
    if s.dimension == 3:
        fb_u, fb_p = Dict(("type", s.front_back)), Dict(("type", "fixedFluxPressure"), ("value", Raw("uniform %s" % fd.number(OUTLET_PRESSURE))))
    else:
        fb_u = fb_p = Dict(("type", "empty"))
    fd.write(os.path.join(case, "0", "U"), "volVectorField", "U", Dict(
        ("dimensions", Raw("[0 1 -1 0 0 0 0]")), ("internalField", Raw("uniform (0 %s 0)" % fd.number(s.U))),
        ("boundaryField", Dict(
            inlet_u,
            ("outlet", Dict(("type", "pressureInletOutletVelocity"), ("value", Raw("uniform (0 0 0)")))),
            ("walls", Dict(("type", "noSlip"))),
            ("frontAndBack", fb_u, "gas on the front and back walls (--front-back)" if s.dimension == 3 else "")))),
        liggghts_script.describe(s), WRITER)
    p = Raw("uniform %s" % fd.number(OUTLET_PRESSURE))
    fd.write(os.path.join(case, "0", "p"), "volScalarField", "p", Dict(
        ("dimensions", Raw("[1 -1 -2 0 0 0 0]")), ("internalField", p),
        ("boundaryField", Dict(
            ("inlet", Dict(("type", "fixedFluxPressure"), ("value", p))),
            ("outlet", Dict(("type", "fixedValue"), ("value", p)), "section 5: 1.013e5 Pa"),
            ("walls", Dict(("type", "fixedFluxPressure"), ("value", p))),
            ("frontAndBack", fb_p)))),
        liggghts_script.describe(s), WRITER)


def write_properties(case, s):
    fd.write(os.path.join(case, "constant", "g"), "uniformDimensionedVectorField", "g", Dict(
        ("dimensions", Raw("[0 1 -2 0 0 0 0]")), ("value", Raw("(0 -9.81 0)"))), liggghts_script.describe(s), WRITER)
    fd.write(os.path.join(case, "constant", "transportProperties"), "dictionary", "transportProperties", Dict(
        Comment("the gas (Table 1: air, 1.28 kg/m3, 1.7e-5 Pa s; --gas-density, --gas-viscosity)"),
        ("rhoGas", s.gas_density, "[kg/m3]"), ("muGas", s.gas_viscosity, "[Pa s]"),
        Comment("Distributor: eps_g u = U, the superficial velocity"),
        ("superficialInlets", Raw("(inlet)")),
        ("superficialVelocity", Raw("(0 %s 0)" % fd.number(s.U)), "[m/s]")), liggghts_script.describe(s), WRITER)


def write_decomposition(case, s, np_):
    """system/decomposeParDict for --np N > 1 and, as decomposePar's method manual, the rank of every
    cell in constant/cellDecomposition: slabs of whole rows rising with the rank, cut by
    --decomposition (bedcase/decomposition.py) from the case's initial bed (<case>/bed.data).
    Returns run.json's description of the cut (None on one rank)."""
    if np_ == 1:
        fd.write(os.path.join(case, "system", "decomposeParDict"), "dictionary", "decomposeParDict", Dict(
            Comment("One MPI rank: not decomposed (decomposePar runs for --np N > 1 only)."),
            ("numberOfSubdomains", 1), ("method", "simple"),
            ("simpleCoeffs", Dict(("n", Raw("(1 1 1)")), ("delta", 0.001)))), liggghts_script.describe(s), WRITER)
        return None
    bed = beddata.BedData(os.path.join(case, "bed.data"))
    counts = decomposition.row_counts(bed.positions[:, 1], s.rows, s.cell_height)
    if s.decomposition == "balanced":
        firsts = decomposition.balanced_rows(counts, np_)
        why = ("balanced: each slab about 1/%d of the %d particles of the initial bed (bed.data), as LIGGGHTS runs on\n"
               "every rank with the particles of its slab" % (np_, bed.atoms))
    else:
        firsts = decomposition.equal_rows(s.rows, np_)
        why = "equal: the rows shared out as evenly as whole rows allow%s" % (
            "\n(--particle-decomposition master: the particles run on the master, the gas alone is decomposed)"
            if s.particle_decomposition == "master" else "")
    slabs = decomposition.slabs(firsts, s.rows, s.cell_height, counts)
    fd.write(os.path.join(case, "system", "decomposeParDict"), "dictionary", "decomposeParDict", Dict(
        Comment("Read by decomposePar for --np N > 1: the column (%d x %d x %d cells) cut into %d slabs of whole rows, rank 0\n"
                "at the bottom and the ranks rising with y (particleDecomposition slabs needs it).\n"
                "--decomposition %s.\n"
                "Rows of each rank: %s.\n"
                "constant/%s gives the rank of every cell in blockMesh's order (x fastest, then y, then z)."
                % (s.cells, s.rows, s.depth_cells, np_, why,
                   ", ".join("%d-%d (%d particles)" % (sl["rows"][0], sl["rows"][1], sl["particles"]) for sl in slabs),
                   decomposition.DATA_FILE)),
        ("numberOfSubdomains", np_), ("method", "manual"),
        ("manualCoeffs", Dict(("dataFile", '"%s"' % decomposition.DATA_FILE)))), liggghts_script.describe(s), WRITER)
    fd.write_label_list(os.path.join(case, "constant", decomposition.DATA_FILE), decomposition.DATA_FILE,
                        decomposition.cell_ranks(firsts, s.cells, s.rows, s.depth_cells),
                        "the MPI rank of every gas cell (decomposePar method manual)", WRITER)
    return {"method": s.decomposition, "decomposePar": "manual (constant/%s)" % decomposition.DATA_FILE,
            "bed": "bed.data, %d particles" % bed.atoms, "slabs": slabs}


def fill_template(rel, values, case):
    """template/<rel> with every @KEY@ replaced by values[KEY]; a placeholder without a value is an
    error naming the file and the key."""
    with open(os.path.join(TEMPLATE, rel)) as f:
        text = f.read()
    def value(m):
        key = m.group(1)
        if key not in values:
            raise CaseError("template/%s: no value for @%s@ (the run script knows %s)" % (rel, key, ", ".join(sorted(values))))
        return values[key]
    text = re.sub(r"@([A-Z][A-Z0-9_]*)@", value, text)
    with open(os.path.join(case, rel), "w") as f:
        f.write(text)


def coupling_entries(s):
    """Optional couplingProperties entries of the coupler's newer models: written only when given, so
    that a solver that does not know them is not handed them."""
    out = []
    if s.smoothing is not None:
        out.append("smoothing        %s;   // --smoothing" % s.smoothing)
    if s.smoothing_length is not None:
        out.append("smoothingLength  %s;   // [m] --smoothing-length" % fd.number(s.smoothing_length))
    if s.coupling is not None:
        out.append("coupling         %s;   // --coupling" % s.coupling)
    entry = particle_decomposition_entry(s)
    if entry:
        out.append(entry)
    return out


def particle_decomposition_entry(s):
    """couplingProperties' particleDecomposition of --particle-decomposition with --np > 1; None on one
    rank (the key has no effect there and is not written)."""
    if s.particle_decomposition == "master":
        return "particleDecomposition master;   // --particle-decomposition master: LIGGGHTS on the master alone"
    if s.particle_decomposition == "slabs":
        return "particleDecomposition slabs;    // --particle-decomposition slabs: LIGGGHTS on every rank, in its slab"
    return None


def set_particle_decomposition(case, s):
    """A continued run's particleDecomposition (its --np may have changed): the entry of
    particle_decomposition_entry in place of any written before."""
    path = os.path.join(case, "constant", "couplingProperties")
    with open(path) as f:
        lines = [line for line in f.read().splitlines() if not line.startswith("particleDecomposition ")]
    entry = particle_decomposition_entry(s)
    with open(path, "w") as f:
        f.write("\n".join(lines + ([entry] if entry else [])) + "\n")


def set_solver_controls(case, s, momentum_predictor):
    """The p solver for this run's ranks (sparseCholesky factorises one serial mesh, so more than one
    rank gets PCG) and, when given, PIMPLE's momentumPredictor."""
    path = os.path.join(case, "system", "fvSolution")
    fd.set_entry(path, "solvers/p/solver", s.p_solver)
    if momentum_predictor is not None:
        fd.set_entry(path, "PIMPLE/momentumPredictor", "yes" if momentum_predictor == "on" else "no")


def write_case(s):
    """A new case folder for the settings s (the folder is replaced); returns run.json's description of
    the decomposition (write_decomposition)."""
    case = s.case_dir
    shutil.rmtree(case, ignore_errors=True)
    for sub in ("0", "constant", "system", "post"):
        os.makedirs(os.path.join(case, sub))
    write_block_mesh(case, s)
    write_fields(case, s)
    write_properties(case, s)
    values = {"END_TIME": fd.number(s.time), "DT": fd.number(s.dt), "WRITE_INTERVAL": fd.number(s.write_interval),
              "DRAG": s.drag, "STRATEGY": s.strategy, "AVERAGING": s.averaging,
              "PRESSURE_GRADIENT_FORCE": s.pressure_gradient_force, "SHEAR_FORCE": s.shear_force}
    for rel in TEMPLATE_FILES:
        fill_template(rel, values, case)
    extra = coupling_entries(s)
    if extra:
        with open(os.path.join(case, "constant", "couplingProperties"), "a") as f:
            f.write("\n// The coupler's smoothing and coupling models, where the particles run (options of cases/wachem2001/run)\n" + "\n".join(extra) + "\n")
    set_solver_controls(case, s, s.momentum_predictor or "off")
    liggghts_script.write_run_scripts(case, s)
    bed = os.path.join(case, "bed.data")
    if s.bed_file:
        shutil.copyfile(s.bed_file, bed)
    else:
        lattice = loose_bed.Lattice(s.particles, s.diameter, s.width, s.height, s.depth, s.dimension)
        loose_bed.write_data(bed, lattice, s.seed, s.density, "%d particles on loose rows, seed %d (cases/wachem2001/run "
                             "--bed loose)" % (s.particles, s.seed))
    open(os.path.join(case, s.name + ".foam"), "w").close()   # for ParaView's OpenFOAM reader
    return write_decomposition(case, s, s.np)
