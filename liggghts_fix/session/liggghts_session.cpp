// lecosim - see liggghts_session.h
#include "liggghts_session.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "fix_couple_gas.h"
#include "lecosim/coupler/geometry.hpp"
#include "input.h"
#include "lammps.h"
#include "lecosim_styles.h"
#include "integrate.h"
#include "irregular.h"
#include "modify.h"
#include "output.h"
#include "update.h"

namespace lecosim {

MpiOwner::MpiOwner() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    MPI_Init(nullptr, nullptr);
    initialisedHere_ = true;
  }
}

MpiOwner::~MpiOwner() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (initialisedHere_ && !finalised) MPI_Finalize();
}

namespace {

// The local atoms' storage indices in the order of their atom IDs, placed by ID (O(N + largest
// ID)); by a sort when the IDs are sparse. Without atom IDs (atom_modify id no) storage order.
void sortById(const LAMMPS_NS::Atom &atom, std::vector<int> &order, std::vector<int> &slot) {
  const int n = atom.nlocal;
  order.resize(static_cast<std::size_t>(n));
  const int *tag = atom.tag;
  const int largest = atom.tag_enable && n ? *std::max_element(tag, tag + n) : 0;
  if (!atom.tag_enable || n == 0 || largest > 4 * n + 1024) {
    for (int i = 0; i < n; ++i) order[i] = i;
    if (atom.tag_enable)
      std::sort(order.begin(), order.end(), [tag](int a, int b) { return tag[a] < tag[b]; });
    return;
  }
  slot.assign(static_cast<std::size_t>(largest) + 1, -1);
  for (int i = 0; i < n; ++i) slot[tag[i]] = i;
  std::size_t k = 0;
  for (const int i : slot)
    if (i >= 0) order[k++] = i;
}

// LIGGGHTS' subdomains as slabs along y cut at `cuts` [m]: what LAMMPS' balance command does for
// user-given cuts (LIGGGHTS 3.8 has none): the splits, this rank's subdomain, the atoms to their
// new owners. The processor grid must be 1 x N x 1.
void cutSlabs(LAMMPS_NS::LAMMPS &lmp, const std::vector<double> &cuts, const std::string &script) {
  LAMMPS_NS::Comm &comm = *lmp.comm;
  LAMMPS_NS::Domain &domain = *lmp.domain;
  const int n = static_cast<int>(cuts.size()) + 1;
  const int *grid = comm.procgrid;
  if (grid[0] != 1 || grid[1] != n || grid[2] != 1)
    throw std::runtime_error(
        "LIGGGHTS' processor grid is " + std::to_string(grid[0]) + " x " + std::to_string(grid[1]) +
        " x " + std::to_string(grid[2]) + " but the gas is decomposed into " + std::to_string(n) +
        " slabs of rows along y: the coupling needs 1 x " + std::to_string(n) +
        " x 1 (remove the processors command of '" + script + "'; the session sets it)");
  const double lower = domain.boxlo[1], height = domain.prd[1];
  double previous = lower;
  for (const double cut : cuts) {
    if (!(cut > previous && cut < domain.boxhi[1]))
      throw std::runtime_error("slab cut at y = " + std::to_string(cut) +
                               " m: the cuts must rise inside the box (" + std::to_string(lower) +
                               ", " + std::to_string(domain.boxhi[1]) + ") m");
    previous = cut;
  }
  comm.uniform = 0;
  comm.ysplit[0] = 0.0;
  for (int i = 1; i < n; ++i) comm.ysplit[i] = (cuts[i - 1] - lower) / height;
  comm.ysplit[n] = 1.0;
  domain.set_local_box();
  domain.pbc();
  LAMMPS_NS::Irregular irregular(&lmp);
  irregular.migrate_atoms();
}

}  // namespace

struct LiggghtsSession::Impl {
  LAMMPS_NS::LAMMPS *lmp = nullptr;
  LAMMPS_NS::FixCoupleGas *couple = nullptr;
  // The coupler sees the particles in atom-ID order, not in LIGGGHTS' storage order: it sums
  // over them per cell, floating-point sums depend on their order, and LIGGGHTS changes the
  // storage order (atom sort, read_restart) differently in a continued and an uninterrupted run.
  // order[k]: storage index of the k-th particle by ID. It and the copies in ID order hold until
  // the next run() or command() (the coupler asks twice per gas step: one copy serves both).
  std::vector<int> order, slot;
  bool orderValid = false, copyValid = false;
  std::vector<double> position, velocity, radius, density;  // in ID order
  std::vector<double> force;                                // in storage order

  const std::vector<int> &idOrder() {
    if (!orderValid) sortById(*lmp->atom, order, slot);
    orderValid = true;
    return order;
  }
  void invalidate() { orderValid = copyValid = false; }
};

namespace {
std::vector<char *> argv(std::vector<std::string> &words) {
  std::vector<char *> out;
  for (auto &w : words) out.push_back(w.data());
  return out;
}
}  // namespace

LiggghtsSession::LiggghtsSession(const LiggghtsSessionOptions &options, MPI_Comm comm)
    : impl_(std::make_unique<Impl>()) {
  std::vector<std::string> words{"liggghts", "-log", options.logFile};
  for (const auto &[name, value] : options.variables) {
    words.emplace_back("-var");
    words.emplace_back(name);
    words.emplace_back(value);
  }
  if (!options.echoScreen) {
    words.emplace_back("-screen");
    words.emplace_back("none");
  }
  auto args = argv(words);
  impl_->lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()), args.data(), comm);
  registerStyles(impl_->lmp);
  const bool slabs = !options.slabCutsY.empty();
  if (slabs)
    impl_->lmp->input->one(
        ("processors 1 " + std::to_string(options.slabCutsY.size() + 1) + " 1").c_str());
  impl_->lmp->input->file(options.inputScript.c_str());
  if (slabs) {
    try {
      cutSlabs(*impl_->lmp, options.slabCutsY, options.inputScript);
    } catch (...) {
      delete impl_->lmp;
      throw;
    }
  }

  LAMMPS_NS::Modify *modify = impl_->lmp->modify;
  for (int i = 0; i < modify->nfix; ++i)
    if (options.couplingFixStyle == modify->fix[i]->style)
      impl_->couple = static_cast<LAMMPS_NS::FixCoupleGas *>(modify->fix[i]);
  if (!impl_->couple) {
    delete impl_->lmp;
    throw std::runtime_error("LIGGGHTS input script '" + options.inputScript +
                             "' defines no 'fix ID group-ID " + options.couplingFixStyle +
                             "': the gas cannot act on the particles. Add the line "
                             "'fix gas all couple/gas' to the script.");
  }
  // Set LIGGGHTS up now (neighbour lists, forces, per-atom arrays of the fixes, which setup may
  // reallocate and reset): the gas forces written afterwards then stay where they were written.
  command("run 0 post no");
}

LiggghtsSession::~LiggghtsSession() { delete impl_->lmp; }

void LiggghtsSession::command(const std::string &line) {
  impl_->invalidate();
  impl_->lmp->input->one(line.c_str());
}

void LiggghtsSession::run(long steps) {
  impl_->invalidate();
  LAMMPS_NS::LAMMPS *lmp = impl_->lmp;
  LAMMPS_NS::Output *output = lmp->output;
  // "run N pre no post no" continues where the previous run stopped, without a new setup (as
  // CFDEMcoupling does), but every such run begins with Output::setup, which prints a thermo
  // header and a thermo line, and ends with a timing line: for one step per gas step, a tenth of
  // the particles' time and 3 kB of log per step. So the run is done here as Run::command does
  // it with pre no, except that the output schedule is set without printing anything: dumps,
  // restart files and thermo come every N steps as the script says (thermo no longer at the end
  // of each one-step run). Output at variable intervals takes the run command itself.
  bool fixedIntervals = output->var_thermo == nullptr;
  for (int i = 0; i < output->ndump; ++i)
    fixedIntervals = fixedIntervals && output->var_dump[i] == nullptr;
  if (!fixedIntervals) {
    command("run " + std::to_string(steps) + " pre no post no");
    return;
  }
  LAMMPS_NS::Update *update = lmp->update;
  const LAMMPS_NS::bigint now = update->ntimestep;
  update->whichflag = 1;
  update->nsteps = static_cast<int>(steps);
  update->firststep = update->beginstep = now;
  // Output::reset_timestep schedules every output at its next step after now; a run end far away
  // keeps it from putting thermo at the end of this one-step run
  update->laststep = update->endstep = MAXBIGINT / 2;
  output->reset_timestep(now + 1);
  lmp->modify->addstep_compute(output->next_thermo);  // computes the thermo line will invoke
  update->laststep = update->endstep = now + steps;
  update->integrate->run(static_cast<int>(steps));
  update->integrate->cleanup();
  update->whichflag = 0;
  update->firststep = update->laststep = update->beginstep = update->endstep = 0;
}

void LiggghtsSession::writeRestart(const std::string &path) { command("write_restart " + path); }

double LiggghtsSession::timestep() const { return impl_->lmp->update->dt; }
long LiggghtsSession::stepCount() const { return static_cast<long>(impl_->lmp->update->ntimestep); }
int LiggghtsSession::dimension() const { return impl_->lmp->domain->dimension; }

std::array<double, 3> LiggghtsSession::boxLower() const {
  const double *b = impl_->lmp->domain->boxlo;
  return {b[0], b[1], b[2]};
}
std::array<double, 3> LiggghtsSession::boxUpper() const {
  const double *b = impl_->lmp->domain->boxhi;
  return {b[0], b[1], b[2]};
}
std::array<bool, 3> LiggghtsSession::periodic() const {
  const LAMMPS_NS::Domain *d = impl_->lmp->domain;
  return {d->xperiodic != 0, d->yperiodic != 0, d->zperiodic != 0};
}

std::array<double, 3> LiggghtsSession::subdomainLower() const {
  const double *b = impl_->lmp->domain->sublo;
  return {b[0], b[1], b[2]};
}
std::array<double, 3> LiggghtsSession::subdomainUpper() const {
  const double *b = impl_->lmp->domain->subhi;
  return {b[0], b[1], b[2]};
}

std::size_t LiggghtsSession::particleCount() const {
  return static_cast<std::size_t>(impl_->lmp->atom->nlocal);
}

coupler::ParticlesView LiggghtsSession::particles() {
  Impl &s = *impl_;
  const LAMMPS_NS::Atom *atom = s.lmp->atom;
  const std::vector<int> &order = s.idOrder();
  const std::size_t n = order.size();
  if (!s.copyValid) {
    s.position.resize(3 * n);
    s.velocity.resize(3 * n);
    s.radius.resize(n);
    s.density.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const int i = order[k];
      for (int d = 0; d < 3; ++d) {
        s.position[3 * k + d] = atom->x[i][d];
        s.velocity[3 * k + d] = atom->v[i][d];
      }
      s.radius[k] = atom->radius[i];
      s.density[k] = atom->density[i];
    }
    s.copyValid = true;
  }
  coupler::ParticlesView view;
  view.position = {s.position.data(), 3 * n};
  view.velocity = {s.velocity.data(), 3 * n};
  view.radius = {s.radius.data(), n};
  view.density = {s.density.data(), n};
  return view;
}

void LiggghtsSession::setGasForce(const double *force) {
  Impl &s = *impl_;
  const std::vector<int> &order = s.idOrder();
  s.force.resize(3 * order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int d = 0; d < 3; ++d) s.force[3 * static_cast<std::size_t>(order[k]) + d] = force[3 * k + d];
  s.couple->set_gas_force(s.force.data());
}

void LiggghtsSession::initialiseVtkOnAllRanks() {
  std::vector<std::string> words{"liggghts", "-log", "none", "-screen", "none"};
  auto args = argv(words);
  auto *lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()), args.data(), MPI_COMM_SELF);
  // A box is needed before a dump; the dump is never written (no run follows).
  for (const char *line : {"region vtkInit block 0 1 0 1 0 1", "create_box 1 vtkInit",
                           "dump vtkInit all custom/vtk 1 vtkInit_*.vtk id"})
    lmp->input->one(line);
  delete lmp;
}

std::array<double, 2> LiggghtsSession::kineticEnergies() const {
  LAMMPS_NS::Atom *atom = impl_->lmp->atom;
  // summed in ID order, so that it does not depend on LIGGGHTS' storage order; the order the
  // coupler's copy of this step uses (built once per run())
  double local[2] = {0.0, 0.0};
  for (const int i : impl_->idOrder()) {
    const double r = atom->radius[i];
    const double m = atom->density[i] * coupler::sphereVolume(2.0 * r);  // the sphere's mass
    const double *v = atom->v[i];
    const double *w = atom->omega[i];
    local[0] += 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    local[1] += 0.5 * (0.4 * m * r * r) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);  // I = m d^2/10
  }
  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, impl_->lmp->world);
  return {global[0], global[1]};
}

}  // namespace lecosim
