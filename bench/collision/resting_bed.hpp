#pragma once
// A packed bed read from a LIGGGHTS data file (atom_style granular), for the resting-bed figures of
// bench_resting_bed and bench_collision (docs/collision.md, sections 5 and 7): 2D or 3D (3D when
// the box is deeper than two diameters along z), gravity along -y, walls on every face.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lecosim/collision/engine.hpp"

namespace lecosim::collision::bench {

struct RestingBed {
  int dimension = 2;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Ones();
  std::vector<double> x, v, w, r, m, kick, history;
  std::vector<std::int64_t> id;
  std::size_t n() const { return r.size(); }

  /// The engine's arrays; with `sleeping` the step's kick and the history go with them (the
  /// engine keeps particles at rest asleep across steps), else none (every particle kicked).
  ParticleArrays arrays(bool sleeping) {
    ParticleArrays p{n(), x.data(), v.data(), w.data(), r.data(), m.data()};
    p.id = id.data();
    p.history = history.data();
    if (sleeping) p.kick = kick.data();
    return p;
  }
  /// The kick of gravity, dv = -g dt along y, as a host applies it: to every particle, or (sleeping)
  /// to the awake ones only, the history saying which.
  void apply_gravity(double g, double dt, bool sleeping) {
    for (std::size_t i = 0; i < n(); ++i) {
      kick[3 * i] = 0.0;
      kick[3 * i + 1] = -g * dt;
      kick[3 * i + 2] = 0.0;
      if (!sleeping || history[kHistoryValues * i + kHistoryAsleep] != 1.0) v[3 * i + 1] += kick[3 * i + 1];
    }
  }
  EngineConfig config() const {
    EngineConfig c;
    c.domain.dimension = dimension;
    c.domain.lo = lo;
    c.domain.hi = hi;
    for (int f = 0; f < 2 * dimension; ++f) c.domain.face_wall[f] = true;
    c.particle = Material{0.9, 0.3, 0.33};
    c.wall = Material{0.9, 0.3, 0.33};
    return c;
  }
};

/// Reads atom_style granular data (Atoms: id type diameter density x y z ...; Velocities: id vx vy
/// vz wx wy wz). Masses are sphere masses from diameter and density (2D data with a disk density,
/// rho > 1e5, get 1150 kg/m^3).
inline RestingBed read_resting_bed(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open data file '" + path + "' (make one with cases/wachem2001/settle)");
  RestingBed bed;
  std::string line, section;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    if (line.find("xlo xhi") != std::string::npos) s >> bed.lo.x() >> bed.hi.x();
    else if (line.find("ylo yhi") != std::string::npos) s >> bed.lo.y() >> bed.hi.y();
    else if (line.find("zlo zhi") != std::string::npos) s >> bed.lo.z() >> bed.hi.z();
    else if (line.rfind("Atoms", 0) == 0) section = "Atoms";
    else if (line.rfind("Velocities", 0) == 0) section = "Velocities";
    else if (!line.empty() && std::isalpha(static_cast<unsigned char>(line[0]))) section.clear();
    else if (section == "Atoms") {
      long id, type;
      double dia, rho, x, y, z;
      if (!(s >> id >> type >> dia >> rho >> x >> y >> z)) continue;
      bed.id.push_back(id);
      bed.x.insert(bed.x.end(), {x, y, z});
      bed.v.insert(bed.v.end(), {0.0, 0.0, 0.0});
      bed.w.insert(bed.w.end(), {0.0, 0.0, 0.0});
      bed.r.push_back(0.5 * dia);
      bed.m.push_back(sphere_mass(rho > 1e5 ? 1150.0 : rho, 0.5 * dia));
    } else if (section == "Velocities") {
      long id;
      double vx, vy, vz, wx, wy, wz;
      if (!(s >> id >> vx >> vy >> vz >> wx >> wy >> wz)) continue;
      const auto it = std::find(bed.id.begin(), bed.id.end(), id);
      if (it == bed.id.end()) continue;
      const std::size_t i = static_cast<std::size_t>(it - bed.id.begin());
      bed.v[3 * i] = vx;
      bed.v[3 * i + 1] = vy;
      bed.v[3 * i + 2] = vz;
      bed.w[3 * i] = wx;
      bed.w[3 * i + 1] = wy;
      bed.w[3 * i + 2] = wz;
    }
  }
  if (bed.n() == 0) throw std::runtime_error("no atoms read from '" + path + "'");
  const double dmax = 2.0 * *std::max_element(bed.r.begin(), bed.r.end());
  bed.dimension = bed.hi.z() - bed.lo.z() > 2.0 * dmax ? 3 : 2;
  if (bed.dimension == 2) {
    for (std::size_t i = 0; i < bed.n(); ++i) bed.x[3 * i + 2] = 0.0;
  }
  bed.kick.assign(3 * bed.n(), 0.0);
  bed.history.assign(kHistoryValues * bed.n(), std::nan(""));
  return bed;
}

}  // namespace lecosim::collision::bench
