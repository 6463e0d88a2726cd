// Unit tests of the time integrators (plugins/newmark, plugins/hht, plugins/generalized_alpha):
// schemas and factories, the affine kinematics and effective-stiffness factors, and their
// behaviour in a small linear multi-DOF time-stepping loop that uses the weights and factors
// exactly as the kernel's dynamic driver does:
//
//   R = P(t_n + load_time·Δt) − Σ_family [w_new·F(n+1) + w_old·F(n)],
//   K_eff = stiffness·K + damping·C + mass·M,  Newton: K_eff δu = R.
//
// Verification data (docs/verification.md, thesis 6.5.1): cantilever L = 3 m, 0.1 × 0.1 m,
// E = 210 GPa, tip mass 1000 kg, P = P′ sin(10 t), Δt = 0.009 s, dashpot c = 1394 (5 %).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chord/errors.hpp>
#include <chord/params.hpp>
#include <chord/value.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <chord_generalized_alpha/generalized_alpha.hpp>
#include <chord_hht/hht.hpp>
#include <chord_newmark/newmark.hpp>

namespace {

using chord::EffectiveFactors;
using chord::Matrix;
using chord::ResidualWeights;
using chord::TimeIntegrator;
using chord::Vector;
using namespace chord::dynamics;

constexpr double pi = std::numbers::pi;

// ------------------------------------------------------------------- the stepping loop

struct LinearSystem {
  Matrix M, C, K;
  std::function<Vector(double)> load;  ///< P(t)
};

struct State {
  Vector u, v, a;
  double t = 0.0;
};

LinearSystem free_system(Matrix M, Matrix C, Matrix K) {
  const Eigen::Index n = K.rows();
  return {std::move(M), std::move(C), std::move(K), [n](double) { return Vector(Vector::Zero(n)); }};
}

/// Start from u0, v0 with the acceleration in equilibrium: M a0 = P(t0) − C v0 − K u0.
State initial_state(const LinearSystem& s, Vector u0, Vector v0, double t0 = 0.0) {
  State st;
  st.a = s.M.lu().solve(s.load(t0) - s.C * v0 - s.K * u0);
  st.u = std::move(u0);
  st.v = std::move(v0);
  st.t = t0;
  return st;
}

/// One step as the driver does it; returns the number of Newton corrections.
int step(TimeIntegrator& integrator, const LinearSystem& s, State& st, double dt) {
  integrator.start_step(dt, st.u, st.v, st.a);
  const ResidualWeights w = integrator.weights();
  const EffectiveFactors f = integrator.factors();
  const Vector Fi_old = s.K * st.u, Fd_old = s.C * st.v, Fm_old = s.M * st.a;
  const Vector P = s.load(st.t + w.load_time * dt);
  const Matrix K_eff = f.stiffness * s.K + f.damping * s.C + f.mass * s.M;
  const Eigen::PartialPivLU<Matrix> lu(K_eff);
  Vector du = Vector::Zero(st.u.size()), v, a;
  int corrections = 0;
  for (; corrections < 8; ++corrections) {
    integrator.kinematics(du, v, a);
    const Vector R = P - (w.internal_new * (s.K * (st.u + du)) + w.internal_old * Fi_old +
                          w.damping_new * (s.C * v) + w.damping_old * Fd_old +
                          w.inertia_new * (s.M * a) + w.inertia_old * Fm_old);
    const Vector ddu = lu.solve(R);
    du += ddu;
    if (ddu.norm() <= 1e-15 * (du.norm() + st.u.norm()) + 1e-300) break;
  }
  integrator.kinematics(du, v, a);
  st.u += du;
  st.v = v;
  st.a = a;
  st.t += dt;
  return corrections;
}

double energy(const LinearSystem& s, const State& st) {
  return 0.5 * st.v.dot(s.M * st.v) + 0.5 * st.u.dot(s.K * st.u);
}

/// A symmetric positive definite coupled system with M = I and K = Q diag(ω²) Qᵀ.
Matrix rotation_2x2(double angle) {
  Matrix Q(2, 2);
  Q << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return Q;
}

/// SDOF free vibration, exact: u(0) = u0, v(0) = 0, frequency ω, damping ratio ξ < 1.
std::pair<double, double> sdof_exact(double omega, double xi, double u0, double t) {
  const double wd = omega * std::sqrt(1.0 - xi * xi);
  const double e = std::exp(-xi * omega * t);
  const double B = xi * omega * u0 / wd;
  const double u = e * (u0 * std::cos(wd * t) + B * std::sin(wd * t));
  const double v = e * (-xi * omega * (u0 * std::cos(wd * t) + B * std::sin(wd * t)) +
                        (-u0 * wd * std::sin(wd * t) + B * wd * std::cos(wd * t)));
  return {u, v};
}

/// (name, factory) of one integrator for the parametrised checks.
struct Scheme {
  std::string name;
  std::function<std::unique_ptr<TimeIntegrator>()> make;
};

std::vector<Scheme> schemes() {
  return {{"newmark(0.25,0.5)", [] { return std::make_unique<Newmark>(0.25, 0.5); }},
          {"hht(-0.1)", [] { return std::make_unique<HilberHughesTaylor>(-0.1); }},
          {"hht(-0.3)", [] { return std::make_unique<HilberHughesTaylor>(-0.3); }},
          {"generalized_alpha(0.8)",
           [] { return std::make_unique<GeneralizedAlpha>(generalized_alpha_parameters(0.8)); }},
          {"generalized_alpha(0)",
           [] { return std::make_unique<GeneralizedAlpha>(generalized_alpha_parameters(0.0)); }}};
}

// ----------------------------------------------------------------------- parameters

chord::SourceMark here() { return {"test.yaml", 30, 5}; }
chord::Value num(const std::string& text) { return chord::Value::scalar(text, here()); }
chord::ParamSet params(const chord::ParamSchema& schema,
                       std::vector<std::pair<std::string, chord::Value>> entries) {
  return chord::validate(schema, "integrator", chord::Value::map(std::move(entries), here()));
}

TEST(NewmarkIntegrator, DefaultsAndFactors) {
  auto integ = make_newmark(params(newmark_schema(), {}));
  auto* nm = dynamic_cast<Newmark*>(integ.get());
  ASSERT_NE(nm, nullptr);
  EXPECT_EQ(nm->beta(), 0.25);
  EXPECT_EQ(nm->gamma(), 0.5);
  const Vector z = Vector::Zero(2);
  integ->start_step(0.01, z, z, z);
  const EffectiveFactors f = integ->factors();
  EXPECT_DOUBLE_EQ(f.stiffness, 1.0);
  EXPECT_DOUBLE_EQ(f.damping, 0.5 / (0.25 * 0.01));  // γ/(βΔt), eq. 6.6
  EXPECT_DOUBLE_EQ(f.mass, 1.0 / (0.25 * 1e-4));     // 1/(βΔt²), eq. 6.4
  const ResidualWeights w = integ->weights();
  EXPECT_EQ(w.internal_new, 1.0);
  EXPECT_EQ(w.internal_old, 0.0);
  EXPECT_EQ(w.damping_old, 0.0);
  EXPECT_EQ(w.inertia_old, 0.0);
  EXPECT_EQ(w.load_time, 1.0);
}

TEST(NewmarkIntegrator, RejectsBadParameters) {
  EXPECT_THROW(make_newmark(params(newmark_schema(), {{"beta", num("0")}})), chord::InputError);
  EXPECT_THROW(params(newmark_schema(), {{"beta", num("-0.1")}}), chord::InputError);
  EXPECT_THROW(params(newmark_schema(), {{"gamma", num("0.4")}}), chord::InputError);
  EXPECT_THROW(params(newmark_schema(), {{"betta", num("0.25")}}), chord::InputError);
  // Linear acceleration (conditionally stable) is accepted.
  EXPECT_NO_THROW(make_newmark(params(newmark_schema(), {{"beta", num("0.1666667")}})));
}

TEST(HhtIntegrator, DefaultsFollowAlpha) {
  auto integ = make_hht(params(hht_schema(), {}));
  auto* h = dynamic_cast<HilberHughesTaylor*>(integ.get());
  ASSERT_NE(h, nullptr);
  EXPECT_DOUBLE_EQ(h->alpha(), -0.05);
  EXPECT_DOUBLE_EQ(h->beta(), 1.05 * 1.05 / 4.0);
  EXPECT_DOUBLE_EQ(h->gamma(), 0.55);
  const ResidualWeights w = integ->weights();
  EXPECT_DOUBLE_EQ(w.internal_new, 0.95);
  EXPECT_DOUBLE_EQ(w.internal_old, 0.05);
  EXPECT_DOUBLE_EQ(w.damping_new, 0.95);
  EXPECT_DOUBLE_EQ(w.damping_old, 0.05);
  EXPECT_DOUBLE_EQ(w.inertia_new, 1.0);
  EXPECT_DOUBLE_EQ(w.inertia_old, 0.0);
  EXPECT_DOUBLE_EQ(w.load_time, 0.95);
  const Vector z = Vector::Zero(1);
  integ->start_step(0.02, z, z, z);
  const EffectiveFactors f = integ->factors();
  EXPECT_DOUBLE_EQ(f.stiffness, 0.95);
  EXPECT_DOUBLE_EQ(f.damping, 0.95 * 0.55 / (h->beta() * 0.02));
  EXPECT_DOUBLE_EQ(f.mass, 1.0 / (h->beta() * 0.02 * 0.02));

  auto over = make_hht(params(hht_schema(), {{"alpha", num("-0.1")}, {"beta", num("0.3")},
                                            {"gamma", num("0.6")}}));
  EXPECT_DOUBLE_EQ(dynamic_cast<HilberHughesTaylor&>(*over).beta(), 0.3);
  EXPECT_DOUBLE_EQ(dynamic_cast<HilberHughesTaylor&>(*over).gamma(), 0.6);
  EXPECT_THROW(params(hht_schema(), {{"alpha", num("0.1")}}), chord::InputError);
  EXPECT_THROW(params(hht_schema(), {{"alpha", num("-0.4")}}), chord::InputError);
}

TEST(GeneralizedAlphaIntegrator, ChungHulbertParameters) {
  auto integ = make_generalized_alpha(params(generalized_alpha_schema(), {}));
  auto* g = dynamic_cast<GeneralizedAlpha*>(integ.get());
  ASSERT_NE(g, nullptr);
  const double am = 0.6 / 1.8, af = 0.8 / 1.8;  // ρ∞ = 0.8
  EXPECT_DOUBLE_EQ(g->alpha_m(), am);
  EXPECT_DOUBLE_EQ(g->alpha_f(), af);
  EXPECT_DOUBLE_EQ(g->gamma(), 0.5 - am + af);
  EXPECT_DOUBLE_EQ(g->beta(), 0.25 * (1 - am + af) * (1 - am + af));
  const ResidualWeights w = integ->weights();
  EXPECT_DOUBLE_EQ(w.inertia_new, 1 - am);
  EXPECT_DOUBLE_EQ(w.inertia_old, am);
  EXPECT_DOUBLE_EQ(w.internal_new, 1 - af);
  EXPECT_DOUBLE_EQ(w.internal_old, af);
  EXPECT_DOUBLE_EQ(w.damping_new, 1 - af);
  EXPECT_DOUBLE_EQ(w.damping_old, af);
  EXPECT_DOUBLE_EQ(w.load_time, 1 - af);
  const Vector z = Vector::Zero(1);
  integ->start_step(0.1, z, z, z);
  const EffectiveFactors f = integ->factors();
  EXPECT_DOUBLE_EQ(f.stiffness, 1 - af);
  EXPECT_DOUBLE_EQ(f.damping, (1 - af) * g->gamma() / (g->beta() * 0.1));
  EXPECT_DOUBLE_EQ(f.mass, (1 - am) / (g->beta() * 0.01));

  // ρ∞ = 1: αm = αf = ½, β = ¼, γ = ½.
  const GeneralizedAlphaParameters one = generalized_alpha_parameters(1.0);
  EXPECT_DOUBLE_EQ(one.alpha_m, 0.5);
  EXPECT_DOUBLE_EQ(one.alpha_f, 0.5);
  EXPECT_DOUBLE_EQ(one.beta, 0.25);
  EXPECT_DOUBLE_EQ(one.gamma, 0.5);

  auto over = make_generalized_alpha(
      params(generalized_alpha_schema(), {{"alpha_m", num("0")}, {"alpha_f", num("0.1")}}));
  EXPECT_DOUBLE_EQ(dynamic_cast<GeneralizedAlpha&>(*over).alpha_m(), 0.0);  // = HHT α = −0.1
  EXPECT_DOUBLE_EQ(dynamic_cast<GeneralizedAlpha&>(*over).gamma(), 0.6);
  EXPECT_THROW(make_generalized_alpha(params(generalized_alpha_schema(),
                                             {{"alpha_m", num("0.4")}, {"alpha_f", num("0.2")}})),
               chord::InputError);
  EXPECT_THROW(params(generalized_alpha_schema(), {{"rho_inf", num("1.2")}}), chord::InputError);
}

TEST(IntegratorFamily, KinematicsAreAffineWithTheFactorSlopes) {
  // ∂v/∂Δu = factors.damping / w.damping_new and ∂a/∂Δu = factors.mass / w.inertia_new, so
  // K_eff is the exact derivative of −R; at Δu = 0 the map gives Newmark's predictor.
  for (const Scheme& sc : schemes()) {
    SCOPED_TRACE(sc.name);
    auto integ = sc.make();
    const Vector u0 = Vector::Random(4), v0 = Vector::Random(4), a0 = Vector::Random(4);
    const double dt = 0.037;
    integ->start_step(dt, u0, v0, a0);
    const auto& nf = dynamic_cast<const NewmarkFamily&>(*integ);
    const double b = nf.beta(), g = nf.gamma();
    Vector v, a, v1, a1;
    integ->kinematics(Vector::Zero(4), v, a);
    EXPECT_LE((a - (-v0 / (b * dt) - (0.5 / b - 1) * a0)).norm(), 1e-12 * a.norm());
    EXPECT_LE((v - (v0 + dt * ((1 - g) * a0 + g * a))).norm(), 1e-12 * v.norm());
    const Vector du = Vector::Random(4) * 1e-3;
    integ->kinematics(du, v1, a1);
    const EffectiveFactors f = integ->factors();
    const ResidualWeights w = integ->weights();
    EXPECT_LE((v1 - v - f.damping / w.damping_new * du).norm(), 1e-10 * v1.norm());
    EXPECT_LE((a1 - a - f.mass / w.inertia_new * du).norm(), 1e-10 * a1.norm());
    EXPECT_DOUBLE_EQ(f.stiffness, w.internal_new);
    // Equilibrium is a convex combination: weights of each family sum to 1.
    EXPECT_DOUBLE_EQ(w.internal_new + w.internal_old, 1.0);
    EXPECT_DOUBLE_EQ(w.damping_new + w.damping_old, 1.0);
    EXPECT_DOUBLE_EQ(w.inertia_new + w.inertia_old, 1.0);
  }
}

TEST(IntegratorFamily, OneNewtonCorrectionSolvesALinearStep) {
  Matrix M(3, 3), C(3, 3), K(3, 3);
  M << 2, 0.1, 0, 0.1, 1, 0, 0, 0, 3;
  K << 400, -200, 0, -200, 400, -200, 0, -200, 200;
  C = 0.02 * K + 0.1 * M;
  LinearSystem s{M, C, K, [](double t) { return Vector(Vector::Constant(3, std::sin(3 * t))); }};
  for (const Scheme& sc : schemes()) {
    SCOPED_TRACE(sc.name);
    auto integ = sc.make();
    State st = initial_state(s, Vector::Constant(3, 0.01), Vector::Zero(3));
    for (int n = 0; n < 20; ++n) EXPECT_LE(step(*integ, s, st, 0.05), 1);
  }
}

// ----------------------------------------------------------------------- behaviour

TEST(NewmarkIntegrator, TrapezoidalRuleConservesEnergy) {
  // Undamped 3-DOF chain, 1000 steps; β = ¼, γ = ½ conserves ½vᵀMv + ½uᵀKu exactly.
  Matrix M = Matrix::Zero(3, 3), K(3, 3);
  M.diagonal() << 1.0, 2.0, 0.5;
  K << 300, -100, 0, -100, 250, -150, 0, -150, 150;
  const LinearSystem s = free_system(M, Matrix::Zero(3, 3), K);
  Newmark nm(0.25, 0.5);
  State st = initial_state(s, Vector::Constant(3, 0.1), (Vector(3) << 1.0, -0.5, 2.0).finished());
  const double E0 = energy(s, st);
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    step(nm, s, st, 0.05);  // ω_max Δt ≈ 1.1
    worst = std::max(worst, std::abs(energy(s, st) - E0) / E0);
  }
  std::printf("[ measured ] Newmark(0.25,0.5) energy drift over 1000 steps: %.3e\n", worst);
  EXPECT_LT(worst, 1e-8);
}

TEST(HhtIntegrator, DampsTheHighModeAndKeepsTheLowPeriod) {
  // Two modes, ω1 = 2 rad/s (ω1Δt = 0.04) and ω2 = 400 rad/s (ω2Δt = 8), coupled by a rotation.
  const double w1 = 2.0, w2 = 400.0, dt = 0.02;
  const Matrix Q = rotation_2x2(0.6);
  Matrix D = Matrix::Zero(2, 2);
  D.diagonal() << w1 * w1, w2 * w2;
  const LinearSystem s = free_system(Matrix::Identity(2, 2), Matrix::Zero(2, 2), Q * D * Q.transpose());
  HilberHughesTaylor hht(-0.1);
  State st = initial_state(s, Q * Vector::Constant(2, 1.0), Vector::Zero(2));
  auto amplitude2 = [&](const State& x) {
    const Vector q = Q.transpose() * x.u, qd = Q.transpose() * x.v;
    return std::hypot(q[1], qd[1] / w2);
  };
  const double A2_0 = amplitude2(st);
  std::vector<double> up_crossings;  // of the low modal coordinate, downward → upward
  double q1_prev = (Q.transpose() * st.u)[0];
  const int steps = 1600;  // ≈ 10 low periods
  double ratio20 = 0.0;
  for (int n = 0; n < steps; ++n) {
    const double t_prev = st.t;
    step(hht, s, st, dt);
    if (n == 19) ratio20 = amplitude2(st) / A2_0;
    const double q1 = (Q.transpose() * st.u)[0];
    if (q1_prev < 0.0 && q1 >= 0.0) up_crossings.push_back(t_prev + dt * q1_prev / (q1_prev - q1));
    q1_prev = q1;
  }
  const double ratio = amplitude2(st) / A2_0;
  ASSERT_GE(up_crossings.size(), 5u);
  const double period =
      (up_crossings.back() - up_crossings.front()) / static_cast<double>(up_crossings.size() - 1);
  const double exact = 2 * pi / w1;
  std::printf("[ measured ] HHT(-0.1): high-mode amplitude ratio after 20 steps %.3e, after %d "
              "steps %.3e; low period %.6f vs %.6f (%+.4f %%)\n",
              ratio20, steps, ratio, period, exact, 100 * (period - exact) / exact);
  EXPECT_LT(ratio20, 0.9);
  EXPECT_LT(ratio, 0.9);
  EXPECT_LT(std::abs(period - exact) / exact, 0.01);

  // Newmark's trapezoidal rule leaves the high mode undamped.
  Newmark nm(0.25, 0.5);
  State sn = initial_state(s, Q * Vector::Constant(2, 1.0), Vector::Zero(2));
  for (int n = 0; n < steps; ++n) step(nm, s, sn, dt);
  EXPECT_NEAR(amplitude2(sn) / A2_0, 1.0, 1e-8);
}

TEST(GeneralizedAlphaIntegrator, RhoInfinityOneIsTheTrapezoidalRule) {
  // Damped 3-DOF system under a load linear in time (+ free vibration): identical histories.
  Matrix M(3, 3), K(3, 3);
  M << 2, 0.2, 0, 0.2, 1, 0.1, 0, 0.1, 1.5;
  K << 500, -250, 0, -250, 600, -350, 0, -350, 350;
  const Matrix C = 0.01 * K + 0.3 * M;
  LinearSystem s{M, C, K, [](double t) { return Vector((Vector(3) << 1.0, -2.0, 0.5).finished() * t); }};
  auto ga = make_generalized_alpha(params(generalized_alpha_schema(), {{"rho_inf", num("1")}}));
  Newmark nm(0.25, 0.5);
  State a = initial_state(s, Vector::Constant(3, 0.02), Vector::Constant(3, -0.1));
  State b = a;
  double worst = 0.0;
  for (int n = 0; n < 500; ++n) {
    step(*ga, s, a, 0.03);
    step(nm, s, b, 0.03);
    worst = std::max(worst, (a.u - b.u).norm() / b.u.norm());
    worst = std::max(worst, (a.v - b.v).norm() / b.v.norm());
  }
  std::printf("[ measured ] generalized-alpha(rho_inf = 1) vs trapezoidal: max relative "
              "difference %.3e\n",
              worst);
  EXPECT_LT(worst, 1e-9);
}

TEST(IntegratorFamily, SecondOrderAccurate) {
  // SDOF free vibration, ω = 2π, undamped and ξ = 5 %, to t = 2 with Δt = T/20, T/40, T/80.
  const double omega = 2 * pi;
  for (const double xi : {0.0, 0.05}) {
    Matrix M(1, 1), C(1, 1), K(1, 1);
    M << 1.0;
    C << 2 * xi * omega;
    K << omega * omega;
    const LinearSystem s = free_system(M, C, K);
    for (const Scheme& sc : schemes()) {
      SCOPED_TRACE(sc.name + " xi = " + std::to_string(xi));
      std::vector<double> errors;
      for (const int n : {40, 80, 160}) {
        auto integ = sc.make();
        State st = initial_state(s, Vector::Constant(1, 1.0), Vector::Zero(1));
        for (int k = 0; k < n; ++k) step(*integ, s, st, 2.0 / n);
        const auto [u, v] = sdof_exact(omega, xi, 1.0, 2.0);
        errors.push_back(std::hypot(st.u[0] - u, (st.v[0] - v) / omega));
      }
      const double r1 = errors[0] / errors[1], r2 = errors[1] / errors[2];
      std::printf("[ measured ] %-24s xi = %.2f: errors %.3e %.3e %.3e, ratios %.3f %.3f\n",
                  sc.name.c_str(), xi, errors[0], errors[1], errors[2], r1, r2);
      EXPECT_GT(r2, 3.6);
      EXPECT_LT(r2, 4.4);
      EXPECT_GT(r1, 3.3);
      EXPECT_LT(r1, 4.7);
    }
  }
}

// ------------------------------------------------------- cantilever with tip mass (SDOF)

struct Cantilever {
  double E = 210e9, b = 0.1, L = 3.0, mass = 1000.0, P = 1000.0, Omega = 10.0, dt = 0.009;
  double I() const { return b * b * b * b / 12.0; }
  double k() const { return 3.0 * E * I() / (L * L * L); }  // tip stiffness 3EI/L³
  double omega() const { return std::sqrt(k() / mass); }
};

TEST(IntegratorFamily, CantileverSteadyStateMatchesTheClosedForm) {
  const Cantilever cb;
  EXPECT_NEAR(cb.omega(), 13.94, 0.005);                   // verification.md: ω = 13.94 rad/s
  EXPECT_NEAR(1394.0 / (2 * cb.mass * cb.omega()), 0.05, 1e-4);  // c = 1394: 5 % critical
  const double r = cb.Omega / cb.omega();
  for (const double c : {0.0, 1394.0}) {
    const double xi = c / (2 * cb.mass * cb.omega());
    // Steady state u = U sin(Ωt − φ), U = (P′/k)/√((1 − r²)² + (2ξr)²), tan φ = 2ξr/(1 − r²).
    const double U = cb.P / cb.k() / std::hypot(1 - r * r, 2 * xi * r);
    const double phi = std::atan2(2 * xi * r, 1 - r * r);
    Matrix M(1, 1), C(1, 1), K(1, 1);
    M << cb.mass;
    C << c;
    K << cb.k();
    const double P = cb.P, W = cb.Omega;
    LinearSystem s{M, C, K, [P, W](double t) { return Vector(Vector::Constant(1, P * std::sin(W * t))); }};
    for (const Scheme& sc : schemes()) {
      if (sc.name == "hht(-0.3)" || sc.name == "generalized_alpha(0)") continue;
      SCOPED_TRACE(sc.name + " c = " + std::to_string(c));
      auto integ = sc.make();
      // Undamped: start on the steady orbit (the transient would never decay); damped: from
      // rest, and wait for the transient (e^(−ξωt) ≈ 1e-12 by t = 40 s).
      State st = xi == 0.0 ? initial_state(s, Vector::Zero(1), Vector::Constant(1, U * W))
                           : initial_state(s, Vector::Zero(1), Vector::Zero(1));
      const int steps = xi == 0.0 ? 2000 : 5000;  // 18 s / 45 s
      const double window = xi == 0.0 ? 0.0 : 40.0;
      double peak = 0.0, deviation = 0.0;
      for (int n = 0; n < steps; ++n) {
        step(*integ, s, st, cb.dt);
        if (st.t < window) continue;
        peak = std::max(peak, std::abs(st.u[0]));
        deviation = std::max(deviation, std::abs(st.u[0] - U * std::sin(W * st.t - phi)));
      }
      std::printf("[ measured ] cantilever %-22s c = %6.0f: U = %.6e, peak %.6e (%+.3f %%), "
                  "max |u - u_ss|/U = %.3f %%\n",
                  sc.name.c_str(), c, U, peak, 100 * (peak - U) / U, 100 * deviation / U);
      EXPECT_LT(std::abs(peak - U) / U, 0.01);
      EXPECT_LT(deviation / U, 0.01);
    }
  }
}

}  // namespace
