// LiggghtsSession and fix couple/gas: LIGGGHTS driven by another program, with lecosim's styles.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "liggghts_session.h"

namespace {

// MPI for the whole test program (as lecosimFoam does in a serial run).
lecosim::MpiOwner &mpi() {
  static lecosim::MpiOwner owner;
  return owner;
}

// One free sphere (no gravity, no contact partners) in a box, in dimension `dim`.
std::string writeScript(int dim, const std::string &path) {
  std::ofstream s(path);
  s << "atom_style granular\natom_modify map array\ndimension " << dim << "\n"
    << "boundary f f " << (dim == 2 ? "p" : "f") << "\nnewton off\ncommunicate single vel yes\n"
    << "units si\nregion box block 0 0.1 0 0.1 " << (dim == 2 ? "-0.001 0.001" : "0 0.1")
    << " units box\ncreate_box 1 box\n"
    << "create_atoms 1 single 0.05 0.05 " << (dim == 2 ? "0" : "0.05") << " units box\n"
    << "set group all diameter 0.002 density 1150\n"
    << "fix m1 all property/global youngsModulus peratomtype 1e7\n"
    << "fix m2 all property/global poissonsRatio peratomtype 0.3\n"
    << "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.9\n"
    << "fix m4 all property/global coefficientFriction peratomtypepair 1 0.3\n"
    << "pair_style gran model hertz tangential history\npair_coeff * *\n"
    << "timestep 1e-5\nneighbor 0.001 bin\n"
    << (dim == 2 ? "fix e2d all enforce2d\n" : "") << "fix integr all nve/sphere\n"
    << "fix gas all couple/gas\nthermo 0\n";
  return path;
}

lecosim::LiggghtsSessionOptions options(const std::string &script) {
  lecosim::LiggghtsSessionOptions o;
  o.inputScript = script;
  o.logFile = script + ".log";
  return o;
}

class CoupleGas : public ::testing::TestWithParam<int> {};

// The gas force is the force on a sphere; the particle must gain v = F t / m_sphere whatever
// mass LIGGGHTS gave the atom (in dimension 2, `set density` gives the disk mass per unit depth).
TEST_P(CoupleGas, ParticleAcceleratesAsASphereUnderTheGasForce) {
  mpi();
  const int dim = GetParam();
  const std::string script = writeScript(dim, "couple_gas_" + std::to_string(dim) + "d.in");
  lecosim::LiggghtsSession session(options(script), MPI_COMM_WORLD);
  ASSERT_EQ(session.dimension(), dim);
  ASSERT_EQ(session.particleCount(), 1u);

  const double d = 0.002, rho = 1150.0;
  const double sphereMass = rho * M_PI * d * d * d / 6.0;
  const double F[3] = {3.0e-6, -2.0e-6, dim == 3 ? 1.0e-6 : 0.0};
  session.setGasForce(F);

  const long steps = 200;
  session.run(steps);
  const double t = steps * session.timestep();
  const auto p = session.particles();
  for (int k = 0; k < dim; ++k)
    EXPECT_NEAR(p.velocity[k], F[k] * t / sphereMass, 1e-9 * std::abs(F[0] * t / sphereMass))
        << "direction " << k;
  // Position after constant acceleration from rest (velocity Verlet is exact for it).
  EXPECT_NEAR(p.position[0], 0.05 + 0.5 * F[0] / sphereMass * t * t, 1e-12);

  const auto energy = session.kineticEnergies();
  double v2 = 0;
  for (int k = 0; k < 3; ++k) v2 += p.velocity[k] * p.velocity[k];
  EXPECT_NEAR(energy[0], 0.5 * sphereMass * v2, 1e-12 * energy[0]);
  EXPECT_EQ(energy[1], 0.0);  // no torque, no spin
}

INSTANTIATE_TEST_SUITE_P(Dimensions, CoupleGas, ::testing::Values(2, 3),
                         [](const auto &info) { return std::to_string(info.param) + "D"; });

TEST(LiggghtsSession, ScriptWithoutCouplingFixIsRefusedWithTheLineToAdd) {
  mpi();
  const std::string path = "no_couple.in";
  {
    std::ofstream s(path);
    s << "atom_style granular\ndimension 3\nunits si\nregion box block 0 1 0 1 0 1 units box\n"
         "create_box 1 box\n";
  }
  try {
    lecosim::LiggghtsSession session(options(path), MPI_COMM_WORLD);
    FAIL() << "expected an error";
  } catch (const std::runtime_error &e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no_couple.in"), std::string::npos) << what;
    EXPECT_NE(what.find("fix gas all couple/gas"), std::string::npos) << what;
  }
}

}  // namespace
