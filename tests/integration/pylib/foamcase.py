"""Small readers for the OpenFOAM ASCII files the integration tests check (no OpenFOAM python needed)."""
import os
import re
import shutil
import subprocess

import numpy as np


def copy_case(template, case, substitutions=None):
    """A fresh copy of a case template with every @KEY@ placeholder replaced: {"@U@": "0.9", ...}."""
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(template, case)
    for root, _, files in os.walk(case):
        for f in files:
            path = os.path.join(root, f)
            text = open(path).read()
            for key, value in (substitutions or {}).items():
                text = text.replace(key, value)
            open(path, "w").write(text)


def read_dict_scalar(path, key):
    """Value of a top-level `key value;` entry of an OpenFOAM dictionary."""
    text = open(path).read()
    m = re.search(r"^\s*%s\s+([-+0-9.eE]+)\s*;" % re.escape(key), text, re.M)
    if not m:
        raise KeyError("no scalar entry '%s' in %s" % (key, path))
    return float(m.group(1))


def read_internal_field(path):
    """internalField of a volScalarField or volVectorField as an array (n,) or (n, 3)."""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(scalar|vector)>\s*(\d+)\s*\(", text)
    if not m:
        m = re.search(r"internalField\s+uniform\s+([^;]+);", text)
        if not m:
            raise ValueError("cannot parse internalField of %s" % path)
        raise ValueError("%s has a uniform internalField (%s); expected a solved field" % (path, m.group(1)))
    kind, n = m.group(1), int(m.group(2))
    body = text[m.end():]
    if kind == "scalar":
        vals = np.array(body.split(None, n)[:n], dtype=float)
        return vals
    nums = re.findall(r"\(([^()]*)\)", body[: body.index("\n)")])[:n]
    return np.array([[float(x) for x in t.split()] for t in nums])


def read_patch_field(path, patch):
    """`value` of one patch in the boundaryField of a field file, as an array."""
    text = open(path).read()
    m = re.search(r"\n\s*%s\s*\{[^}]*?value\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)" % re.escape(patch), text)
    if m:
        return np.array(m.group(2).split(), dtype=float)
    m = re.search(r"\n\s*%s\s*\{[^}]*?value\s+uniform\s+([-+0-9.eE]+)" % re.escape(patch), text)
    if m:
        return np.array([float(m.group(1))])
    raise ValueError("no scalar value for patch '%s' in %s" % (patch, path))


def time_dirs(case, include_zero=False):
    """[(time, folder name)] of the case's time folders, sorted by time (0 left out unless asked)."""
    times = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, d)) and (include_zero or t > 0):
            times.append((t, d))
    return sorted(times)


def latest_time(case):
    times = time_dirs(case, include_zero=True)
    if not times:
        raise RuntimeError("no time directories in %s" % case)
    return times[-1][1]


def openfoam_env():
    """Run-time environment of the Debian OpenFOAM (as scripts/lib.sh openfoam_env sets it)."""
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    env.setdefault("FOAM_ETC", env["WM_PROJECT_DIR"] + "/etc")
    env.setdefault("WM_PROJECT", "OpenFOAM")
    return env


def run(cmd, cwd, log):
    """Runs cmd in cwd with the OpenFOAM environment, output to log; raises with the log's tail on failure."""
    with open(os.path.join(cwd, log), "w") as f:
        rc = subprocess.call(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, env=openfoam_env())
    if rc != 0:
        tail = open(os.path.join(cwd, log)).read()[-3000:]
        raise RuntimeError("%s failed with exit code %d; end of %s:\n%s" % (" ".join(cmd), rc, log, tail))


def run_captured(args, cwd=None, expect_ok=True, log=None, env=None):
    """Runs args (env: default this process's), its output captured and written to cwd/log when
    given; exits naming the command and showing the output's tail when it fails and expect_ok."""
    p = subprocess.run(args, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                       env=env)
    if log:
        with open(os.path.join(cwd, log), "w") as f:
            f.write(p.stdout)
    if expect_ok and p.returncode != 0:
        print(p.stdout[-3000:])
        raise SystemExit("FAILED: %s exited with %d" % (" ".join(args), p.returncode))
    return p


def finish(failures, success):
    """Exit code of a check script: prints the failures, or the success message when there are none."""
    if failures:
        print("FAILED: " + "; ".join(failures))
        return 1
    print(success)
    return 0


def mpi_environment():
    """As scripts/lib.sh mpi_env: mpirun as root (CI), local transports only."""
    if os.geteuid() == 0:
        os.environ["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
        os.environ["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    os.environ.setdefault("OMPI_MCA_btl", "self,vader,tcp")
    os.environ.setdefault("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
    os.environ.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    os.environ.setdefault("OMPI_MCA_hwloc_base_binding_policy", "none")
