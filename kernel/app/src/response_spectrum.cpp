/// \file response_spectrum.cpp
#include <algorithm>
#include <chord/app/response_spectrum.hpp>
#include <chord/params.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace chord {

double peak_ground_acceleration(const Curve& ground, double until) {
  double peak = 0.0;
  for (std::size_t i = 0; i < ground.size(); ++i)
    if (until <= 0.0 || ground.times()[i] <= until)
      peak = std::max(peak, std::abs(ground.values()[i]));
  return peak;
}

std::unique_ptr<TimeIntegrator> default_integrator(const Registry& registry, const SourceMark& mark,
                                                   const std::string& entity) {
  const RegistryEntry* e = registry.default_of(PluginKind::integrator);
  if (!e)
    throw InputError(mark, entity,
                     "spectral accelerations need a time integrator, and no integrator plugin "
                     "declares itself the default");
  const ParamSet params =
      validate(e->schema(), "integrator '" + e->name + "'", Value::map({}, mark));
  return std::get<IntegratorFactory>(e->factory)(params);
}

double spectral_acceleration(const Curve& ground, double period, double damping,
                             TimeIntegrator& integrator, double until) {
  if (ground.size() < 2) throw std::invalid_argument("a spectral acceleration needs a record");
  if (!(period > 0.0)) throw std::invalid_argument("the period must be > 0");
  const double omega = 2.0 * std::numbers::pi / period, c = 2.0 * damping * omega,
               k = omega * omega;
  const double end = until > 0.0 ? std::min(until, ground.end()) : ground.end();
  // Unit mass, at rest: the relative acceleration starts at −a_g.
  Vector u = Vector::Zero(1), v = Vector::Zero(1),
         a = Vector::Constant(1, -ground.value(ground.start()));
  Vector du(1), v1(1), a1(1);
  double peak = 0.0;
  const std::vector<double>& times = ground.times();
  for (std::size_t i = 1; i < times.size() && times[i - 1] < end; ++i) {
    const double t1 = std::min(times[i], end);
    const int n = std::max(1, static_cast<int>(std::ceil((t1 - times[i - 1]) / (period / 100.0))));
    const double h = (t1 - times[i - 1]) / n;
    for (int s = 1; s <= n; ++s) {
      const double t0 = times[i - 1] + (s - 1) * h;
      const double t_next = s == n ? t1 : times[i - 1] + s * h;
      integrator.start_step(h, u, v, a);
      const ResidualWeights w = integrator.weights();
      // The step's residual R(Δu) = P − F, as the analyses form it (newton_iteration.cpp):
      // load at the weighted time, each force family weighted on its new and old values.
      const double p0 = -ground.value(t0), p1 = -ground.value(t_next);
      const double load = p0 + w.load_time * (p1 - p0);
      auto residual = [&](double x) {
        du[0] = x;
        integrator.kinematics(du, v1, a1);
        return load - (w.internal_new * k * (u[0] + x) + w.internal_old * k * u[0] +
                       w.damping_new * c * v1[0] + w.damping_old * c * v[0] +
                       w.inertia_new * a1[0] + w.inertia_old * a[0]);
      };
      // R is affine in Δu: one secant through Δu = 0 and 1 is its root.
      const double r0 = residual(0.0), r1 = residual(1.0);
      const double x = r0 / (r0 - r1);
      residual(x);
      u[0] += x;
      v = v1;
      a = a1;
      peak = std::max(peak, std::abs(u[0]));
    }
  }
  return k * peak;
}

}  // namespace chord
