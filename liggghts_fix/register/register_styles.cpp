/* ----------------------------------------------------------------------
   lecosim - registration of lecosim's fix styles into LIGGGHTS 3.8.

   LIGGGHTS fills Modify::fix_map from its own style_fix.h at build time and keeps the map
   private, with no public way to add a style. Rebuilding Debian's LIGGGHTS is not an option,
   so this file obtains the member pointer &Modify::fix_map through an explicit template
   instantiation: C++ waives access checking for names used as arguments of an explicit
   instantiation ([temp.explicit]/12 in C++17), which makes this legal, portable C++.
   This is the only place in lecosim that touches a private member of LIGGGHTS.
------------------------------------------------------------------------- */
#include "lecosim_styles.h"

#include <map>

#include "lammps.h"
#include "modify.h"

// every fix_*.h of liggghts_fix/styles, each declaring `FixStyle(name,Class)` under FIX_CLASS
#include "style_fix_lecosim.h"

namespace {

using LAMMPS_NS::Fix;
using LAMMPS_NS::LAMMPS;
using LAMMPS_NS::Modify;

// Same type as the private Modify::FixCreator typedef.
using FixCreator = Fix *(*)(LAMMPS *, int, char **);
using FixMap = std::map<std::string, FixCreator>;
using FixMapMember = FixMap *Modify::*;

// The access trick: the explicit instantiation below names the private member; the friend
// function it defines hands the member pointer out.
struct ModifyFixMapTag {
  friend FixMapMember modifyFixMap(ModifyFixMapTag);
};
template <FixMapMember member>
struct ExposeModifyFixMap {
  friend FixMapMember modifyFixMap(ModifyFixMapTag) { return member; }
};
template struct ExposeModifyFixMap<&Modify::fix_map>;

FixMap &fixMap(LAMMPS *lmp) { return *(lmp->modify->*modifyFixMap(ModifyFixMapTag{})); }

template <typename T>
Fix *createFix(LAMMPS *lmp, int narg, char **arg) {
  return new T(lmp, narg, arg);
}

}  // namespace

namespace lecosim {

std::vector<std::string> registerStyles(LAMMPS_NS::LAMMPS *lmp) {
  std::vector<std::string> names;
  FixMap &map = fixMap(lmp);
#define FIX_CLASS
#define FixStyle(key, Class)                                \
  map[#key] = &createFix<LAMMPS_NS::Class>;                 \
  names.emplace_back(#key);
#include "style_fix_lecosim.h"
#undef FixStyle
#undef FIX_CLASS
  return names;
}

bool hasFixStyle(LAMMPS_NS::LAMMPS *lmp, const std::string &name) {
  return fixMap(lmp).count(name) > 0;
}

}  // namespace lecosim
