#!/usr/bin/env python3
"""lecosimFoam refuses a bad case with a message that names what is wrong and what would be valid.

Each case below is the packed-bed case with one thing broken; the solver must exit non-zero and
print a line matching the expected pattern (never a crash or a stack trace without a reason). An
unknown keyword in one of our dictionaries (couplingProperties, transportProperties, the bedMonitor
function object) is such a thing: ignored, its default would be used without a word.

usage: check_bad_input.py SOLVER PACKED_BED_TEMPLATE WORKDIR
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pylib"))
import foamcase  # noqa: E402

SUBSTITUTE = {"@U@": "0.3", "@DRAG@": "WenYu", "@STRATEGY@": "A"}

MONITOR = "runTimeModifiable false;\nfunctions { lecosim { type bedMonitor; %s } }"

# name, [(file to edit, old, new), ...], pattern the output must contain
CASES = [
    ("unknown porosity strategy", [("constant/couplingProperties", 'porosity         "A";', 'porosity         "Z";')],
     r"porosity.*Z.*3D, A, B, C, XuYu"),
    ("unknown drag law", [("constant/couplingProperties", "dragLaw          WenYu;", "dragLaw          Stokes;")],
     r"Stokes.*Gidaspow, WenYu"),
    ("pressure-gradient force not a switch", [("constant/couplingProperties",
     "dragLaw          WenYu;", "dragLaw          WenYu;\npressureGradientForce maybe;")],
     r"pressureGradientForce maybe is not a switch; valid values: on off"),
    ("unknown smoothing", [("constant/couplingProperties", "dragLaw          WenYu;", "dragLaw          WenYu;\nsmoothing gaussian;")],
     r"smoothing.*gaussian.*diffusion, none"),
    ("negative smoothing length", [("constant/couplingProperties", "dragLaw          WenYu;",
     "dragLaw          WenYu;\nsmoothing diffusion;\nsmoothingLength -3e-3;")],
     r"smoothingLength = -0.003 \[m\]: must lie in \[0, inf\)"),
    ("smoothing length wider than 4 cells", [("constant/couplingProperties", "dragLaw          WenYu;",
     "dragLaw          WenYu;\nsmoothing diffusion;\nsmoothingLength 0.05;")],
     r"smoothingLength = 0.05 \[m\].*4 cell spacings"),
    ("smoothing length without smoothing diffusion", [("constant/couplingProperties", "dragLaw          WenYu;",
     "dragLaw          WenYu;\nsmoothingLength 3e-3;")],
     r"smoothingLength 0.003 is given but smoothing is none"),
    ("unknown coupling", [("constant/couplingProperties", "dragLaw          WenYu;", "dragLaw          WenYu;\ncoupling exact;")],
     r"coupling.*exact.*conservative, paper"),
    ("no particles keyword", [("constant/couplingProperties", "particles        on;", "")],
     r"couplingProperties: keyword particles is missing; valid values: on"),
    # unknown keywords of our dictionaries: named, with the closest valid one and the whole list
    ("couplingProperties keyword misspelt", [("constant/couplingProperties", "solidsAveraging  centreCounting;",
     "solidsAveragin  areaWeighted;")],
     r"constant/couplingProperties: unknown keyword 'solidsAveragin' \(did you mean solidsAveraging\?\);"
     r" valid keywords: coupling, depth, dragLaw, .*smoothing, smoothingLength, solidsAveraging"),
    ("couplingProperties monitor entry (moved)", [("constant/couplingProperties", "particles        on;",
     "particles        on;\nmonitor { sampleInterval 1e-3; }")],
     r"unknown keyword 'monitor'.*\n.*function object bedMonitor now: system/controlDict"),
    ("transportProperties keyword misspelt", [("constant/transportProperties", "muGas   1.7e-5;",
     "muGas   1.7e-5;\nrhoGass 1.28;")],
     r"constant/transportProperties: unknown keyword 'rhoGass' \(did you mean rhoGas\?\); valid keywords: muGas, rhoGas,"
     r" superficialInlets, superficialVelocity"),
    ("superficialVelocity without superficialInlets", [("constant/transportProperties", "superficialInlets   (inlet);", "")],
     r"superficialVelocity is given but superficialInlets is not"),
    ("monitor keyword misspelt", [("system/controlDict", "runTimeModifiable false;", MONITOR % "samplInterval 1e-3;")],
     r"function object lecosim \(bedMonitor\) in system/controlDict: unknown keyword 'samplInterval'"
     r" \(did you mean sampleInterval\?\); valid keywords: .*bedSurfaceSolidsFraction.*wallPressureHeights"),
    ("monitor executeControl (not a keyword of it)", [("system/controlDict", "runTimeModifiable false;",
     MONITOR % "executeControl timeStep; executeInterval 10;")],
     r"unknown keyword 'execute(Control|Interval)'.*\n.*samples every sampleInterval itself"),
    ("monitor sampleInterval not a whole number of gas steps", [("system/controlDict", "runTimeModifiable false;",
     MONITOR % "sampleInterval 1.5e-4;")],
     r"sampleInterval 0.00015 s is not a whole number of gas steps \(deltaT 0.0001 s in system/controlDict: 1.5 steps\)"),
    ("monitor height outside the column", [("system/controlDict", "runTimeModifiable false;",
     MONITOR % "wallPressureHeights (0.005 0.6);")],
     r"wallPressureHeights entry 0.6 m lies outside the column \[0, 0.5\] m"),
    ("monitor outlet patch misspelt", [("system/controlDict", "runTimeModifiable false;", MONITOR % "outletPatch top;")],
     r"outletPatch top is not a patch of the mesh; the patches are .*outlet"),
    ("particles in dimension 2 on a 3D mesh", [
        ("system/blockMeshDict", "frontAndBack { type empty;", "frontAndBack { type wall;"),
        ("0/U", "frontAndBack { type empty; }", "frontAndBack { type slip; }"),
        ("0/p", "frontAndBack { type empty; }", "frontAndBack { type zeroGradient; }")],
     r"LIGGGHTS runs in dimension 2 .* but the gas mesh is not a 2D mesh: particles in 2D need a mesh one cell deep"),
    ("LIGGGHTS box wider than the mesh", [("in.liggghts", "region       box block 0 0.09 0 0.5", "region       box block 0 0.1 0 0.5")],
     r"mesh and LIGGGHTS box do not match"),
    ("gas step not a multiple of the particle step", [("system/controlDict", "deltaT          1e-4;", "deltaT          1.5e-4;")],
     r"whole multiple of the\s+LIGGGHTS timestep"),
    ("log interval not a number of steps", [("system/controlDict", "deltaT          1e-4;", "deltaT          1e-4;\nlogInterval     0;")],
     r"logInterval 0 is not a number of gas steps; valid: an integer >= 1"),
    ("kinematic pressure", [("0/p", "dimensions      [1 -1 -2 0 0 0 0];", "dimensions      [0 2 -2 0 0 0 0];")],
     r"field p must be the pressure in Pa"),
    ("missing LIGGGHTS script", [("constant/couplingProperties", 'liggghtsScript   "in.liggghts";', 'liggghtsScript   "in.nothere";')],
     r"liggghtsScript .*in.nothere.* does not exist"),
    ("inlet patch misspelt", [("constant/transportProperties", "superficialInlets   (inlet);", "superficialInlets   (inlte);")],
     r"superficialInlets .*inlte.* matches no patch; the patches are .*inlet"),
    ("non-uniform mesh", [("system/blockMeshDict", "simpleGrading (1 1 1)", "simpleGrading (1 2 1)")],
     r"the mesh is not a uniform Cartesian grid the coupler supports"),
]


def main():
    solver, template, work = sys.argv[1:4]
    failures = []
    for name, edits, pattern in CASES:
        case = os.path.join(work, re.sub(r"\W+", "_", name))
        foamcase.copy_case(template, case, SUBSTITUTE)
        for path, old, new in edits:
            p = os.path.join(case, path)
            text = open(p).read()
            if old not in text:
                raise SystemExit("test setup: '%s' not found in %s" % (old, p))
            open(p, "w").write(text.replace(old, new))
        foamcase.run(["blockMesh"], case, "log.blockMesh")
        r = subprocess.run([solver], cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True, env=foamcase.openfoam_env())
        out = r.stdout
        ok = r.returncode != 0 and re.search(pattern, out, re.S) is not None
        msg = [l.strip() for l in out.splitlines() if l.strip()]
        why = next((l for l in msg if re.search(pattern, l)), msg[-1] if msg else "")
        print("%-4s %-46s exit %d: %s" % ("ok" if ok else "FAIL", name, r.returncode, why[:150]))
        if not ok:
            failures.append(name)
    return foamcase.finish(failures, "every bad case was refused with its reason")


if __name__ == "__main__":
    sys.exit(main())
