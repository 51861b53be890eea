// lecosim-bed-count: how many 2D particles a porosity strategy puts in the paper's bed
// (Table 1: 0.0898 m wide, 0.09 m high at minimum fluidization, eps_s,mf = 0.525, d_p = 1.545 mm).
// Used by cases/wachem2001/run; the arithmetic is the coupler's (docs/coupler.md).
//
// usage: lecosim-bed-count --strategy A|B|C|XuYu|3D [--width W] [--height H] [--depth Z]
//                          [--diameter D] [--solids-fraction S] [--nu NU]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "lecosim/coupler/porosity.hpp"

int main(int argc, char **argv) {
  using namespace lecosim::coupler;
  std::string strategy = "A";
  BedSpec bed;
  PorosityParameters parameters;
  try {
    for (int i = 1; i < argc; i += 2) {
      const std::string key = argv[i];
      if (i + 1 >= argc) throw InputError(key + ": needs a value");
      const std::string value = argv[i + 1];
      if (key == "--strategy") strategy = value;
      else if (key == "--width") bed.width = std::stod(value);
      else if (key == "--height") bed.height = std::stod(value);
      else if (key == "--depth") bed.depth = std::stod(value);
      else if (key == "--diameter") bed.particleDiameter = std::stod(value);
      else if (key == "--solids-fraction") bed.solidsFraction3D = std::stod(value);
      else if (key == "--nu") parameters.nu = std::stod(value);
      else throw InputError("unknown option '" + key + "'; valid: --strategy --width --height --depth --diameter --solids-fraction --nu");
    }
    const auto model = porosityStrategies().create(strategy, parameters);
    std::printf("%ld\n", std::lround(model->particleCount(bed)));
  } catch (const std::exception &e) {
    std::fprintf(stderr, "lecosim-bed-count: %s\n", e.what());
    return 1;
  }
  return 0;
}
