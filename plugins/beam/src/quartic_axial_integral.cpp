/// \file quartic_axial_integral.cpp
/// The integrand of the axial displacement along a quartic (thesis eq. 2.19) at Simpson's
/// 401 points, and their sum. The values are taken in a loop compiled for each vector width
/// (AVX-512, AVX2, the x86-64 baseline: GCC's target_clones, chosen when the library loads)
/// and without contraction into fused multiply-adds (-ffp-contract=off, CMakeLists.txt):
/// every width does each point's IEEE operations in the formula's order, so every machine
/// gets the same bits. The split of a quartic and its refinement indicator ask for a few
/// such integrals each.

#include <chord_beam/quartic2d_subdivision.hpp>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CHORD_VECTOR_WIDTHS __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define CHORD_VECTOR_WIDTHS
#endif

namespace chord::beam {

CHORD_VECTOR_WIDTHS
void axial_integrand_2d(double a, double h, double L, double eps, const QuarticSlope2d& v,
                        const QuarticSlope2d& v0, double* values, int points) {
  const QuarticSlope2d s = v, s0 = v0;  // local: no aliasing with the values
  for (int k = 0; k < points; ++k) {
    const double xi = (a + h * k) / L, dv = s.at(xi), dv0 = s0.at(xi);
    values[k] = eps - 0.5 * dv * dv - dv * dv0;
  }
}

CHORD_VECTOR_WIDTHS
void axial_integrand_3d(double a, double h, double L, double eps, const QuarticSlope2d& v,
                        const QuarticSlope2d& v0, const QuarticSlope2d& w, const QuarticSlope2d& w0,
                        double* values, int points) {
  const QuarticSlope2d sv = v, sv0 = v0, sw = w, sw0 = w0;
  for (int k = 0; k < points; ++k) {
    const double xi = (a + h * k) / L;
    const double dv = sv.at(xi), dv0 = sv0.at(xi), dw = sw.at(xi), dw0 = sw0.at(xi);
    values[k] = eps - 0.5 * (dv * dv + dw * dw) - (dv * dv0 + dw * dw0);
  }
}

double simpson_sum(const double* values, double h) {
  double sum = 0.0;
  for (int k = 0; k <= kSimpsonIntervals; ++k)
    sum += values[k] * (k == 0 || k == kSimpsonIntervals ? 1.0 : (k % 2 ? 4.0 : 2.0));
  return sum * h / 3.0;
}

}  // namespace chord::beam
