/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOLID: elastic-plastic SPH for LAMMPS.  GPL-2.0, see LICENSE.

   The pairwise contact state of a particle pair (i, j).

   Every scheme of the package is written as one set of pair equations in
   terms of a contact velocity w_ij and a pair stress flux T_ij (a vector):

     dv_i/dt   =  sum_j m_j g_ij T_ij
     drho_i/dt =  sum_j 2 m_j g_ij e_ij . (v_i - w_ij)
     de_i/dt   = -sum_j m_j g_ij (v_i - w_ij) . T_ij
     L_i       =  sum_j 2 (m_j / rho_j) g_ij (w_ij - v_i) (x) e_ij

   with e_ij the unit vector from i to j and grad_i W_ij = g_ij e_ij, g >= 0.
   w and T are symmetric under i <-> j (T flips sign with e), so momentum is
   conserved pair by pair and kinetic + internal energy by the semi-discrete
   equations.  The schemes differ only in (w, T):

     plain SPH:   w = (v_i + v_j)/2,  T = t_i/rho_i^2 + t_j/rho_j^2 - Pi_ij e
     riemann:     w = u*,             T = 2 t* / (rho_i rho_j)
     hybrids:     (1 - chi) plain + chi riemann, chi in [0, 1]

   where t_k = sigma_k e_ij is the traction of particle k on the plane normal
   to e_ij, Pi_ij the Monaghan viscosity (zero without `viscous`) and u*, t*
   the acoustic Riemann solution of the 1d problem along e_ij with the
   longitudinal impedances Z = rho c_L (Parshikov & Medin).
------------------------------------------------------------------------- */

#ifndef SPHSOLID_CONTACT_H
#define SPHSOLID_CONTACT_H

#include "sph_reconstruct.h"

#include <Eigen/Core>

#include <string>

// the pair loop's per-pair helpers are small; make sure the compiler inlines them
#if defined(__GNUC__)
#define SPHSOLID_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define SPHSOLID_ALWAYS_INLINE inline
#endif

namespace SPHSolid {

using Vector3d = Eigen::Vector3d;

// one side of the 1d Riemann problem along e_ij
struct ContactSide {
  Vector3d v;    // velocity
  Vector3d t;    // traction sigma e_ij (stress positive in tension)
  double z;      // acoustic impedance rho c_L
};

struct ContactState {
  Vector3d u;    // contact velocity u*
  Vector3d t;    // contact traction t* on the plane normal to e_ij
};

/* Acoustic (linearised) Riemann solution between a "left" particle i and a
   "right" particle j on the line from i to j.  Across the wave running into i
   t* - t_i = Z_i (u* - v_i); across the wave running into j
   t* - t_j = -Z_j (u* - v_j).  Two equal states give back that state.
   One component at a time (inv_zsum = 1 / (Z_i + Z_j)), so that a loop over
   neighbours vectorises, and as vectors. */
SPHSOLID_ALWAYS_INLINE double contact_velocity(double z_i, double z_j, double inv_zsum, double v_i,
                                               double v_j, double t_i, double t_j)
{
  return (z_i * v_i + z_j * v_j + (t_j - t_i)) * inv_zsum;
}

SPHSOLID_ALWAYS_INLINE double contact_traction(double z_i, double z_j, double inv_zsum, double v_i,
                                               double v_j, double t_i, double t_j)
{
  return (z_j * t_i + z_i * t_j + (z_i * z_j) * (v_j - v_i)) * inv_zsum;
}

inline ContactState riemann_contact_state(const ContactSide &i, const ContactSide &j)
{
  const double inv_zsum = 1.0 / (i.z + j.z);
  ContactState s;
  for (int k = 0; k < 3; ++k) {
    s.u[k] = contact_velocity(i.z, j.z, inv_zsum, i.v[k], j.v[k], i.t[k], j.t[k]);
    s.t[k] = contact_traction(i.z, j.z, inv_zsum, i.v[k], j.v[k], i.t[k], j.t[k]);
  }
  return s;
}

/* Monaghan artificial viscosity Pi_ij (the paper's form): positive only for
   approaching particles, acts as an extra pressure (so it enters T with a
   minus sign).  xi = -h (v_ij . x_ij) / (r^2 + 0.01 h^2). */
inline double monaghan_viscosity(double a, double b, double h, double vij_dot_xij, double r2,
                                 double c_mean, double rho_mean)
{
  if (vij_dot_xij >= 0.0) return 0.0;
  const double xi = -h * vij_dot_xij / (r2 + 0.01 * h * h);
  return (a * c_mean * xi + b * xi * xi) / rho_mean;
}

enum class Scheme { NONE, VISCOUS, RIEMANN, HYBRIDIZED, HYBRID };

// parse a scheme keyword; false if unknown
bool parse_scheme(const std::string &word, Scheme &scheme);
const char *scheme_name(Scheme scheme);

// what one pair knows about its two particles, seen along e_ij
struct PairStates {
  ContactSide i, j;               // velocity, traction sigma e_ij, impedance
  double rho_i, rho_j;            // densities
  double inv_rho_i, inv_rho_j;    // their inverses, so that the loop does not divide
  double c_i, c_j;                // longitudinal sound speeds
  Vector3d e;                     // unit vector from i to j
  double r, h;                    // distance and pair smoothing length
};

struct PairFlux {
  Vector3d w;    // contact velocity
  Vector3d T;    // stress flux, dv_i/dt = sum_j m_j g_ij T
};

/* What the pair equations use: the flux T and the velocities of i and j
   relative to the contact, v_i - w_i and v_j - w_j.  In a continuum both sides
   share w.  A frictionless (slip) contact between two bodies transmits no
   shear: with n the contact normal, each side keeps its own tangential
   velocity, w_k = v_k + ((w - v_k).n) n, and only the normal flux acts,
   T -> (T.n) n.  n is the plane of a flat wall, or the pair line e_ij.
   Momentum stays conserved pair by pair (T is still shared), and so does
   kinetic + internal energy: the work m_i m_j g (v_i - v_j).T equals the
   energy exchanged, m_i m_j g ((v_i - w_i) - (v_j - w_j)).T, because T is
   along n.  (With n != e_ij the pair force is off the line of centres: angular
   momentum is not conserved pair by pair; against a frozen wall it is not
   anyway.)  normal == nullptr: continuum. */
struct PairExchange {
  Vector3d T;       // stress flux
  Vector3d dv_i;    // v_i - w_i
  Vector3d dv_j;    // v_j - w_j
};

SPHSOLID_ALWAYS_INLINE PairExchange pair_exchange(const PairFlux &f, const Vector3d &v_i,
                                                  const Vector3d &v_j, const Vector3d *normal)
{
  if (!normal) return {f.T, v_i - f.w, v_j - f.w};
  const Vector3d &n = *normal;
  return {f.T.dot(n) * n, (v_i - f.w).dot(n) * n, (v_j - f.w).dot(n) * n};
}

struct SchemeSettings {
  Scheme scheme = Scheme::HYBRID;
  double chi = 0.5;                 // fixed blend of `hybridized`
  double av_a = 1.0, av_b = 2.0;    // Monaghan coefficients of `viscous`
  Reconstruction recon;             // of the Riemann part's pair states (`reconstruct`)

  bool uses_sensor() const { return scheme == Scheme::HYBRID; }
  // the scheme has a Riemann part for `reconstruct` to act on
  bool has_riemann_part() const { return scheme != Scheme::NONE && scheme != Scheme::VISCOUS; }
  bool reconstructs() const { return recon.enabled() && has_riemann_part(); }

  // the Riemann fraction of a pair; chi_i, chi_j are the particles' sensor values
  double pair_chi(double chi_i, double chi_j) const
  {
    switch (scheme) {
      case Scheme::NONE:
      case Scheme::VISCOUS:
        return 0.0;
      case Scheme::RIEMANN:
        return 1.0;
      case Scheme::HYBRIDIZED:
        return chi;
      case Scheme::HYBRID:
      default:
        return chi_i > chi_j ? chi_i : chi_j;
    }
  }

  /* (w, T) of the pair for Riemann fraction chi: the part of the scheme that
     differs between schemes; the caller applies the common pair equations.
     tr_i, tr_j: the tractions the Riemann part sees (sph_reconstruct.h: i's and
     j's states extrapolated to the pair midpoint, expressed as tractions with the
     particles' own velocities); by default the particles' own */
  SPHSOLID_ALWAYS_INLINE PairFlux flux(const PairStates &s, double chi) const
  {
    return flux(s, chi, s.i.t, s.j.t);
  }
  SPHSOLID_ALWAYS_INLINE PairFlux flux(const PairStates &s, double chi, const Vector3d &tr_i,
                                       const Vector3d &tr_j) const
  {
    switch (scheme) {
      case Scheme::NONE:
        return flux_of<Scheme::NONE>(s, chi, tr_i, tr_j);
      case Scheme::VISCOUS:
        return flux_of<Scheme::VISCOUS>(s, chi, tr_i, tr_j);
      case Scheme::RIEMANN:
        return flux_of<Scheme::RIEMANN>(s, chi, tr_i, tr_j);
      case Scheme::HYBRIDIZED:
        return flux_of<Scheme::HYBRIDIZED>(s, chi, tr_i, tr_j);
      case Scheme::HYBRID:
      default:
        return flux_of<Scheme::HYBRID>(s, chi, tr_i, tr_j);
    }
  }

  template <Scheme S>
  SPHSOLID_ALWAYS_INLINE PairFlux flux_of(const PairStates &s, double chi, const Vector3d &tr_i,
                                          const Vector3d &tr_j) const
  {
    const double x = riemann_weight<S>(chi);
    const double pi =
        viscosity<S>(s.h, s.r, (s.j.v - s.i.v).dot(s.e), s.c_i, s.c_j, s.rho_i, s.rho_j);
    const double inv_zsum = 1.0 / (s.i.z + s.j.z);
    const double a_i = s.inv_rho_i * s.inv_rho_i, a_j = s.inv_rho_j * s.inv_rho_j;
    const double riemann = 2.0 * s.inv_rho_i * s.inv_rho_j;
    PairFlux f;
    for (int k = 0; k < 3; ++k) {
      const FluxComponent c =
          flux_component<S>(x, a_i, a_j, pi, s.i.z, s.j.z, inv_zsum, riemann, s.i.v[k], s.j.v[k],
                            s.i.t[k], s.j.t[k], s.e[k], tr_i[k], tr_j[k]);
      f.w[k] = c.w;
      f.T[k] = c.T;
    }
    return f;
  }

  /* The same in pieces, for a loop over neighbours that vectorises: scalars in
     and out by value (a loop under `omp simd` must not take the address of its
     locals).  Scheme S is a template argument so that a scheme computes only
     its own parts. */

  // the weight of the Riemann solution in the pair, chi the pair's blend coefficient
  template <Scheme S> static SPHSOLID_ALWAYS_INLINE double riemann_weight(double chi)
  {
    if (S == Scheme::NONE || S == Scheme::VISCOUS) return 0.0;
    return S == Scheme::RIEMANN ? 1.0 : chi;
  }

  // Monaghan's Pi_ij for scheme viscous (0 otherwise); vji_dot_e = (v_j - v_i) . e_ij
  template <Scheme S>
  SPHSOLID_ALWAYS_INLINE double viscosity(double h, double r, double vji_dot_e, double c_i,
                                          double c_j, double rho_i, double rho_j) const
  {
    if (S != Scheme::VISCOUS) return 0.0;
    // v_ij . x_ij with v_ij = v_i - v_j and x_ij = x_i - x_j = -r e
    return monaghan_viscosity(av_a, av_b, h, vji_dot_e * r, r * r, 0.5 * (c_i + c_j),
                              0.5 * (rho_i + rho_j));
  }

  struct FluxComponent {
    double w, T;
  };

  /* one component of (w, T) from the components of v, t and e: x the Riemann
     weight, a = 1 / rho^2, pi the viscosity, z the impedances, inv_zsum =
     1 / (z_i + z_j), riemann = 2 / (rho_i rho_j); tr the tractions of the
     Riemann part (reconstructed, or t itself) */
  template <Scheme S>
  static SPHSOLID_ALWAYS_INLINE FluxComponent flux_component(double x, double a_i, double a_j,
                                                             double pi, double z_i, double z_j,
                                                             double inv_zsum, double riemann,
                                                             double v_i, double v_j, double t_i,
                                                             double t_j, double e, double tr_i,
                                                             double tr_j)
  {
    double w = 0.0, T = 0.0;
    if (S != Scheme::RIEMANN) {
      const double plain = 1.0 - x;
      w = plain * 0.5 * (v_i + v_j);
      T = plain * (a_i * t_i + a_j * t_j - (S == Scheme::VISCOUS ? pi * e : 0.0));
    }
    if (S != Scheme::NONE && S != Scheme::VISCOUS) {
      w += x * contact_velocity(z_i, z_j, inv_zsum, v_i, v_j, tr_i, tr_j);
      T += x * riemann * contact_traction(z_i, z_j, inv_zsum, v_i, v_j, tr_i, tr_j);
    }
    return {w, T};
  }

  template <Scheme S>
  static SPHSOLID_ALWAYS_INLINE FluxComponent flux_component(double x, double a_i, double a_j,
                                                             double pi, double z_i, double z_j,
                                                             double inv_zsum, double riemann,
                                                             double v_i, double v_j, double t_i,
                                                             double t_j, double e)
  {
    return flux_component<S>(x, a_i, a_j, pi, z_i, z_j, inv_zsum, riemann, v_i, v_j, t_i, t_j, e,
                             t_i, t_j);
  }
};

}    // namespace SPHSolid

#endif
