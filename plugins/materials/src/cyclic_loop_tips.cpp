#include <chord_materials/cyclic_loop_tips.hpp>

namespace chord::materials {

double stabilised_tip(const PiecewiseCubicCurve& radii, double x) {
  const double H = radii.line_slope(), L = radii.line_start();
  const double c = radii.value(L) - H * L;
  if (!(x > 0.0)) return radii.value(0.0);
  double tip = c + H * x;
  double sign = 2.0;
  for (double e = 2.0 * x; e < L; e += 2.0 * x, sign = -sign)
    tip += sign * (radii.value(e) - c - H * e);
  return tip;
}

PiecewiseCubicCurve radii_from_loop_tips(const std::vector<CurvePoint>& tip_points) {
  const PiecewiseCubicCurve tips(tip_points);
  const std::size_t n = tip_points.size();
  if (n < 3) return tips;  // a straight line: its tips are itself
  const double H = tips.line_slope(), L = tips.line_start();
  const double c = tips.value(L) - H * L;
  std::vector<CurvePoint> radii(n);
  radii[0] = {0.0, tips.value(0.0), {}};
  for (std::size_t i = 1; i < n; ++i) {
    const double z = 2.0 * tip_points[i].x;
    radii[i] = {z, i + 2 >= n ? c + H * z : tips.value(z), {}};
  }
  const std::size_t m = n - 3;  // unknowns: radii at 2 x_i, i = 1 .. n-3
  auto residual = [&](const std::vector<CurvePoint>& r) {
    const PiecewiseCubicCurve curve(r);
    std::vector<double> f(m);
    for (std::size_t i = 0; i < m; ++i)
      f[i] = stabilised_tip(curve, tip_points[i + 1].x) - tip_points[i + 1].y;
    return f;
  };
  const double scale = std::abs(tips.value(0.0));
  for (int iteration = 0; iteration < 50; ++iteration) {
    const std::vector<double> f = residual(radii);
    double norm = 0.0;
    for (double v : f) norm = std::max(norm, std::abs(v));
    if (norm <= 1e-11 * scale) {
      PiecewiseCubicCurve curve(radii);
      if (!curve.non_decreasing()) break;
      return curve;
    }
    // Jacobian by forward differences, then Gaussian elimination with partial pivoting.
    std::vector<std::vector<double>> J(m, std::vector<double>(m + 1));
    for (std::size_t j = 0; j < m; ++j) {
      std::vector<CurvePoint> p = radii;
      const double h = 1e-7 * scale;
      p[j + 1].y += h;
      const std::vector<double> fj = residual(p);
      for (std::size_t i = 0; i < m; ++i) J[i][j] = (fj[i] - f[i]) / h;
    }
    for (std::size_t i = 0; i < m; ++i) J[i][m] = -f[i];
    for (std::size_t k = 0; k < m; ++k) {
      std::size_t piv = k;
      for (std::size_t i = k + 1; i < m; ++i)
        if (std::abs(J[i][k]) > std::abs(J[piv][k])) piv = i;
      std::swap(J[k], J[piv]);
      if (J[k][k] == 0.0) throw std::invalid_argument("no radii give these loop tips");
      for (std::size_t i = k + 1; i < m; ++i) {
        const double q = J[i][k] / J[k][k];
        for (std::size_t j = k; j <= m; ++j) J[i][j] -= q * J[k][j];
      }
    }
    for (std::size_t k = m; k-- > 0;) {
      double s = J[k][m];
      for (std::size_t j = k + 1; j < m; ++j) s -= J[k][j] * J[j][m];
      J[k][m] = s / J[k][k];
    }
    for (std::size_t j = 0; j < m; ++j) radii[j + 1].y += J[j][m];
  }
  throw std::invalid_argument(
      "no non-decreasing surface radii give stabilised loop tips on this cyclic curve (give "
      "it as radii with cyclic_curve: radii, or smooth the points)");
}

}  // namespace chord::materials
