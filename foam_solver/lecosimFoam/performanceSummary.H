// Where the time of the run went (issue 5): per gas step, wall and CPU, for the gas solution,
// the exchange (coupler and its translation) and the particles (LIGGGHTS), the rest of the
// loop (function objects, output), the wall time per simulated second and the peak memory. To the log
// and to postProcessing/lecosim/performance.json (read by bench/bed/run_bed_benchmark).
{
    const scalar simulated = runTime.value() - startTime;
    const scalar steps = max(gasSteps, label(1));
    const lecosim::coupler::PhaseClock& loopClock = clocks.loop;
    const lecosim::coupler::PhaseClock& gasClock = clocks.gas;
    const lecosim::coupler::PhaseClock& exchangeClock = clocks.exchange;
    const lecosim::coupler::PhaseClock& particleClock = clocks.particles;
    const double otherWall =
        loopClock.wall() - gasClock.wall() - exchangeClock.wall() - particleClock.wall();
    const double otherCpu =
        loopClock.cpu() - gasClock.cpu() - exchangeClock.cpu() - particleClock.cpu();
    const double peakMemory = lecosim::coupler::peakResidentMemoryMB();
    // every rank's (one number per rank to the master)
    List<scalar> rankMemory(Pstream::nProcs(), scalar(0));
    rankMemory[Pstream::myProcNo()] = peakMemory;
    Pstream::gatherList(rankMemory);
    // every rank's CPU ms per gas step of each phase (with particles on every rank the ranks'
    // particle phases differ; a rank's MPI waits are CPU too, as Open MPI polls)
    const double rankPhaseCpu[4] =
        {gasClock.cpu(), exchangeClock.cpu(), particleClock.cpu(), otherCpu};
    List<List<scalar>> rankCpuMs(4, List<scalar>(Pstream::nProcs(), scalar(0)));
    for (int phase = 0; phase < 4; phase++)
    {
        rankCpuMs[phase][Pstream::myProcNo()] = 1e3*rankPhaseCpu[phase]/steps;
        Pstream::gatherList(rankCpuMs[phase]);
    }
    const char* phaseKeys[4] =
        {"gas_cpu_ms_per_rank", "exchange_cpu_ms_per_rank", "particles_cpu_ms_per_rank", "other_cpu_ms_per_rank"};
    const double perSimulatedSecond = simulated > 0 ? loopClock.wall()/simulated : 0;

    auto format = [](const char* pattern, double a, double b = 0)
    {
        char text[128];
        std::snprintf(text, sizeof(text), pattern, a, b);
        return std::string(text);
    };
    auto row = [&](const char* name, double wall, double cpu)
    {
        Info<< "    " << name
            << format("%8.3f ms wall %8.3f ms cpu", 1e3*wall/steps, 1e3*cpu/steps).c_str() << nl;
    };
    Info<< nl << "Performance: " << gasSteps << " gas steps, "
        << format("%.4g s simulated from t = %.4g s", simulated, startTime).c_str()
        << format(", time loop %.2f s wall, %.2f s cpu", loopClock.wall(), loopClock.cpu()).c_str()
        << nl << "  per gas step:" << nl;
    row("gas      ", gasClock.wall(), gasClock.cpu());
    row("exchange ", exchangeClock.wall(), exchangeClock.cpu());
    row("particles", particleClock.wall(), particleClock.cpu());
    row("other    ", otherWall, otherCpu);
    row("total    ", loopClock.wall(), loopClock.cpu());
    Info<< "  wall time per simulated second: "
        << format("%.2f s (cpu %.2f s)", perSimulatedSecond,
                  simulated > 0 ? loopClock.cpu()/simulated : 0).c_str() << nl
        << "  peak memory (resident): " << format("%.1f MB", peakMemory).c_str() << nl;
    if (Pstream::parRun())
    {
        Info<< "  peak memory (resident) per rank:";
        for (const scalar m : rankMemory) Info<< format(" %.1f", m).c_str();
        Info<< " MB" << nl;
        const char* phaseNames[4] = {"gas", "exchange", "particles", "other"};
        Info<< "  cpu ms per gas step per rank:";
        for (int phase = 0; phase < 4; phase++)
        {
            Info<< " " << phaseNames[phase];
            for (const scalar ms : rankCpuMs[phase]) Info<< format(" %.3f", ms).c_str();
            Info<< (phase < 3 ? ";" : "");
        }
        Info<< nl;
    }
    Info<< endl;

    // The master's figures, to the case (not processor0) in a parallel run; the other
    // ranks write to /dev/null
    const fileName dir = runTime.globalPath()/"postProcessing"/"lecosim";
    if (Pstream::master()) mkDir(dir);
    OFstream json(Pstream::master() ? dir/"performance.json" : fileName("/dev/null"));
    json.precision(8);
    auto entry = [&](const char* key, double value, bool last = false)
    {
        json << "  \"" << key << "\": " << value << (last ? "\n" : ",\n");
    };
    json << "{\n";
    entry("start_time", startTime);
    entry("simulated_time", simulated);
    entry("gas_steps", gasSteps);
    entry("wall_seconds", loopClock.wall());
    entry("cpu_seconds", loopClock.cpu());
    entry("wall_per_simulated_second", perSimulatedSecond);
    entry("gas_ms", 1e3*gasClock.wall()/steps);
    entry("exchange_ms", 1e3*exchangeClock.wall()/steps);
    entry("particles_ms", 1e3*particleClock.wall()/steps);
    entry("other_ms", 1e3*otherWall/steps);
    entry("gas_cpu_ms", 1e3*gasClock.cpu()/steps);
    entry("exchange_cpu_ms", 1e3*exchangeClock.cpu()/steps);
    entry("particles_cpu_ms", 1e3*particleClock.cpu()/steps);
    entry("other_cpu_ms", 1e3*otherCpu/steps);
    for (int phase = 0; phase < 4; phase++)
    {
        json << "  \"" << phaseKeys[phase] << "\": [";
        forAll(rankCpuMs[phase], i) json << (i ? ", " : "") << rankCpuMs[phase][i];
        json << "],\n";
    }
    json << "  \"peak_memory_mb_per_rank\": [";
    forAll(rankMemory, i) json << (i ? ", " : "") << rankMemory[i];
    json << "],\n";
    entry("peak_memory_mb", peakMemory, true);
    json << "}\n";
}
