// The check of an EngineConfig (engine.hpp: validate_config): every parameter of the engine is
// validated here and only here; the LIGGGHTS fix calls it with its keywords' values.
#include <cmath>
#include <string>

#include "box_geometry.hpp"
#include "lecosim/collision/engine.hpp"
#include "lecosim/collision/error.hpp"

namespace lecosim::collision {

void validate_config(const EngineConfig& c) {
  using coupler::Bound;
  using coupler::failInput;
  using coupler::formatValue;
  using coupler::requireRange;
  constexpr double inf = coupler::infinity;
  const Domain& d = c.domain;
  if (d.dimension != 2 && d.dimension != 3) failInput("domain.dimension", std::to_string(d.dimension), "must be 2 or 3");
  for (int k = 0; k < d.dimension; ++k) {
    const std::string axis(1, "xyz"[k]);
    if (!std::isfinite(d.lo[k]) || !std::isfinite(d.hi[k]) || !(d.hi[k] > d.lo[k])) {
      failInput("domain.hi." + axis, formatValue(d.hi[k]),
                "must be finite and > domain.lo." + axis + " = " + formatValue(d.lo[k]));
    }
    for (int s = 0; s < 2; ++s) {
      if (d.periodic[k] && d.face_wall[2 * k + s]) {
        failInput(std::string("domain.face_wall[") + detail::kFaceNames[2 * k + s] + "]", "true",
                  "must be false on the periodic direction " + axis);
      }
    }
  }
  validate(c.particle, "particle.");
  validate(c.wall, "wall.");
  int nwalls = 0;
  for (int f = 0; f < 2 * d.dimension; ++f) nwalls += d.face_wall[f] ? 1 : 0;
  if (nwalls + c.planes.size() > 64) {
    failInput("planes.size()", std::to_string(c.planes.size()),
              "must be <= 64 - the number of box faces with walls (" + std::to_string(nwalls) + ")");
  }
  for (std::size_t p = 0; p < c.planes.size(); ++p) {
    const std::string pre = "planes[" + std::to_string(p) + "].";
    validate(c.planes[p].material, pre.c_str());
    const Vec3& nn = c.planes[p].normal;
    if (!nn.allFinite() || !(nn.head(d.dimension).norm() > 0.0)) {
      failInput(pre + "normal", coupler::formatVector(nn.data()), "must be a finite non-zero vector (in the motion plane in 2D)");
    }
    if (d.dimension == 2 && nn.z() != 0.0) failInput(pre + "normal.z", formatValue(nn.z()), "must be 0 in dimension 2");
    for (int k = 0; k < d.dimension; ++k) {
      if (d.periodic[k] && nn[k] != 0.0) {
        failInput(pre + "normal." + std::string(1, "xyz"[k]), formatValue(nn[k]), "must be 0 along a periodic direction");
      }
    }
    if (!c.planes[p].point.allFinite()) failInput(pre + "point", coupler::formatVector(c.planes[p].point.data()), "must be finite");
  }
  requireRange("skin", c.skin, 0.0, 2.0, "fraction of the largest diameter", Bound::open);
  requireRange("tc", c.tc, 0.0, inf, "s; 0 disables the TC model", Bound::closed, Bound::open);
  requireRange("tc_velocity", c.tc_velocity, 0.0, inf, "m/s; inf: the plain TC model", Bound::open);
  requireRange("rest_velocity", c.rest_velocity, 0.0, inf, "m/s; 0 disables the resting-contact rule", Bound::closed, Bound::open);
  requireRange("wake_acceleration", c.wake_acceleration, 0.0, inf, "m/s^2; inf: never woken by the force", Bound::open);
  if (c.max_collisions_per_particle < 1) {
    failInput("max_collisions_per_particle", std::to_string(c.max_collisions_per_particle), "must be >= 1");
  }
  if (c.max_events_per_particle < 1) {
    failInput("max_events_per_particle", std::to_string(c.max_events_per_particle), "must be >= 1");
  }
  requireRange("overlap_tolerance", c.overlap_tolerance, 0.0, 0.5, "-");
  requireRange("sort_interval", c.sort_interval, 0.0, inf, "list updates per particle; 0 disables the spatial sort",
               Bound::closed, Bound::open);
}

}  // namespace lecosim::collision
