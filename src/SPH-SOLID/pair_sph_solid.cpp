/* ----------------------------------------------------------------------
   SPH-SOLID: elastic-plastic SPH for LAMMPS.  GPL-2.0, see LICENSE.

   pair_style sph/solid: the SPH rates of a deformable solid.  One loop over
   pairs computes forces and the rates of density, energy and the velocity
   gradient from a pair contact state (w, T) that the chosen scheme supplies
   (see sph_contact.h for the equations).  The integration is fix sph/solid.
------------------------------------------------------------------------- */

#include "pair_sph_solid.h"

#include "sph_axisymmetric.h"
#include "sph_material_file.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <Eigen/Eigenvalues>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

using namespace LAMMPS_NS;
using namespace SPHSolid;
using SPHSolidState::voigt_to_matrix;

using Matrix3r = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

static constexpr double BIG = 1.0e300;
static constexpr int NFORWARD = 10;    // rho, e, s[6], chi, damage
static constexpr int NREVERSE = 11;    // drho/dt, de/dt, L[9]

// what the next forward / reverse communication carries
enum { COMM_STATE, COMM_CHI, COMM_RATES, COMM_SENSOR };

/* entry jj of the partners of atom i: its neighbours (jj < jnum) and, in geometry rz,
   their mirror images across the axis (jnum <= jj < 2 jnum), then i's own (jj = 2 jnum) */
static inline int partner(const int *jlist, int jnum, int jj, int i)
{
  if (jj < jnum) return jlist[jj] & NEIGHMASK;
  return jj < 2 * jnum ? jlist[jj - jnum] & NEIGHMASK : i;
}

/* ---------------------------------------------------------------------- */

PairSPHSolid::PairSPHSolid(LAMMPS *lmp) :
    Pair(lmp), kernel_kind(KernelKind::GAUSSIAN), h_global(0.0), astress_eps(0.0), rz(false),
    htype(nullptr), hpair(nullptr), coupled(nullptr), comm_mode(COMM_STATE), nmax(0),
    pressure(nullptr), impedance(nullptr), soundspeed(nullptr), spacing(nullptr), inv_rho(nullptr),
    volume(nullptr), pmass(nullptr), intact(nullptr), vgrad(nullptr), sums(nullptr),
    astress(nullptr), threaded(false)
{
  restartinfo = 0;
  single_enable = 0;
  comm_forward = NFORWARD;
  comm_reverse = NREVERSE;
}

/* ---------------------------------------------------------------------- */

PairSPHSolid::~PairSPHSolid()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(coupled);
    memory->destroy(htype);
    memory->destroy(hpair);
  }
  memory->destroy(pressure);
  memory->destroy(impedance);
  memory->destroy(soundspeed);
  memory->destroy(spacing);
  memory->destroy(inv_rho);
  memory->destroy(volume);
  memory->destroy(pmass);
  memory->destroy(intact);
  memory->destroy(vgrad);
  memory->destroy(sums);
  memory->destroy(astress);
}

/* ----------------------------------------------------------------------
   forces and SPH rates of all local atoms
------------------------------------------------------------------------- */

void PairSPHSolid::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (!state.fetch(atom))
    error->all(FLERR, "Pair sph/solid: the SPH state of fix sph/solid is gone");
  grow_scratch();

  comm_mode = COMM_STATE;
  comm->forward_comm(this);

  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair;
  if (rz) check_axisymmetric_positions();
  local_state(nall);
  const bool use_sensor = scheme.uses_sensor();
  if (use_sensor) {
    // the blend of a step comes from the sensor of the previous force
    // evaluation; at setup there is none, so the sensor runs first
    if (update->setupflag) sensor_pass(nlocal, nall);
    for (int i = 0; i < nall; i++)
      for (int k = 0; k < HybridSensor::NSUMS; k++) sums[i][k] = 0.0;
  }

  // threads (the /omp style) each sum into a private buffer, thread 0 into the atom arrays;
  // per-atom virial tallies are not thread safe, so that case runs on one thread
#if defined(_OPENMP)
  const int nthreads = (threaded && !vflag_either) ? std::max(1, comm->nthreads) : 1;
#else
  const int nthreads = 1;
#endif
  if (nall > 0) {
    const int inum = list->inum;
    const PairSink direct{atom->f[0], state.rate[0], SPHSolidState::NRATE, vgrad[0],
                          use_sensor ? sums[0] : nullptr};
    if (nthreads == 1) {
      pair_loop(0, inum, direct);
    } else {
      grow_thread_buffers(nthreads, nall);
#if defined(_OPENMP)
#pragma omp parallel num_threads(nthreads)
#endif
      {
        const int t = thread_index();
        const int chunk = (inum + nthreads - 1) / nthreads;
        const PairSink sink = (t == 0) ? direct : thread_sink(t, nall);
        pair_loop(std::min(inum, t * chunk), std::min(inum, (t + 1) * chunk), sink);
      }
      reduce_thread_buffers(nthreads, nall, direct);
    }
  }

  if (newton_pair) {
    comm_mode = COMM_RATES;
    comm->reverse_comm(this, NREVERSE + (use_sensor ? (int) HybridSensor::NSUMS : 0));
  }
  finish_rates(nlocal);

  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   discontinuity-sensor sums of one pair (i, j) with kernel value w
------------------------------------------------------------------------- */

SPHSOLID_ALWAYS_INLINE void PairSPHSolid::sensor_pair(int i, int j, double w, const Vector3d &dv,
                                                      double *sums_i, double *sums_j, bool image)
{
  const double dp = pressure[j] - pressure[i];
  const double *si = state.s[i], *sj = state.s[j];
  const double ki = intact[i], kj = intact[j];
  double dsigma[6];
  double sj_image[6];
  if (image) {
    // j is the mirror image of j across the axis (geometry rz)
    Axisymmetric::reflect_voigt(sj, sj_image);
    sj = sj_image;
  }
  for (int c = 0; c < 6; c++) dsigma[c] = kj * sj[c] - ki * si[c] - (c < 3 ? dp : 0.0);
  if (!image) {
    HybridSensor::accumulate_pair(sums_i, volume[j] * w, sums_j, volume[i] * w, dv, dsigma);
    return;
  }
  // j sees the image of i: the reflected differences
  HybridSensor::accumulate_pair(sums_i, volume[j] * w, nullptr, 0.0, dv, dsigma);
  if (!sums_j) return;
  double dsigma_j[6];
  for (int c = 0; c < 6; c++) dsigma[c] = -dsigma[c];
  Axisymmetric::reflect_voigt(dsigma, dsigma_j);
  HybridSensor::accumulate_pair(sums_j, volume[i] * w, nullptr, 0.0, -Axisymmetric::reflect(dv),
                                dsigma_j);
}

/* ----------------------------------------------------------------------
   the pair loop over neighbour-list entries [iifrom, iito): forces and the
   rates of density, energy, velocity gradient (and sensor sums) into `out`
------------------------------------------------------------------------- */

void PairSPHSolid::pair_loop(int iifrom, int iito, const PairSink &out)
{
  // the mirror images of geometry rz are a branch in every pair: compiled only
  // where they are used (they cost cartesian runs a fifth of the pair loop)
  if (rz)
    pair_loop_geometry<true>(iifrom, iito, out);
  else
    pair_loop_geometry<false>(iifrom, iito, out);
}

template <bool RZ> void PairSPHSolid::pair_loop_geometry(int iifrom, int iito, const PairSink &out)
{
  double **x = atom->x;
  double **v = atom->v;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const bool use_astress = astress_eps > 0.0;
  const int ntypes1 = atom->ntypes + 1;

  const int newton_pair = force->newton_pair;
  const int nlocal = atom->nlocal;
  const bool use_sensor = scheme.uses_sensor();
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  PairStates ps;
  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    if (!material(itype)) continue;
    const Vector3d xi(x[i][0], x[i][1], x[i][2]);
    const Vector3d vi(v[i][0], v[i][1], v[i][2]);
    const Matrix3d si = intact[i] * voigt_to_matrix(state.s[i]);
    const double mi = pmass[i];
    ps.i.v = vi;
    ps.i.z = impedance[i];
    ps.rho_i = state.rho[i];
    ps.inv_rho_i = inv_rho[i];
    ps.c_i = soundspeed[i];
    Eigen::Map<Matrix3r> li(out.vgrad + 9 * i);
    double *fi = out.f + 3 * i;
    double *ri = out.rate + out.rate_stride * i;

    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    // geometry rz: the mirror images too
    const int jend = RZ ? 2 * jnum + 1 : jnum;
    for (int jj = 0; jj < jend; jj++) {
      const bool image = RZ && jj >= jnum;
      const int j = RZ ? partner(jlist, jnum, jj, i) : jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      if (!coupled[itype][jtype]) continue;
      Vector3d d = Vector3d(x[j][0], x[j][1], x[j][2]) - xi;
      if (image) d[0] = -x[j][0] - xi[0];
      const double r2 = d.squaredNorm();
      if (r2 >= cutsq[itype][jtype]) continue;

      // pair geometry: grad_i W_ij = g e with e from i to j
      const double r = std::sqrt(r2);
      const Vector3d e = d * (1.0 / r);
      const SmoothingKernel::Scale &ks = kscale[itype * ntypes1 + jtype];
      const KernelValue kv = kernel.evaluate(r, ks);
      const double g = -kv.dwdr;

      Matrix3d sj = intact[j] * voigt_to_matrix(state.s[j]);
      const double mj = pmass[j];
      ps.j.v = Vector3d(v[j][0], v[j][1], v[j][2]);
      if (image) {
        sj = Axisymmetric::reflect(sj);
        ps.j.v = Axisymmetric::reflect(ps.j.v);
      }
      ps.i.t = si * e - pressure[i] * e;
      ps.j.t = sj * e - pressure[j] * e;
      ps.j.z = impedance[j];
      ps.rho_j = state.rho[j];
      ps.inv_rho_j = inv_rho[j];
      ps.c_j = soundspeed[j];
      ps.e = e;
      ps.r = r;
      ps.h = hpair[itype][jtype];

      PairFlux flux = scheme.flux(ps, scheme.pair_chi(state.chi[i], state.chi[j]));
      if (use_astress) {
        // Gray-Monaghan-Swift: f^4 (R_i + R_j), f = W(r) / W(mean spacing)
        const double fr = kv.w / kernel.evaluate(0.5 * (spacing[i] + spacing[j]), ks).w;
        const double f4 = fr * fr * fr * fr;
        const Matrix3d aj = voigt_to_matrix(astress[j]);
        flux.T +=
            f4 * ((voigt_to_matrix(astress[i]) + (image ? Axisymmetric::reflect(aj) : aj)) * e);
      }

      const Vector3d *normal =
          (coupled[itype][jtype] == COUPLED_SLIP) ? &slip_normal[itype * ntypes1 + jtype] : nullptr;
      const PairExchange ex = pair_exchange(flux, vi, ps.j.v, normal);
      // geometry rz: the pair's mean radii weigh force and work (sph_axisymmetric.h)
      Vector3d fij = (mi * mj * g) * ex.T;
      if (RZ) fij = fij.cwiseProduct(Axisymmetric::pair_force_weights(xi[0], x[j][0], image));
      const Vector3d &dvi = ex.dv_i;
      fi[0] += fij[0];
      fi[1] += fij[1];
      fi[2] += fij[2];
      ri[SPHSolidState::RATE_RHO] += 2.0 * mj * g * e.dot(dvi);
      ri[SPHSolidState::RATE_E] -= RZ ? fij.dot(dvi) / rmass[i] : mj * g * dvi.dot(ex.T);
      li.noalias() -= (2.0 * volume[j] * g) * dvi * e.transpose();

      // the image of i acts on i alone
      const bool j_side = (!RZ || j != i) && (newton_pair || j < nlocal);
      if (j_side) {
        const Vector3d &dvj = ex.dv_j;
        double *fj = out.f + 3 * j;
        double *rj = out.rate + out.rate_stride * j;
        Matrix3d lj = (2.0 * volume[i] * g) * dvj * e.transpose();
        // the image of j: its kinematics reflected back onto j; the force on j is -fij
        if (image) lj = Axisymmetric::reflect(lj);
        fj[0] -= fij[0];
        fj[1] -= fij[1];
        fj[2] -= fij[2];
        rj[SPHSolidState::RATE_RHO] -= 2.0 * mi * g * e.dot(dvj);
        rj[SPHSolidState::RATE_E] += RZ
            ? fij.dot(image ? Axisymmetric::reflect(dvj) : dvj) / rmass[j]
            : mi * g * dvj.dot(ex.T);
        Eigen::Map<Matrix3r>(out.vgrad + 9 * j).noalias() += lj;
      }

      if (use_sensor)
        sensor_pair(i, j, kv.w, ps.j.v - vi, out.sums + HybridSensor::NSUMS * i,
                    j_side ? out.sums + HybridSensor::NSUMS * j : nullptr, image);

      if (vflag_either && !image)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fij[0], fij[1], fij[2], -d[0], -d[1],
                     -d[2]);
    }
  }
}

/* ----------------------------------------------------------------------
   per-atom quantities the pair loop needs for owned and ghost atoms:
   pressure, c_L, impedance, spacing, artificial stress; zero the rates
------------------------------------------------------------------------- */

void PairSPHSolid::local_state(int nall)
{
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const int dim = domain->dimension;
  const bool use_astress = astress_eps > 0.0;

  for (int i = 0; i < nall; i++) {
    state.rate[i][SPHSolidState::RATE_RHO] = 0.0;
    state.rate[i][SPHSolidState::RATE_E] = 0.0;
    for (int k = 0; k < 9; k++) vgrad[i][k] = 0.0;

    const Material *m = material(type[i]);
    if (!m) {
      pressure[i] = impedance[i] = soundspeed[i] = spacing[i] = inv_rho[i] = volume[i] = 0.0;
      pmass[i] = 0.0;
      intact[i] = 1.0;
      continue;
    }
    pmass[i] = rz ? Axisymmetric::planar_mass(rmass[i], atom->x[i][0]) : rmass[i];
    const double rho = state.rho[i];
    const MaterialPoint pt = m->point(rho, state.e[i], state.damage[i]);
    pressure[i] = Material::damaged_pressure(pt.p, pt.damage);
    intact[i] = Material::shear_fraction(pt.damage);
    soundspeed[i] = m->sound_speed(pt);
    impedance[i] = rho * soundspeed[i];
    inv_rho[i] = 1.0 / rho;
    volume[i] = pmass[i] * inv_rho[i];

    if (use_astress) {
      spacing[i] = std::pow(pmass[i] / m->rho0, 1.0 / dim);
      // R = -eps sigma'/rho^2 on the tensile principal stresses, zero on the others
      const Matrix3d sigma =
          intact[i] * voigt_to_matrix(state.s[i]) - pressure[i] * Matrix3d::Identity();
      Eigen::SelfAdjointEigenSolver<Matrix3d> eig;
      eig.computeDirect(sigma);
      Vector3d rp = Vector3d::Zero();
      for (int a = 0; a < 3; a++)
        if (eig.eigenvalues()[a] > 0.0) rp[a] = -astress_eps * eig.eigenvalues()[a] / (rho * rho);
      const Matrix3d r = eig.eigenvectors() * rp.asDiagonal() * eig.eigenvectors().transpose();
      SPHSolidState::matrix_to_voigt(r, astress[i]);
    }
  }
}

/* ----------------------------------------------------------------------
   per owned atom: Jaumann rate of the deviatoric stress from the velocity
   gradient, and the blend coefficient for the next step
------------------------------------------------------------------------- */

void PairSPHSolid::finish_rates(int nlocal)
{
  const int *type = atom->type;
  for (int i = 0; i < nlocal; i++) {
    const Material *m = material(type[i]);
    if (!m) continue;
    if (rz) {
      const double *s = state.s[i];
      const Axisymmetric::HoopTerms hoop =
          Axisymmetric::hoop_terms(atom->x[i][0], atom->v[i][0], atom->rmass[i], state.rho[i],
                                   intact[i] * s[2] - pressure[i]);
      atom->f[i][0] += hoop.force_r;
      state.rate[i][SPHSolidState::RATE_RHO] += hoop.drho;
      state.rate[i][SPHSolidState::RATE_E] += hoop.de;
      vgrad[i][8] += hoop.l_tt;
    }
    double &drho_dt = state.rate[i][SPHSolidState::RATE_RHO];
    // pressure[i] is p_eos where p_eos >= 0 and <= 0 where p_eos < 0
    drho_dt = Material::density_rate(drho_dt, state.damage[i], pressure[i]);
    const Matrix3d l = Eigen::Map<Matrix3r>(vgrad[i]);
    const Matrix3d ds = m->deviatoric_stress_rate(l, voigt_to_matrix(state.s[i]));
    SPHSolidState::matrix_to_voigt(ds, &state.rate[i][SPHSolidState::RATE_S]);
    const Matrix3d d = 0.5 * (l + l.transpose());
    const Matrix3d d_dev = d - (d.trace() / 3.0) * Matrix3d::Identity();
    state.rate[i][SPHSolidState::RATE_STRAIN] = std::sqrt(2.0 / 3.0 * d_dev.squaredNorm());

    state.chi[i] = scheme.uses_sensor() ? sensor_chi(i) : scheme.pair_chi(0.0, 0.0);
  }
}

/* ----------------------------------------------------------------------
   geometry rz: every SPH atom is a ring at a radius x > 0; the first atom
   (smallest ID) on or across the axis is an error on every rank
------------------------------------------------------------------------- */

void PairSPHSolid::check_axisymmetric_positions()
{
  double **x = atom->x;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  tagint bad = MAXTAGINT;
  double xbad = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (material(type[i]) && !(x[i][0] > 0.0) && tag[i] < bad) {
      bad = tag[i];
      xbad = x[i][0];
    }
  tagint first;
  MPI_Allreduce(&bad, &first, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (first == MAXTAGINT) return;
  const double mine = (first == bad) ? xbad : -BIG;
  double where;
  MPI_Allreduce(&mine, &where, 1, MPI_DOUBLE, MPI_MAX, world);
  error->all(FLERR,
             "Pair style sph/solid: geometry rz needs every SPH atom at x > 0 (x is the radius), "
             "atom {} is at x = {} at step {}",
             first, where, update->ntimestep);
}

double PairSPHSolid::sensor_chi(int i) const
{
  return sensor.chi(HybridSensor::beta(sums[i], impedance[i], impedance[i] * soundspeed[i]));
}

/* ----------------------------------------------------------------------
   the sensor alone, so that the first force evaluation of a run has a blend
------------------------------------------------------------------------- */

void PairSPHSolid::sensor_pass(int nlocal, int nall)
{
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < HybridSensor::NSUMS; k++) sums[i][k] = 0.0;

  double **x = atom->x;
  double **v = atom->v;
  const int *type = atom->type;
  const int newton_pair = force->newton_pair;
  const int ntypes1 = atom->ntypes + 1;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int itype = type[i];
    if (!material(itype)) continue;
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    // geometry rz: the mirror images too, as in pair_loop()
    const int jend = rz ? 2 * jnum + 1 : jnum;
    for (int jj = 0; jj < jend; jj++) {
      const bool image = jj >= jnum;
      const int j = partner(jlist, jnum, jj, i);
      const int jtype = type[j];
      if (!coupled[itype][jtype]) continue;
      const double xj = image ? -x[j][0] : x[j][0];
      const double dx = xj - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= cutsq[itype][jtype]) continue;
      const double w = kernel.evaluate(std::sqrt(r2), kscale[itype * ntypes1 + jtype]).w;
      const double vxj = image ? -v[j][0] : v[j][0];
      const Vector3d dv(vxj - v[i][0], v[j][1] - v[i][1], v[j][2] - v[i][2]);
      sensor_pair(i, j, w, dv, sums[i], (j != i && (newton_pair || j < nlocal)) ? sums[j] : nullptr,
                  image);
    }
  }
  if (newton_pair) {
    comm_mode = COMM_SENSOR;
    comm->reverse_comm(this, HybridSensor::NSUMS);
  }
  for (int i = 0; i < nlocal; i++)
    if (material(type[i])) state.chi[i] = sensor_chi(i);
  comm_mode = COMM_CHI;
  comm->forward_comm(this, 1);
}

/* ----------------------------------------------------------------------
   private sums of threads 1 .. n-1, grown (never shrunk) to n-1 copies of
   every owned and ghost atom; thread 0 sums into the atom arrays
------------------------------------------------------------------------- */

static constexpr int THREAD_STRIDE = 3 + 2 + 9 + HybridSensor::NSUMS;    // f, rates, L, sums

int PairSPHSolid::thread_index()
{
#if defined(_OPENMP)
  return omp_get_thread_num();
#else
  return 0;
#endif
}

void PairSPHSolid::grow_thread_buffers(int nthreads, int nall)
{
  const size_t need = (size_t) (nthreads - 1) * nall * THREAD_STRIDE;
  if (thread_buffer.size() < need) thread_buffer.resize(need);
  std::fill(thread_buffer.begin(), thread_buffer.begin() + need, 0.0);
}

PairSPHSolid::PairSink PairSPHSolid::thread_sink(int t, int nall)
{
  double *base = thread_buffer.data() + (size_t) (t - 1) * nall * THREAD_STRIDE;
  return {base, base + 3 * (size_t) nall, 2, base + 5 * (size_t) nall, base + 14 * (size_t) nall};
}

void PairSPHSolid::reduce_thread_buffers(int nthreads, int nall, const PairSink &direct)
{
  const bool use_sensor = scheme.uses_sensor();
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) schedule(static)
#endif
  for (int i = 0; i < nall; i++) {
    for (int t = 1; t < nthreads; t++) {
      const PairSink in = thread_sink(t, nall);
      for (int k = 0; k < 3; k++) direct.f[3 * i + k] += in.f[3 * i + k];
      direct.rate[direct.rate_stride * i + SPHSolidState::RATE_RHO] += in.rate[2 * i];
      direct.rate[direct.rate_stride * i + SPHSolidState::RATE_E] += in.rate[2 * i + 1];
      for (int k = 0; k < 9; k++) direct.vgrad[9 * i + k] += in.vgrad[9 * i + k];
      if (use_sensor)
        for (int k = 0; k < HybridSensor::NSUMS; k++)
          direct.sums[HybridSensor::NSUMS * i + k] += in.sums[HybridSensor::NSUMS * i + k];
    }
  }
}

/* ----------------------------------------------------------------------
   smallest h / (c_L + |v|) over the owned SPH atoms of a group
------------------------------------------------------------------------- */

double PairSPHSolid::local_cfl_timestep(int groupbit) const
{
  double dtmin = BIG;
  const int *type = atom->type;
  const int *mask = atom->mask;
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const Material *m = material(type[i]);
    if (!m) continue;
    const double c = m->sound_speed(m->point(state.rho[i], state.e[i], state.damage[i]));
    const double speed = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    dtmin = std::min(dtmin, htype[type[i]] / (c + speed));
  }
  return dtmin;
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(coupled, n + 1, n + 1, "pair:coupled");
  memory->create(htype, n + 1, "pair:htype");
  memory->create(hpair, n + 1, n + 1, "pair:hpair");
  kscale.assign((n + 1) * (n + 1), SmoothingKernel::Scale{0.0, 0.0});
  slip_normal.assign((n + 1) * (n + 1), Vector3d::Zero());
  for (int i = 0; i <= n; i++) {
    htype[i] = h_global;
    for (int j = 0; j <= n; j++) setflag[i][j] = coupled[i][j] = 0;
  }
  materials.assign(n + 1, nullptr);
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::grow_scratch()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  memory->grow(pressure, nmax, "pair:pressure");
  memory->grow(impedance, nmax, "pair:impedance");
  memory->grow(soundspeed, nmax, "pair:soundspeed");
  memory->grow(spacing, nmax, "pair:spacing");
  memory->grow(inv_rho, nmax, "pair:inv_rho");
  memory->grow(volume, nmax, "pair:volume");
  memory->grow(pmass, nmax, "pair:pmass");
  memory->grow(intact, nmax, "pair:intact");
  memory->grow(vgrad, nmax, 9, "pair:vgrad");
  if (scheme.uses_sensor()) memory->grow(sums, nmax, HybridSensor::NSUMS, "pair:sums");
  if (astress_eps > 0.0) memory->grow(astress, nmax, 6, "pair:astress");
}

/* ----------------------------------------------------------------------
   pair_style sph/solid h keyword value ...
------------------------------------------------------------------------- */

void PairSPHSolid::settings(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "Pair style sph/solid: expected the smoothing length h");
  h_global = utils::numeric(FLERR, arg[0], false, lmp);
  if (h_global <= 0.0)
    error->all(FLERR, "Pair style sph/solid: smoothing length h must be > 0, got {}", arg[0]);

  scheme = SchemeSettings();
  kernel_kind = KernelKind::GAUSSIAN;
  astress_eps = 0.0;
  rz = false;
  bool chi_given = false, av_given = false;

  auto need = [&](int iarg, int n) {
    if (iarg + n >= narg)
      error->all(FLERR, "Pair style sph/solid: keyword '{}' needs {} value(s)", arg[iarg], n);
  };
  for (int iarg = 1; iarg < narg;) {
    const std::string key = arg[iarg];
    if (key == "scheme") {
      need(iarg, 1);
      if (!parse_scheme(arg[iarg + 1], scheme.scheme))
        error->all(FLERR,
                   "Pair style sph/solid: unknown scheme '{}' (expected none, viscous, riemann, "
                   "hybridized or hybrid)",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (key == "chi") {
      need(iarg, 1);
      scheme.chi = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (scheme.chi < 0.0 || scheme.chi > 1.0)
        error->all(FLERR, "Pair style sph/solid: chi must be in [0, 1], got {}", arg[iarg + 1]);
      chi_given = true;
      iarg += 2;
    } else if (key == "av") {
      need(iarg, 2);
      scheme.av_a = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      scheme.av_b = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (scheme.av_a < 0.0 || scheme.av_b < 0.0)
        error->all(FLERR, "Pair style sph/solid: av coefficients must be >= 0, got {} {}",
                   arg[iarg + 1], arg[iarg + 2]);
      av_given = true;
      iarg += 3;
    } else if (key == "kernel") {
      need(iarg, 1);
      if (!parse_kernel_kind(arg[iarg + 1], kernel_kind))
        error->all(
            FLERR,
            "Pair style sph/solid: unknown kernel '{}' (expected gaussian, wendland or cubic)",
            arg[iarg + 1]);
      iarg += 2;
    } else if (key == "astress") {
      need(iarg, 1);
      astress_eps = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (astress_eps < 0.0)
        error->all(FLERR, "Pair style sph/solid: astress must be >= 0, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "geometry") {
      need(iarg, 1);
      const std::string g = arg[iarg + 1];
      if (g != "cartesian" && g != "rz")
        error->all(FLERR, "Pair style sph/solid: unknown geometry '{}' (expected cartesian or rz)",
                   g);
      rz = g == "rz";
      if (rz && domain->dimension != 2)
        error->all(FLERR,
                   "Pair style sph/solid: geometry rz needs 'dimension 2' (the (r, y) half-plane "
                   "x >= 0), this run has dimension {}",
                   domain->dimension);
      iarg += 2;
    } else {
      error->all(FLERR, "Pair style sph/solid: unknown keyword '{}'", key);
    }
  }
  if (chi_given && scheme.scheme != Scheme::HYBRIDIZED && comm->me == 0)
    error->warning(FLERR, "Pair style sph/solid: chi is used only by scheme hybridized");
  if (av_given && scheme.scheme != Scheme::VISCOUS && comm->me == 0)
    error->warning(FLERR, "Pair style sph/solid: av is used only by scheme viscous");

  // a new pair_style resets per-type smoothing lengths to the new default
  if (allocated)
    for (int i = 1; i <= atom->ntypes; i++) htype[i] = h_global;
  // pair_style hybrid takes the communication sizes of its sub-styles right
  // after settings(), before init_style(): they must be right already here
  comm_reverse = NREVERSE + (scheme.uses_sensor() ? (int) HybridSensor::NSUMS : 0);
}

/* ----------------------------------------------------------------------
   pair_coeff I I file material [h value]
   pair_coeff I J none
   pair_coeff I J slip nx ny nz
------------------------------------------------------------------------- */

void PairSPHSolid::coeff(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR,
               "Pair coeff sph/solid: expected 'I J file material [h value]', 'I J none' or "
               "'I J slip nx ny nz'");
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  // two types that are not one continuum: no coupling, or a frictionless contact
  const bool none = strcmp(arg[2], "none") == 0, slip = strcmp(arg[2], "slip") == 0;
  if (none || slip) {
    Vector3d normal = Vector3d::Zero();
    if (none && narg != 3)
      error->all(FLERR, "Pair coeff sph/solid: 'none' takes no further values");
    if (slip && narg != 6)
      error->all(FLERR,
                 "Pair coeff sph/solid: expected 'I J slip nx ny nz' (the normal of the contact "
                 "plane)");
    if (slip) {
      for (int d = 0; d < 3; d++) normal[d] = utils::numeric(FLERR, arg[3 + d], false, lmp);
      if (!(normal.norm() > 0.0) || !std::isfinite(normal.norm()))
        error->all(FLERR,
                   "Pair coeff sph/solid: slip normal must be a non-zero vector, got {} {} {}",
                   arg[3], arg[4], arg[5]);
      if (domain->dimension == 2 && normal[2] != 0.0)
        error->all(FLERR,
                   "Pair coeff sph/solid: slip normal must lie in the x-y plane in 2d, got "
                   "{} {} {}",
                   arg[3], arg[4], arg[5]);
      normal.normalize();
    }
    const int ntypes1 = atom->ntypes + 1;
    int count = 0;
    for (int i = ilo; i <= ihi; i++)
      for (int j = std::max(jlo, i); j <= jhi; j++) {
        if (i == j)
          error->all(FLERR,
                     "Pair coeff sph/solid: '{}' is for two different types, got type {} with "
                     "itself",
                     arg[2], i);
        setflag[i][j] = 1;
        coupled[i][j] = none ? COUPLED_NONE : COUPLED_SLIP;
        slip_normal[i * ntypes1 + j] = slip_normal[j * ntypes1 + i] = normal;
        count++;
      }
    if (count == 0)
      error->all(FLERR, "Pair coeff sph/solid: no type pairs in '{} {}'", arg[0], arg[1]);
    return;
  }

  if (narg != 4 && narg != 6)
    error->all(FLERR, "Pair coeff sph/solid: expected 'I J file material [h value]'");
  double h = -1.0;
  if (narg == 6) {
    if (strcmp(arg[4], "h") != 0)
      error->all(FLERR, "Pair coeff sph/solid: unknown keyword '{}' (expected h)", arg[4]);
    h = utils::numeric(FLERR, arg[5], false, lmp);
    if (h <= 0.0) error->all(FLERR, "Pair coeff sph/solid: h must be > 0, got {}", arg[5]);
  }

  int count = 0;
  for (int i = std::max(ilo, jlo); i <= std::min(ihi, jhi); i++) {
    read_material(i, arg[2], arg[3]);
    if (h > 0.0) htype[i] = h;
    setflag[i][i] = 1;
    coupled[i][i] = COUPLED_CONTINUUM;
    count++;
  }
  if (count == 0)
    error->all(FLERR, "Pair coeff sph/solid: a material is assigned with I == J, got '{} {}'",
               arg[0], arg[1]);
}

/* ----------------------------------------------------------------------
   read a material file on rank 0, parse it on every rank
------------------------------------------------------------------------- */

void PairSPHSolid::read_material(int type, const std::string &file, const std::string &name)
{
  std::string text;
  int len = 0;
  if (comm->me == 0) {
    const std::string path = utils::get_potential_file_path(file);
    std::ifstream in(path.empty() ? file : path);
    if (path.empty() || !in) {
      len = -1;
    } else {
      std::stringstream buf;
      buf << in.rdbuf();
      text = buf.str();
      len = (int) text.size();
    }
  }
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  if (len < 0)
    error->all(FLERR,
               "Pair coeff sph/solid: cannot open material file '{}' (looked in the working "
               "directory and LAMMPS_POTENTIALS)",
               file);
  text.resize(len);
  MPI_Bcast(text.data(), len, MPI_CHAR, 0, world);

  MaterialLibrary lib;
  try {
    lib = parse_material_file(text, file);
  } catch (MaterialFileError &e) {
    error->all(FLERR, "Pair coeff sph/solid: {}", e.what());
  }
  if (lib.units != update->unit_style)
    error->all(FLERR,
               "Pair coeff sph/solid: {}:1: the material file is for '{}' units, but this run uses "
               "'{}' units",
               file, lib.units, update->unit_style);
  auto m = lib.find(name);
  if (!m) {
    std::string names;
    for (const auto &mm : lib.materials) names += " " + mm->name;
    error->all(FLERR, "Pair coeff sph/solid: no material '{}' in '{}' (it has:{})", name, file,
               names);
  }
  materials[type] = m;
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::init_style()
{
  if (!atom->rmass_flag)
    error->all(FLERR, "Pair style sph/solid needs per-atom masses: use atom_style sphere");
  if (!comm->ghost_velocity)
    error->all(FLERR,
               "Pair style sph/solid needs the velocities of ghost atoms: use "
               "'comm_modify vel yes'");
  if (!state.fetch(atom))
    error->all(FLERR,
               "Pair style sph/solid needs fix sph/solid, which holds the per-atom SPH state");

  if (rz) {
    if (domain->dimension != 2)
      error->all(FLERR, "Pair style sph/solid: geometry rz needs 'dimension 2', this run has {}",
                 domain->dimension);
    if (domain->xperiodic)
      error->all(FLERR,
                 "Pair style sph/solid: geometry rz needs a box that is not periodic in x (x is "
                 "the radius r >= 0, the axis is x = 0): use 'boundary f p p' or 'boundary f f p'");
    check_axisymmetric_positions();
  }
  kernel = SmoothingKernel(kernel_kind, domain->dimension);
  comm_reverse = NREVERSE + (scheme.uses_sensor() ? (int) HybridSensor::NSUMS : 0);
  // a change of scheme or astress between runs needs arrays grown afresh
  nmax = 0;
  grow_scratch();

  neighbor->add_request(this);
}

/* ---------------------------------------------------------------------- */

double PairSPHSolid::init_one(int i, int j)
{
  if (setflag[i][j] == 0) coupled[i][j] = COUPLED_CONTINUUM;
  if (coupled[i][j]) {
    for (int t : {i, j})
      if (!materials[t])
        error->all(FLERR,
                   "Pair style sph/solid: type {} has no material: use 'pair_coeff {} {} "
                   "<file> <material>' or 'pair_coeff {} {} none'",
                   t, t, t, i, j);
  }
  coupled[j][i] = coupled[i][j];
  hpair[i][j] = hpair[j][i] = 0.5 * (htype[i] + htype[j]);
  kscale[i * (atom->ntypes + 1) + j] = kscale[j * (atom->ntypes + 1) + i] =
      kernel.scale(hpair[i][j]);
  // the truncated Gaussian is not zero at its support radius, and lattice neighbours sit
  // exactly there: pull the cutoff in so that rounding of ghost coordinates cannot count a
  // pair on one side and not on the other (newton off, periodic images)
  return coupled[i][j] ? kernel.support() * hpair[i][j] * (1.0 - 1.0e-10) : 0.0;
}

/* ---------------------------------------------------------------------- */

int PairSPHSolid::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  int m = 0;
  if (comm_mode == COMM_CHI) {
    for (int k = 0; k < n; k++) buf[m++] = state.chi[list[k]];
    return m;
  }
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    buf[m++] = state.rho[j];
    buf[m++] = state.e[j];
    for (int c = 0; c < 6; c++) buf[m++] = state.s[j][c];
    buf[m++] = state.chi[j];
    buf[m++] = state.damage[j];
  }
  return m;
}

void PairSPHSolid::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_mode == COMM_CHI) {
    for (int i = first; i < first + n; i++) state.chi[i] = buf[m++];
    return;
  }
  for (int i = first; i < first + n; i++) {
    state.rho[i] = buf[m++];
    state.e[i] = buf[m++];
    for (int c = 0; c < 6; c++) state.s[i][c] = buf[m++];
    state.chi[i] = buf[m++];
    state.damage[i] = buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

int PairSPHSolid::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  const bool rates = comm_mode == COMM_RATES;
  const bool use_sensor = scheme.uses_sensor();
  for (int i = first; i < first + n; i++) {
    if (rates) {
      buf[m++] = state.rate[i][SPHSolidState::RATE_RHO];
      buf[m++] = state.rate[i][SPHSolidState::RATE_E];
      for (int k = 0; k < 9; k++) buf[m++] = vgrad[i][k];
    }
    if (use_sensor)
      for (int k = 0; k < HybridSensor::NSUMS; k++) buf[m++] = sums[i][k];
  }
  return m;
}

void PairSPHSolid::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  const bool rates = comm_mode == COMM_RATES;
  const bool use_sensor = scheme.uses_sensor();
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    if (rates) {
      state.rate[j][SPHSolidState::RATE_RHO] += buf[m++];
      state.rate[j][SPHSolidState::RATE_E] += buf[m++];
      for (int c = 0; c < 9; c++) vgrad[j][c] += buf[m++];
    }
    if (use_sensor)
      for (int c = 0; c < HybridSensor::NSUMS; c++) sums[j][c] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

double PairSPHSolid::memory_usage()
{
  double bytes = 8.0 * nmax * sizeof(double) + 9.0 * nmax * sizeof(double);
  if (sums) bytes += (double) HybridSensor::NSUMS * nmax * sizeof(double);
  if (astress) bytes += 6.0 * nmax * sizeof(double);
  return bytes;
}
