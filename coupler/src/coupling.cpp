#include "lecosim/coupler/coupling.hpp"

namespace lecosim::coupler {

Registry<Coupling> couplings() {
  Registry<Coupling> table("coupling", "coupling");
  table.add("conservative", factoryOf<ConservativeCoupling, Coupling>());
  table.add("paper", factoryOf<PaperCoupling, Coupling>());
  return table;
}

}  // namespace lecosim::coupler
