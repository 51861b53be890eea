// LiggghtsSession on several MPI ranks with its subdomains as slabs along y cut where the gas cuts
// (LiggghtsSessionOptions::slabCutsY): run under mpirun -np N (N = 2, 3). Checks, on every rank:
//   * the subdomain is the slab [cut_{r-1}, cut_r) of the rank (cuts not at LIGGGHTS' uniform
//     split), and every particle the rank holds lies in it (after the set-up's migration);
//   * particles thrown across the cuts (random velocities up to 6 m/s, Hertz contacts, periodic box,
//     2000 steps) migrate with LIGGGHTS: none lost, and each rank's particles lie in its
//     slab up to half LIGGGHTS' skin (they move past it until LIGGGHTS rebuilds its neighbour
//     lists), and each rank's count changed (particles crossed the cuts);
//   * a script that sets another processor grid is refused, naming it.
// Exit code 0 when every check passes on every rank.
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "liggghts_session.h"

namespace {

constexpr double width = 0.05, height = 0.5, diameter = 2e-3, skin = 1e-3;

std::string writeBed(int rank, int particles, const std::string& path) {
  // Rank 0 alone writes the data file and the script, then every rank waits for them: a rank that
  // truncated the script while LIGGGHTS read it on rank 0 gave it an empty one under load (a
  // processor grid of 0 x 0 x 0).
  if (rank == 0) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> v(-1.5, 1.5);
    std::ofstream f(path + ".data");
    f << "slabs\n\n" << particles << " atoms\n1 atom types\n\n0 " << width << " xlo xhi\n0 " << height
      << " ylo yhi\n-0.001 0.001 zlo zhi\n\nAtoms\n\n";
    // on a coarse lattice, so that no two overlap
    int n = 0;
    for (int j = 0; n < particles; ++j)
      for (int i = 0; i < 10 && n < particles; ++i, ++n)
        f << n + 1 << " 1 " << diameter << " 1150 " << 0.0025 + 0.005 * i << " " << 0.003 + 0.0045 * j
          << " 0\n";
    f << "\nVelocities\n\n";
    for (int k = 1; k <= particles; ++k) f << k << " " << v(rng) << " " << 4 * v(rng) << " 0 0 0 0\n";
    std::ofstream s(path);
    s << "atom_style granular\natom_modify map array\ndimension 2\nboundary p p p\nnewton off\n"
      << "communicate single vel yes\nunits si\nread_data " << path << ".data\n"
      << "fix m1 all property/global youngsModulus peratomtype 1e7\n"
      << "fix m2 all property/global poissonsRatio peratomtype 0.3\n"
      << "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.9\n"
      << "fix m4 all property/global coefficientFriction peratomtypepair 1 0.3\n"
      << "pair_style gran model hertz tangential history\npair_coeff * *\n"
      << "timestep 1e-5\nneighbor " << skin << " bin\nneigh_modify delay 0\n"
      << "fix e2d all enforce2d\nfix integr all nve/sphere\n"
      << "fix gas all couple/gas\nthermo 0\n";
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return path;
}

int failures = 0;
void check(bool ok, int rank, const std::string& what) {
  if (!ok) {
    ++failures;
    std::printf("rank %d: FAILED: %s\n", rank, what.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  lecosim::MpiOwner mpi;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const std::string dir = argc > 1 ? argv[1] : ".";
  const int particles = 400;

  // cuts off LIGGGHTS' uniform split: the lowest slab a third thinner
  std::vector<double> cuts;
  for (int r = 1; r < ranks; ++r) cuts.push_back(height * (r - 0.33) / ranks);
  lecosim::LiggghtsSessionOptions options;
  options.inputScript = writeBed(rank, particles, dir + "/in.slabs");
  options.logFile = dir + "/log.slabs";
  options.slabCutsY = cuts;
  {
    lecosim::LiggghtsSession session(options, MPI_COMM_WORLD);
    const double lo = rank == 0 ? 0.0 : cuts[rank - 1], hi = rank + 1 < ranks ? cuts[rank] : height;
    check(session.subdomainLower()[1] == lo && session.subdomainUpper()[1] == hi, rank,
          "subdomain y in [" + std::to_string(session.subdomainLower()[1]) + ", " +
              std::to_string(session.subdomainUpper()[1]) + ") instead of the slab [" +
              std::to_string(lo) + ", " + std::to_string(hi) + ")");
    const auto inSlab = [&](double slack) {
      const lecosim::coupler::ParticlesView p = session.particles();
      std::size_t outside = 0;
      for (std::size_t i = 0; i < p.count(); ++i)
        outside += p.position[3 * i + 1] < lo - slack || p.position[3 * i + 1] >= hi + slack;
      return outside;
    };
    check(inSlab(0.0) == 0, rank, std::to_string(inSlab(0.0)) + " particles outside the slab after the set-up");
    long local = static_cast<long>(session.particleCount()), total = 0;
    MPI_Allreduce(&local, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    check(total == particles, rank, "particles after the set-up: " + std::to_string(total));
    const long before = local;
    session.run(2000);
    local = static_cast<long>(session.particleCount());
    MPI_Allreduce(&local, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    check(total == particles, rank, "particles after 2000 steps: " + std::to_string(total));
    check(local != before, rank, "no particle crossed a cut (" + std::to_string(local) + " before and after)");
    check(inSlab(0.5 * skin) == 0, rank,
          std::to_string(inSlab(0.5 * skin)) + " particles more than half the skin outside the slab");
    std::printf("rank %d: slab [%.4f, %.4f) m, %ld particles at the start, %ld after 2000 steps\n", rank, lo,
                hi, before, local);
    std::fflush(stdout);
  }

  // another processor grid in the script is refused, naming it
  {
    const std::string path = dir + "/in.slabs_grid";
    if (rank == 0) {
      std::ifstream in(options.inputScript);
      std::ofstream out(path);
      out << "processors " << ranks << " 1 1\n" << in.rdbuf();
    }
    MPI_Barrier(MPI_COMM_WORLD);
    lecosim::LiggghtsSessionOptions bad = options;
    bad.inputScript = path;
    bad.logFile = dir + "/log.slabs_grid";
    std::string message;
    try {
      lecosim::LiggghtsSession session(bad, MPI_COMM_WORLD);
    } catch (const std::exception& e) {
      message = e.what();
    }
    check(message.find("processor grid is " + std::to_string(ranks) + " x 1 x 1") != std::string::npos &&
              message.find("needs 1 x " + std::to_string(ranks) + " x 1") != std::string::npos,
          rank, "another processor grid: '" + message + "'");
  }
  int all = 0;
  MPI_Allreduce(&failures, &all, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (rank == 0) std::printf(all ? "FAILED\n" : "slab decomposition checks passed on %d ranks\n", ranks);
  return all ? 1 : 0;
}
