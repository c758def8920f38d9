/* -*- c++ -*- ----------------------------------------------------------
   SPH-SOLID: elastic-plastic SPH for LAMMPS.  GPL-2.0, see LICENSE.

   The discontinuity sensor of the `hybrid` scheme.

   The paper's beta compares second and first differences of the solution,
   beta ~ |(a_{i+1} - a_i) - (a_i - a_{i-1})| / (|a_{i+1} - a_i| + |a_i - a_{i-1}|),
   which is 0 on a linear profile and 1 next to a jump.  Particles are not
   ordered along a line, so the neighbour sums take the place of the index:

     beta_i = sum_f | sum_j w_ij (a_j - a_i)_f |  /  ( sum_f sum_j w_ij |a_j - a_i|_f + eps_i )

   with w_ij = (m_j / rho_j) W_ij and the fields f the velocity components
   (scaled by the impedance Z_i = rho_i c_i to stress units) and the six
   Cauchy stress components.  For a linear field on a symmetric neighbourhood
   the numerator cancels (it is the kernel-weighted Laplacian, a second
   difference), whereas next to a jump only one side differs and beta -> 1.
   eps_i = 1e-6 rho_i c_i^2 keeps beta = 0 in uniform states instead of
   amplifying round-off.

   On a one-sided neighbourhood (a free surface) a linear field does not
   cancel: sum_j w_ij (a_j - a_i) = G . m1_i with m1_i = sum_j w_ij x_ij the
   first moment, and the surface particles of a bent plate saw beta ~ 1.  So
   the numerator of each field is the residual of the weighted least-squares
   linear fit instead,

     | sum_j w_ij (a_j - a_i)_f - G_f . m1_i |,  G_f = M_i^-1 sum_j w_ij (a_j - a_i)_f x_ij,

   M_i = sum_j w_ij x_ij x_ij^T (+ 1e-6 trace M_i on the diagonal, for 2d and
   degenerate neighbourhoods): 0 for every linear field on any neighbourhood,
   unchanged where m1_i = 0 (a full lattice neighbourhood).  This costs 36 more
   sums per particle (moments and gradient moments, x_ij = x_j - x_i).  beta is
   clamped to [0, 1].

   chi_i = clamp((beta_i - beta_0) / (1 - beta_0), 0, 1): beta_0 = 0.2 ignores
   the mild curvature of smooth waves and round-off-level ringing on plateaus.
   Both constants were chosen on the Riemann example (res 200, gaussian): with
   beta_0 = 0 fronts are 12 spacings wide, with 0.2 about 8-9, overshoot stays
   below 0.1%; eps = 1e-4 rho c^2 instead lets 8% overshoot through.  The pair uses chi_ij = max(chi_i, chi_j)
   so that it is symmetric and momentum stays conserved.
------------------------------------------------------------------------- */

#ifndef SPHSOLID_HYBRID_SENSOR_H
#define SPHSOLID_HYBRID_SENSOR_H

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace SPHSolid {

struct HybridSensor {
  // per-particle accumulator layout: the field sums sum_j w_ij (a_j - a_i)_f of
  // the 9 fields f (3 velocity, 6 stress), the sums of |differences|, the first
  // and second moments sum_j w_ij x_ij, sum_j w_ij x_ij x_ij^T (xx yy zz xy xz yz)
  // of x_ij = x_j - x_i, and the gradient moments sum_j w_ij (a_j - a_i)_f x_ij
  enum {
    VEL_NUM = 0,
    STRESS_NUM = 3,
    VEL_DEN = 9,
    STRESS_DEN = 10,
    MOMENT1 = 11,
    MOMENT2 = 14,
    GRADIENT = 20,
    NSUMS = 47
  };
  static constexpr int NFIELDS = 9;    // field f has its sum at index f

  static constexpr double FLOOR = 1.0e-6;         // eps_i / (rho c^2)
  static constexpr double REGULARISE = 1.0e-6;    // of trace(M) added to M's diagonal
  double beta0 = 0.2;                             // sensor threshold

 private:
  // one side of a pair: field differences a (times sign), displacement dx (times sign)
  static void add_side(double *s, double w, double sign, const double *a, double abs_v,
                       double abs_s, const Eigen::Vector3d &dx)
  {
    const double ws = sign * w;
    for (int f = 0; f < NFIELDS; ++f) s[f] += ws * a[f];
    s[VEL_DEN] += w * abs_v;
    s[STRESS_DEN] += w * abs_s;
    for (int d = 0; d < 3; ++d) s[MOMENT1 + d] += ws * dx[d];
    s[MOMENT2 + 0] += w * dx[0] * dx[0];
    s[MOMENT2 + 1] += w * dx[1] * dx[1];
    s[MOMENT2 + 2] += w * dx[2] * dx[2];
    s[MOMENT2 + 3] += w * dx[0] * dx[1];
    s[MOMENT2 + 4] += w * dx[0] * dx[2];
    s[MOMENT2 + 5] += w * dx[1] * dx[2];
    // (sign a) (sign dx) = a dx: the gradient moments have the same sign on both sides
    for (int f = 0; f < NFIELDS; ++f)
      for (int d = 0; d < 3; ++d) s[GRADIENT + 3 * f + d] += w * a[f] * dx[d];
  }

  static void differences(const Eigen::Vector3d &dv, const double *dsigma, double *a, double &abs_v,
                          double &abs_s)
  {
    abs_v = abs_s = 0.0;
    for (int c = 0; c < 3; ++c) {
      a[c] = dv[c];
      abs_v += std::fabs(dv[c]);
    }
    for (int c = 0; c < 6; ++c) {
      a[3 + c] = dsigma[c];
      abs_s += std::fabs(dsigma[c]);
    }
  }

 public:
  /* add the contribution of a neighbour j with weight w, field differences
     dv = v_j - v_i and dsigma = sigma_j - sigma_i (Voigt: xx yy zz xy xz yz)
     and displacement dx = x_j - x_i */
  static void accumulate(double *sums, double w, const Eigen::Vector3d &dv, const double *dsigma,
                         const Eigen::Vector3d &dx)
  {
    double a[NFIELDS], abs_v, abs_s;
    differences(dv, dsigma, a, abs_v, abs_s);
    add_side(sums, w, 1.0, a, abs_v, abs_s, dx);
  }

  // accumulate() with all differences and the displacement negated (the j side of a pair)
  static void accumulate_reversed(double *sums, double w, const Eigen::Vector3d &dv,
                                  const double *dsigma, const Eigen::Vector3d &dx)
  {
    double a[NFIELDS], abs_v, abs_s;
    differences(dv, dsigma, a, abs_v, abs_s);
    add_side(sums, w, -1.0, a, abs_v, abs_s, dx);
  }

  /* both sides of a pair at once: i gets weight wi, the differences and dx =
     x_j - x_i, j (if sj is not null) weight wj and the negated ones */
  static void accumulate_pair(double *si, double wi, double *sj, double wj,
                              const Eigen::Vector3d &dv, const double *dsigma,
                              const Eigen::Vector3d &dx)
  {
    double a[NFIELDS], abs_v, abs_s;
    differences(dv, dsigma, a, abs_v, abs_s);
    add_side(si, wi, 1.0, a, abs_v, abs_s, dx);
    if (sj) add_side(sj, wj, -1.0, a, abs_v, abs_s, dx);
  }

  /* beta_i in [0, 1] from the sums of one particle with impedance z and modulus
     rho c^2.  The numerator of field f is the residual of the weighted
     least-squares linear fit, |sum_j w (a_j - a_i)_f - G_f . m1| with m1 the
     first moment and G_f = M^-1 sum_j w (a_j - a_i)_f x_ij the fitted gradient
     (M the second moment): G_f . m1 = q_f . (M^-1 m1), what a linear field
     leaves in the sum on a one-sided (free-surface) neighbourhood */
  static double beta(const double *sums, double z, double rho_c2)
  {
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();    // M^-1 m1
    const double trace = sums[MOMENT2] + sums[MOMENT2 + 1] + sums[MOMENT2 + 2];
    if (trace > 0.0) {
      Eigen::Matrix3d m;
      m << sums[MOMENT2], sums[MOMENT2 + 3], sums[MOMENT2 + 4], sums[MOMENT2 + 3],
          sums[MOMENT2 + 1], sums[MOMENT2 + 5], sums[MOMENT2 + 4], sums[MOMENT2 + 5],
          sums[MOMENT2 + 2];
      m.diagonal().array() += REGULARISE * trace;
      const Eigen::Vector3d m1(sums[MOMENT1], sums[MOMENT1 + 1], sums[MOMENT1 + 2]);
      shift = m.inverse() * m1;
    }
    double num = 0.0;
    for (int f = 0; f < NFIELDS; ++f) {
      const double *q = sums + GRADIENT + 3 * f;
      const double residual =
          std::fabs(sums[f] - (q[0] * shift[0] + q[1] * shift[1] + q[2] * shift[2]));
      num += f < 3 ? z * residual : residual;
    }
    const double den = z * sums[VEL_DEN] + sums[STRESS_DEN] + FLOOR * rho_c2;
    return std::min(1.0, num / den);
  }

  // the blend coefficient chi_i from beta_i
  double chi(double beta_i) const
  {
    if (beta0 >= 1.0) return 0.0;
    return std::clamp((beta_i - beta0) / (1.0 - beta0), 0.0, 1.0);
  }
};

}    // namespace SPHSolid

#endif
