"""What every part of the bed benchmark shares: the project's paths, the run script and solver,
the machine and the commit a figure was measured on, the load average, the OpenFOAM environment,
and medians.
"""
import datetime
import os
import platform
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
CASE = ROOT / "cases" / "wachem2001"
RUN = CASE / "run"
BEDS = CASE / "beds"
DPMFOAM_RUN = CASE / "dpmfoam" / "run"
PYTHON = "/usr/bin/python3"   # Debian's, with numpy, scipy and matplotlib (scripts/lib.sh lecosim_python)


class BenchError(Exception):
    """A part of the benchmark that cannot be measured; the message says why and what to do."""


def say(message):
    """Progress, to stdout at once (the benchmark's output is often a file)."""
    print(message, flush=True)


def fail(message):
    sys.exit(f"run_bed_benchmark: {message}")


def build_dir():
    return Path(os.environ.get("LECOSIM_BUILD", ROOT / "build")).resolve()


def solver(build):
    path = build / "bin" / "lecosimFoam"
    if not path.is_file():
        raise BenchError(f"{path} not found: build first (./lecosim build)")
    return path


def load_average():
    """The machine's load average over 1, 5 and 15 minutes: wall figures grow with it."""
    return [round(x, 2) for x in os.getloadavg()]


def now():
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def commit():
    """The commit measured (short hash), with '+changes' when the work tree differs from it."""
    def git(*args):
        return subprocess.run(["git", "-C", str(ROOT)] + list(args), capture_output=True,
                              text=True).stdout.strip()
    head = git("rev-parse", "--short", "HEAD") or "unknown"
    dirty = git("status", "--porcelain", "--untracked-files=no")
    return head + ("+changes" if dirty else "")


def machine():
    """CPU model, cores, memory and kernel of the machine the figures come from."""
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    memory_gb = None
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                memory_gb = round(float(line.split()[1]) / 1024 ** 2, 1)
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "memory_gb": memory_gb,
            "kernel": platform.release(), "python": platform.python_version()}


def foam_environment():
    """The environment of scripts/lib.sh's openfoam_env and mpi_env, for programs started without
    the run script (lecosimFoam under valgrind)."""
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    env.setdefault("FOAM_ETC", env["WM_PROJECT_DIR"] + "/etc")
    env["WM_PROJECT"] = "OpenFOAM"
    paths = env.get("LD_LIBRARY_PATH", "")
    if "/usr/lib/openmpi-system" not in paths.split(":"):
        env["LD_LIBRARY_PATH"] = "/usr/lib/openmpi-system" + (":" + paths if paths else "")
    if os.getuid() == 0:
        env["OMPI_ALLOW_RUN_AS_ROOT"] = env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    env.setdefault("OMPI_MCA_btl", "self,vader,tcp")
    env.setdefault("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    env.setdefault("OMPI_MCA_hwloc_base_binding_policy", "none")
    return env


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def run_logged(command, log, cwd=None, env=None):
    """Runs `command` with its output to the file `log`; its exit code."""
    with open(log, "w") as out:
        return subprocess.run([str(c) for c in command], stdout=out, stderr=subprocess.STDOUT,
                              cwd=cwd, env=env).returncode


def log_tail(log, lines=15):
    try:
        return "\n".join(Path(log).read_text(errors="replace").splitlines()[-lines:])
    except OSError:
        return ""


def why_failed(log, case=None):
    """The error lines of a failed run: OpenFOAM's FATAL message and LIGGGHTS' ERROR from the case's
    logs, the run script's ERROR line, else the end of `log`."""
    found = []
    logs = [Path(log)] + ([Path(case) / "log.lecosimFoam", Path(case) / "log.liggghts"] if case else [])
    for path in logs:
        try:
            lines = path.read_text(errors="replace").splitlines()
        except OSError:
            continue
        for i, line in enumerate(lines):
            if "FOAM FATAL" in line:
                detail = [x.strip() for x in lines[i + 1:i + 6] if x.strip()][:1]
                found.append(f"{line.strip()} {' '.join(detail)}")
            elif line.startswith("ERROR") or "[lecosim] ERROR" in line or line.startswith("run: "):
                found.append(line.strip())
    unique = list(dict.fromkeys(found))   # the run's log repeats the solver's
    return "; ".join(unique[:3]) if unique else log_tail(log)
