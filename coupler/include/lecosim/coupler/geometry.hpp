// lecosim::coupler - particle geometry and packing constants used by the 2D -> 3D translation.
// In 2D the particles are spheres whose centres move in a plane: their volume (and so their mass)
// is always the SPHERE volume; the disc area is only what the 2D area fraction counts.
#pragma once

namespace lecosim::coupler {

inline constexpr double pi = 3.14159265358979323846;

/// Volume of a sphere of diameter d [m^3].
constexpr double sphereVolume(double d) { return pi / 6.0 * d * d * d; }

/// Area of the disc a sphere of diameter d cuts in its plane of motion [m^2].
constexpr double discArea(double d) { return pi / 4.0 * d * d; }

/// Area fraction of the ideal (hexagonal) packing of equal discs, pi / (2 sqrt 3) = 0.9069.
inline constexpr double hexagonalPackingFraction = 0.9068996821171089;

/// Volume fraction of the ideal (FCC/HCP) packing of equal spheres, pi / (3 sqrt 2) = 0.7405.
inline constexpr double fccPackingFraction = 0.7404804896930611;

/// Prefactor of Hoomans' eq. (17), 2 / sqrt(pi sqrt 3) = 0.8574. It maps the hexagonal disc packing
/// onto the FCC sphere packing: prefactor * hexagonalPackingFraction^(3/2) = fccPackingFraction.
inline constexpr double hoomansPrefactor = 0.8573827581049918;

}  // namespace lecosim::coupler
