// The particle side of a continued coupled run, through lecosim::LiggghtsSession and fix couple/gas:
// the coupler sees the particles in atom-ID order whatever order LIGGGHTS stores them in, and a
// session continued from a restart file takes its first step with the forces of the uninterrupted
// one, to the last bit (the gas force of each atom is saved in the restart file).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "liggghts_session.h"

namespace {

lecosim::MpiOwner &mpi() {
  static lecosim::MpiOwner owner;
  return owner;
}

constexpr int kSide = 4;                   // kSide^3 particles on a lattice
constexpr int kCount = kSide * kSide * kSide;
constexpr double kSpacing = 0.02, kDiameter = 2e-3, kDensity = 1150.0;

// The lattice site of the particle with atom ID id (1-based): the atoms are created in a shuffled
// order of the sites, so that ID order and LIGGGHTS' spatially sorted storage order differ.
std::vector<std::array<double, 3>> sitesById() {
  std::vector<std::array<double, 3>> sites;
  for (int i = 0; i < kSide; ++i)
    for (int j = 0; j < kSide; ++j)
      for (int k = 0; k < kSide; ++k)
        sites.push_back({0.02 + kSpacing * i, 0.02 + kSpacing * j, 0.02 + kSpacing * k});
  std::shuffle(sites.begin(), sites.end(), std::mt19937(5));
  return sites;
}

// Free spheres under gravity and the gas force (no contacts), atoms sorted in memory every step.
// restart = 1: the particles of restartFile instead of new ones.
std::string writeScript(const std::string &path) {
  std::ostringstream create;
  for (const auto &s : sitesById())
    create << "create_atoms 1 single " << s[0] << " " << s[1] << " " << s[2] << " units box\n";
  std::ofstream f(path);
  f << "atom_style granular\natom_modify map array\ndimension 3\nboundary f f f\nnewton off\n"
    << "communicate single vel yes\nunits si\n"
    << "variable restart index 0\nvariable restartFile index none\n"
    << "if \"${restart} == 1\" then \"jump SELF continue\"\n"
    << "region box block 0 0.1 0 0.1 0 0.1 units box\ncreate_box 1 box\n" << create.str()
    << "set group all diameter " << kDiameter << " density " << kDensity << "\n"
    << "jump SELF common\nlabel continue\nread_restart ${restartFile}\nlabel common\n"
    << "pair_style none\nneighbor 0.001 bin\natom_modify sort 1 0.03\ntimestep 1e-5\n"
    << "fix grav all gravity 9.81 vector 0 -1 0\nfix integr all nve/sphere\n"
    << "fix gas all couple/gas\nthermo 0\n"
    << "dump order all custom 1 " << path << ".order_${restart} id\n";
  return path;
}

lecosim::LiggghtsSessionOptions options(const std::string &script, bool restart,
                                        const std::string &restartFile) {
  lecosim::LiggghtsSessionOptions o;
  o.inputScript = script;
  o.logFile = script + (restart ? ".continued.log" : ".log");
  o.variables = {{"restart", restart ? "1" : "0"}, {"restartFile", restart ? restartFile : "none"}};
  return o;
}

// Gas forces of the size of the particles' weight, a different one for every particle
std::vector<double> forces(unsigned seed) {
  const double weight = kDensity * M_PI * std::pow(kDiameter, 3) / 6.0 * 9.81;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-weight, weight);
  std::vector<double> f(3 * kCount);
  for (double &x : f) x = u(gen);
  return f;
}

std::vector<double> velocities(lecosim::LiggghtsSession &s) {
  const auto p = s.particles();
  return std::vector<double>(p.velocity.begin(), p.velocity.end());
}

// The atom IDs of the first snapshot of a dump, in the order LIGGGHTS stores the atoms
std::vector<int> storageOrder(const std::string &dump) {
  std::ifstream in(dump);
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  std::vector<int> ids;
  int id;
  while (static_cast<int>(ids.size()) < kCount && in >> id) ids.push_back(id);
  return ids;
}

// particles() and setGasForce() speak in atom-ID order: the k-th particle is the atom of ID k+1
// (at its lattice site) and gets the k-th force (v = F t / m after t), while LIGGGHTS stores the
// atoms in another order.
TEST(restart, SessionHandsTheCouplerTheParticlesInAtomIdOrder) {
  mpi();
  const std::string script = writeScript("session_id_order.in");
  lecosim::LiggghtsSession session(options(script, false, ""), MPI_COMM_WORLD);
  ASSERT_EQ(session.particleCount(), std::size_t(kCount));
  const std::vector<int> stored = storageOrder(script + ".order_0");
  ASSERT_EQ(stored.size(), std::size_t(kCount));
  EXPECT_FALSE(std::is_sorted(stored.begin(), stored.end()))
      << "LIGGGHTS stores the atoms in ID order: the test proves nothing";

  const auto sites = sitesById();
  const auto p0 = session.particles();
  for (int k = 0; k < kCount; ++k)
    for (int d = 0; d < 3; ++d) ASSERT_DOUBLE_EQ(p0.position[3 * k + d], sites[k][d]) << "particle " << k;

  const std::vector<double> gas = forces(1);
  session.setGasForce(gas.data());
  const long steps = 20;
  session.run(steps);
  const double t = steps * session.timestep();
  const double mass = kDensity * M_PI * std::pow(kDiameter, 3) / 6.0;
  const std::vector<double> v = velocities(session);
  for (int k = 0; k < kCount; ++k)
    for (int d = 0; d < 3; ++d) {
      const double expected = (gas[3 * k + d] / mass - (d == 1 ? 9.81 : 0.0)) * t;
      EXPECT_NEAR(v[3 * k + d], expected, 1e-9 * 9.81 * t) << "particle " << k << " direction " << d;
    }
}

// A session continued from a restart file written between two gas forces takes the next step as
// the uninterrupted one does, bit for bit. Fix couple/gas corrects the force LIGGGHTS holds by
// F_new - F_old; without the old gas force in the restart file the continued session would hold
// g + F_new instead of (g + F_old) + (F_new - F_old), which differs in the last bit.
TEST(restart, ContinuedSessionStepsWithTheUninterruptedForcesBitExactly) {
  mpi();
  const std::string script = writeScript("session_restart.in");
  const std::string restartFile = "session_restart.restart";
  const std::vector<double> before = forces(2), after = forces(3);

  std::vector<double> whole, continued;
  {
    lecosim::LiggghtsSession s(options(script, false, ""), MPI_COMM_WORLD);
    s.setGasForce(before.data());
    s.run(5);
    s.writeRestart(restartFile);
    // from rest, so that the first half-kick (v = dt/2 f/m) keeps every bit of the held force
    s.command("velocity all set 0 0 0");
    s.setGasForce(after.data());
    s.run(1);
    whole = velocities(s);
  }
  {
    lecosim::LiggghtsSession s(options(script, true, restartFile), MPI_COMM_WORLD);
    s.command("velocity all set 0 0 0");
    s.setGasForce(after.data());
    s.run(1);
    continued = velocities(s);
  }
  ASSERT_EQ(whole.size(), continued.size());
  int differing = 0;
  for (std::size_t i = 0; i < whole.size(); ++i) differing += whole[i] != continued[i];
  EXPECT_EQ(differing, 0) << "of " << whole.size() << " velocity components";
}

}  // namespace
