#pragma once
// Small particle systems for the collision tests.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "lecosim/collision/engine.hpp"

namespace lecosim::collision::test {

struct System {
  std::vector<double> x, v, w, r, m;
  std::size_t n() const { return r.size(); }
  void add(const Vec3& xi, const Vec3& vi, double radius, double density = 1150.0, const Vec3& wi = Vec3::Zero()) {
    for (int k = 0; k < 3; ++k) {
      x.push_back(xi[k]);
      v.push_back(vi[k]);
      w.push_back(wi[k]);
    }
    r.push_back(radius);
    m.push_back(sphere_mass(density, radius));
  }
  ParticleArrays arrays() { return ParticleArrays{n(), x.data(), v.data(), w.data(), r.data(), m.data()}; }
  Vec3 xi(std::size_t i) const { return Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]); }
  Vec3 vi(std::size_t i) const { return Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); }
  Vec3 wi(std::size_t i) const { return Vec3(w[3 * i], w[3 * i + 1], w[3 * i + 2]); }
  double inertia(std::size_t i) const { return 0.4 * m[i] * r[i] * r[i]; }
  double ke_trans(int dim = 3) const {
    double e = 0;
    for (std::size_t i = 0; i < n(); ++i) e += 0.5 * m[i] * vi(i).head(dim).squaredNorm();
    return e;
  }
  double ke_rot(int dim = 3) const {
    double e = 0;
    for (std::size_t i = 0; i < n(); ++i) {
      const Vec3 wi3 = wi(i);
      e += 0.5 * inertia(i) * (dim == 2 ? wi3.z() * wi3.z() : wi3.squaredNorm());
    }
    return e;
  }
  Vec3 momentum() const {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < n(); ++i) p += m[i] * vi(i);
    return p;
  }
  Vec3 angular_momentum() const {
    Vec3 l = Vec3::Zero();
    for (std::size_t i = 0; i < n(); ++i) l += m[i] * xi(i).cross(vi(i)) + inertia(i) * wi(i);
    return l;
  }
  /// Smallest gap |x_i - x_j| - r_i - r_j over all pairs (minimum image along periodic axes).
  double min_gap(const Domain& d) const {
    double g = 1e300;
    for (std::size_t i = 0; i < n(); ++i)
      for (std::size_t j = i + 1; j < n(); ++j) {
        Vec3 dx = xi(j) - xi(i);
        for (int k = 0; k < 3; ++k) {
          if (!d.periodic[k]) continue;
          const double L = d.hi[k] - d.lo[k];
          dx[k] -= L * std::round(dx[k] / L);
        }
        if (d.dimension == 2) dx.z() = 0;
        g = std::min(g, dx.norm() - r[i] - r[j]);
      }
    return g;
  }
};

/// Random non-overlapping particles on a jittered lattice filling [lo, hi] at spacing `a`.
inline System lattice_gas(const Domain& d, double radius, double spacing, double vrms, unsigned seed,
                          double wrms = 0.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  System s;
  const double jitter = 0.5 * (spacing - 2 * radius) * 0.999;
  const int nz = d.dimension == 2 ? 1 : static_cast<int>((d.hi.z() - d.lo.z()) / spacing);
  const int ny = static_cast<int>((d.hi.y() - d.lo.y()) / spacing);
  const int nx = static_cast<int>((d.hi.x() - d.lo.x()) / spacing);
  for (int c = 0; c < nz; ++c)
    for (int b = 0; b < ny; ++b)
      for (int a = 0; a < nx; ++a) {
        Vec3 x = d.lo + spacing * Vec3(a + 0.5, b + 0.5, c + 0.5);
        Vec3 v(g(rng), g(rng), g(rng));
        Vec3 w(g(rng), g(rng), g(rng));
        x += jitter * Vec3(u(rng), u(rng), u(rng));
        if (d.dimension == 2) {
          x.z() = 0.0;
          v.z() = 0.0;
          w.x() = w.y() = 0.0;
        }
        s.add(x, vrms * v, radius, 1150.0, wrms * w);
      }
  return s;
}

inline Domain box(int dim, double Lx, double Ly, double Lz, bool walls) {
  Domain d;
  d.dimension = dim;
  d.lo = Vec3::Zero();
  d.hi = Vec3(Lx, Ly, Lz);
  for (int f = 0; f < 2 * dim; ++f) d.face_wall[f] = walls;
  if (dim == 2) d.hi.z() = 1.0;
  return d;
}

inline Domain periodic_box(int dim, double Lx, double Ly, double Lz) {
  Domain d = box(dim, Lx, Ly, Lz, false);
  for (int k = 0; k < dim; ++k) d.periodic[k] = true;
  return d;
}

/// Particles with their kicks, history and ids, stepped the way fix hardsphere/louge steps them:
/// each step's kick (dt times the net acceleration) added to the awake ones' velocities before the
/// engine runs, every particle's kick given to the engine (sleeping and the force-asking rest rule).
struct KickedHost {
  KickedHost(double dt, double radius) : dt(dt), radius(radius) {}
  double dt, radius;
  System s;
  std::vector<double> kick, history;
  std::vector<std::int64_t> id;
  void add(const Vec3& x, const Vec3& v = Vec3::Zero()) {
    s.add(x, v, radius);
    kick.insert(kick.end(), {0.0, 0.0, 0.0});
    history.insert(history.end(), kHistoryValues, std::nan(""));
    id.push_back(static_cast<std::int64_t>(id.size() + 1));
  }
  bool asleep(std::size_t i) const { return history[kHistoryValues * i + kHistoryAsleep] == 1.0; }
  /// Step k with the net acceleration a[i] (m/s^2) on particle i.
  const StepStats& step(Engine& eng, const std::vector<Vec3>& a, int k) {
    for (std::size_t i = 0; i < s.n(); ++i) {
      for (int q = 0; q < 3; ++q) kick[3 * i + q] = a[i][q] * dt;
      if (!asleep(i))
        for (int q = 0; q < 3; ++q) s.v[3 * i + q] += kick[3 * i + q];
    }
    ParticleArrays p = s.arrays();
    p.kick = kick.data();
    p.history = history.data();
    p.id = id.data();
    return eng.step(dt, p, k * dt);
  }
  /// Step k with the same net acceleration on every particle.
  const StepStats& step(Engine& eng, const Vec3& a, int k) { return step(eng, std::vector<Vec3>(s.n(), a), k); }
};

}  // namespace lecosim::collision::test
