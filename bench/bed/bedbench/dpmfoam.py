"""OpenFOAM's own DPMFoam on the same column, from the same settled bed (cases/wachem2001/dpmfoam/run,
docs/dpmfoam.md): a cost measurement. DPMFoam cannot continue from lecosim's start-up state, so it
starts from the bed at rest; its cost per gas step is taken over the second half of the run (the
first steps start the cloud), with the collision sub-cycles of those steps, which grow as the bed
starts to move (5-8 at rest, 15-18 in the 2D bed once fluidized).
"""
import json
import time

from .common import DPMFOAM_RUN, BenchError, say, load_average, run_logged, why_failed


def measure(out, bed, simulated, dimension=3, announce=say):
    case = out / "dpmfoam" / "case"
    log = out / "dpmfoam" / "log.run"
    case.parent.mkdir(parents=True, exist_ok=True)
    announce(f"[bench] dpmfoam: DPMFoam from the settled bed at rest, {simulated:g} s (cost only)")
    before = load_average()
    t0 = time.monotonic()
    rc = run_logged([DPMFOAM_RUN, "--dimension", str(dimension), "--bed", bed, "--time", f"{simulated:.10g}",
                     "--write-interval", f"{simulated:.10g}", "--out", case], log)
    wall = time.monotonic() - t0
    if rc != 0:
        raise BenchError(f"cases/wachem2001/dpmfoam/run failed (exit {rc}): {why_failed(log)} (see {log})")
    result = json.loads((case / "benchmark.json").read_text())
    result["load_average_before"] = before
    result["load_average_after"] = load_average()
    result["wall_seconds_with_meshing"] = round(wall, 2)
    result["case"] = str(case)
    if "cpu_ms_per_gas_step" not in result:
        raise BenchError(f"{case}/benchmark.json: no cost per gas step (run at least 2 gas steps)")
    announce(f"[bench]   {result['cpu_ms_per_gas_step']:.0f} ms CPU per gas step with "
             f"{result['subcycles_per_gas_step_mean']:.1f} collision sub-cycles; peak {result['peak_memory_mb']} MB")
    return result
