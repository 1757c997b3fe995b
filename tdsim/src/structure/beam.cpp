#include "tdsim/structure/beam.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "meshes/error.hpp"
#include "meshes/quadrature.hpp"

namespace tdsim {

namespace {

/// The node positions: every station, each interval split into pieces of at most length / elements.
std::vector<double> element_nodes(const Beam& beam, int elements) {
  std::vector<double> x{0.0};
  for (std::size_t k = 0; k + 1 < beam.stations.size(); ++k) {
    const double a = beam.stations[k].fraction, b = beam.stations[k + 1].fraction;
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) * elements - 1e-9)));
    for (int i = 1; i <= pieces; ++i) x.push_back(beam.length * (a + (b - a) * i / pieces));
  }
  return x;
}

/// The mass and stiffness (the axial load's included) matrices on the free DOFs: w and θ at every
/// node but the clamped root.
struct Assembled {
  std::vector<double> x;
  Eigen::MatrixXd mass, stiffness;
};
Assembled assemble(const Beam& beam, int elements) {
  beam.validate();
  Assembled a;
  a.x = element_nodes(beam, elements);
  const int nodes = static_cast<int>(a.x.size()), n = 2 * nodes;
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(n, n), stiffness = Eigen::MatrixXd::Zero(n, n);
  const meshes::GaussRule gauss(4);  // exact for the (degree ≤ 7) integrands of an element
  const double spin = beam.rotor_speed * beam.rotor_speed;
  for (int e = 0; e + 1 < nodes; ++e) {
    const double h = a.x[e + 1] - a.x[e];
    for (std::size_t g = 0; g < gauss.node.size(); ++g) {
      const double s = gauss.node[g], x = a.x[e] + s * h, weight = gauss.weight[g] * h;
      // Hermite cubics on (w_a, θ_a, w_b, θ_b) and their first and second x-derivatives.
      const Eigen::Vector4d shape(1.0 - 3.0 * s * s + 2.0 * s * s * s, h * (s - 2.0 * s * s + s * s * s),
                                  3.0 * s * s - 2.0 * s * s * s, h * (s * s * s - s * s));
      const Eigen::Vector4d slope((6.0 * s * s - 6.0 * s) / h, 1.0 - 4.0 * s + 3.0 * s * s, (6.0 * s - 6.0 * s * s) / h,
                                  3.0 * s * s - 2.0 * s);
      const Eigen::Vector4d curvature((12.0 * s - 6.0) / (h * h), (6.0 * s - 4.0) / h, (6.0 - 12.0 * s) / (h * h),
                                      (6.0 * s - 2.0) / h);
      const double mu = beam.mass_per_length(x);
      Eigen::Matrix4d k =
          beam.stiffness(x) * curvature * curvature.transpose() + beam.axial_force(x) * slope * slope.transpose();
      if (beam.in_plane_of_rotation) k -= spin * mu * shape * shape.transpose();
      mass.block<4, 4>(2 * e, 2 * e) += weight * mu * shape * shape.transpose();
      stiffness.block<4, 4>(2 * e, 2 * e) += weight * k;
    }
  }
  // The tip body: its cog at w + d θ laterally; the field's pull on it, d θ²/2 along the axis.
  const TipBody& tip = beam.tip;
  const Eigen::Vector2d lever(1.0, tip.offset);
  mass.bottomRightCorner<2, 2>() += tip.mass * lever * lever.transpose();
  mass(n - 1, n - 1) += tip.inertia;
  stiffness(n - 1, n - 1) += beam.tip_axial_force() * tip.offset;
  if (beam.in_plane_of_rotation) stiffness.bottomRightCorner<2, 2>() -= spin * tip.mass * lever * lever.transpose();
  a.mass = mass.bottomRightCorner(n - 2, n - 2);
  a.stiffness = stiffness.bottomRightCorner(n - 2, n - 2);
  return a;
}

/// ∫_x^L f(s) ds for f quadratic between stations (μ, μ s): Simpson's rule on every piece.
template <class F>
double integral_to_tip(const Beam& beam, double x, F f) {
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < beam.stations.size(); ++k) {
    const double a = std::max(x, beam.length * beam.stations[k].fraction),
                 b = beam.length * beam.stations[k + 1].fraction;
    if (b <= a) continue;
    sum += (b - a) / 6.0 * (f(a) + 4.0 * f(0.5 * (a + b)) + f(b));
  }
  return sum;
}

}  // namespace

void Beam::validate() const {
  const auto fail = [&](const std::string& what) {
    throw meshes::InputError(fmt::format("{}: {}", name.empty() ? "beam" : name, what));
  };
  if (!(length > 0.0)) fail(fmt::format("the length must be positive (got {} m)", length));
  if (stations.size() < 2 || stations.front().fraction != 0.0 || stations.back().fraction != 1.0) {
    fail("the stations must run from fraction 0 (the root) to 1 (the tip)");
  }
  for (std::size_t k = 0; k < stations.size(); ++k) {
    const auto& s = stations[k];
    if (k > 0 && !(s.fraction > stations[k - 1].fraction)) {
      fail(fmt::format("station {} (fraction {}) does not follow station {} (fraction {}): fractions must increase",
                       k + 1, s.fraction, k, stations[k - 1].fraction));
    }
    if (!(s.mass_per_length > 0.0) || !(s.stiffness > 0.0)) {
      fail(fmt::format("station {} (fraction {}) needs a positive mass per length and stiffness (got {} kg/m, {} N m²)",
                       k + 1, s.fraction, s.mass_per_length, s.stiffness));
    }
  }
  if (!(tip.mass >= 0.0) || !(tip.inertia >= 0.0)) fail("the tip body's mass and inertia must not be negative");
}

namespace {
template <class Member>
double interpolate(const Beam& beam, double x, Member member) {
  const double f = std::clamp(x / beam.length, 0.0, 1.0);
  const auto& s = beam.stations;
  const auto upper = std::upper_bound(
      s.begin() + 1, s.end() - 1, f, [](double value, const BeamStation& station) { return value < station.fraction; });
  const auto& b = *upper;
  const auto& a = *(upper - 1);
  const double t = (f - a.fraction) / (b.fraction - a.fraction);
  return (1.0 - t) * (a.*member) + t * (b.*member);
}
}  // namespace

double Beam::mass_per_length(double x) const { return interpolate(*this, x, &BeamStation::mass_per_length); }
double Beam::stiffness(double x) const { return interpolate(*this, x, &BeamStation::stiffness); }

double Beam::tip_axial_force() const {
  return tip.mass * (rotor_speed * rotor_speed * (root_radius + length + tip.offset) - axial_gravity);
}

double Beam::axial_force(double x) const {
  const double mass = integral_to_tip(*this, x, [&](double s) { return mass_per_length(s); });
  double force = -axial_gravity * mass + tip_axial_force();
  if (rotor_speed != 0.0) {
    force += rotor_speed * rotor_speed *
             integral_to_tip(*this, x, [&](double s) { return mass_per_length(s) * (root_radius + s); });
  }
  return force;
}

BeamModes beam_modes(const Beam& beam, int count, int elements) {
  const Assembled a = assemble(beam, elements);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(a.stiffness, a.mass);
  if (solver.info() != Eigen::Success || !(solver.eigenvalues()[0] > 0.0)) {
    throw meshes::InputError(fmt::format("{}: the axial load buckles the beam (lowest eigenvalue {:.4g} 1/s²)",
                                         beam.name.empty() ? "beam" : beam.name, solver.eigenvalues()[0]));
  }
  const int nodes = static_cast<int>(a.x.size());
  count = std::min(count, static_cast<int>(a.mass.rows()));
  BeamModes out;
  out.x = Eigen::Map<const Eigen::VectorXd>(a.x.data(), nodes);
  out.frequencies = solver.eigenvalues().head(count).cwiseSqrt();
  out.deflection = Eigen::MatrixXd::Zero(nodes, count);
  out.slope = Eigen::MatrixXd::Zero(nodes, count);
  for (int m = 0; m < count; ++m) {
    const Eigen::VectorXd v = solver.eigenvectors().col(m);
    const double tip = v[v.size() - 2];
    for (int i = 1; i < nodes; ++i) {
      out.deflection(i, m) = v[2 * (i - 1)] / tip;
      out.slope(i, m) = v[2 * (i - 1) + 1] / tip;
    }
  }
  return out;
}

double beam_tip_deflection(const Beam& beam, double force, double load_per_length, int elements) {
  const Assembled a = assemble(beam, elements);
  // The consistent nodal loads of the uniform load: q (h/2, h²/12, h/2, −h²/12) per element.
  Eigen::VectorXd load = Eigen::VectorXd::Zero(a.stiffness.rows() + 2);
  for (std::size_t e = 0; e + 1 < a.x.size(); ++e) {
    const double h = a.x[e + 1] - a.x[e];
    load.segment<4>(2 * Eigen::Index(e)) +=
        load_per_length * Eigen::Vector4d(h / 2.0, h * h / 12.0, h / 2.0, -h * h / 12.0);
  }
  load = load.tail(load.size() - 2).eval();
  load[load.size() - 2] += force;
  const Eigen::VectorXd w = a.stiffness.ldlt().solve(load);
  return w[w.size() - 2];
}

ModeShape ModeShape::polynomial(std::vector<double> coefficients) {
  ModeShape s;
  s.coefficients_ = std::move(coefficients);
  return s;
}

ModeShape ModeShape::finite_element(const BeamModes& modes, int mode, double length) {
  ModeShape s;
  for (Eigen::Index i = 0; i < modes.x.size(); ++i) {
    s.nodes_.push_back(modes.x[i] / length);
    s.values_.push_back(modes.deflection(i, mode));
    s.slopes_.push_back(modes.slope(i, mode) * length);
  }
  return s;
}

namespace {
/// The node interval holding ξ and the local coordinate in it.
std::pair<std::size_t, double> locate(const std::vector<double>& nodes, double xi) {
  const auto upper = std::upper_bound(nodes.begin() + 1, nodes.end() - 1, xi);
  const std::size_t e = static_cast<std::size_t>(upper - nodes.begin()) - 1;
  return {e, (xi - nodes[e]) / (nodes[e + 1] - nodes[e])};
}
}  // namespace

double ModeShape::value(double xi) const {
  if (nodes_.empty()) {
    double sum = 0.0;
    for (std::size_t k = 0; k < coefficients_.size(); ++k) sum += coefficients_[k] * std::pow(xi, double(k + 2));
    return sum;
  }
  const auto [e, s] = locate(nodes_, xi);
  const double h = nodes_[e + 1] - nodes_[e];
  return (1.0 - 3.0 * s * s + 2.0 * s * s * s) * values_[e] + h * (s - 2.0 * s * s + s * s * s) * slopes_[e] +
         (3.0 * s * s - 2.0 * s * s * s) * values_[e + 1] + h * (s * s * s - s * s) * slopes_[e + 1];
}

double ModeShape::slope(double xi) const {
  if (nodes_.empty()) {
    double sum = 0.0;
    for (std::size_t k = 0; k < coefficients_.size(); ++k) {
      sum += coefficients_[k] * (k + 2.0) * std::pow(xi, double(k + 1));
    }
    return sum;
  }
  const auto [e, s] = locate(nodes_, xi);
  const double h = nodes_[e + 1] - nodes_[e];
  return (6.0 * s * s - 6.0 * s) / h * values_[e] + (1.0 - 4.0 * s + 3.0 * s * s) * slopes_[e] +
         (6.0 * s - 6.0 * s * s) / h * values_[e + 1] + (3.0 * s * s - 2.0 * s) * slopes_[e + 1];
}

double ModeShape::curvature(double xi) const {
  if (nodes_.empty()) {
    double sum = 0.0;
    for (std::size_t k = 0; k < coefficients_.size(); ++k) {
      sum += coefficients_[k] * (k + 2.0) * (k + 1.0) * std::pow(xi, double(k));
    }
    return sum;
  }
  const auto [e, s] = locate(nodes_, xi);
  const double h = nodes_[e + 1] - nodes_[e];
  return (12.0 * s - 6.0) / (h * h) * values_[e] + (6.0 * s - 4.0) / h * slopes_[e] +
         (6.0 - 12.0 * s) / (h * h) * values_[e + 1] + (6.0 * s - 2.0) / h * slopes_[e + 1];
}

AssumedModes assumed_modes(const Beam& beam, const std::vector<ModeShape>& shapes) {
  beam.validate();
  const Eigen::Index n = static_cast<Eigen::Index>(shapes.size());
  const double L = beam.length, spin = beam.rotor_speed * beam.rotor_speed;
  AssumedModes out;
  out.mass = Eigen::MatrixXd::Zero(n, n);
  out.stiffness = Eigen::MatrixXd::Zero(n, n);
  out.integrals = Eigen::VectorXd::Zero(n);
  // Integrated piece by piece between the stations and the shapes' nodes, where every integrand is
  // a polynomial of degree ≤ 2p + 1 (p the highest degree of a shape, 3 for the elements' cubics):
  // p + 1 Gauss points are exact.
  std::size_t degree = 3;
  for (const auto& shape : shapes) degree = std::max(degree, shape.coefficients().size() + 1);
  const meshes::GaussRule gauss(static_cast<int>(degree) + 1);
  std::vector<double> pieces;
  for (const auto& station : beam.stations) pieces.push_back(station.fraction);
  for (const auto& shape : shapes) pieces.insert(pieces.end(), shape.breakpoints().begin(), shape.breakpoints().end());
  std::sort(pieces.begin(), pieces.end());
  pieces.erase(std::unique(pieces.begin(), pieces.end(), [](double a, double b) { return b - a < 1e-12; }),
               pieces.end());
  Eigen::VectorXd value(n), slope(n), curvature(n);
  const auto evaluate = [&](double xi) {
    for (Eigen::Index i = 0; i < n; ++i) {
      value[i] = shapes[std::size_t(i)].value(xi);
      slope[i] = shapes[std::size_t(i)].slope(xi) / L;
      curvature[i] = shapes[std::size_t(i)].curvature(xi) / (L * L);
    }
  };
  for (std::size_t k = 0; k + 1 < pieces.size(); ++k) {
    const double a = L * pieces[k], b = L * pieces[k + 1];
    for (std::size_t g = 0; g < gauss.node.size(); ++g) {
      const double x = a + gauss.node[g] * (b - a), weight = gauss.weight[g] * (b - a);
      evaluate(x / L);
      const double mu = beam.mass_per_length(x);
      out.integrals += weight * value;
      out.mass += weight * mu * value * value.transpose();
      out.stiffness += weight * (beam.stiffness(x) * curvature * curvature.transpose() +
                                 beam.axial_force(x) * slope * slope.transpose());
      if (beam.in_plane_of_rotation) out.stiffness -= weight * spin * mu * value * value.transpose();
    }
  }
  evaluate(1.0);
  out.tip_values = value;
  const TipBody& tip = beam.tip;
  const Eigen::VectorXd lateral = value + tip.offset * slope;
  out.mass += tip.mass * lateral * lateral.transpose() + tip.inertia * slope * slope.transpose();
  out.stiffness += beam.tip_axial_force() * tip.offset * slope * slope.transpose();
  if (beam.in_plane_of_rotation) out.stiffness -= spin * tip.mass * lateral * lateral.transpose();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(out.stiffness, out.mass,
                                                                         Eigen::EigenvaluesOnly);
  out.frequencies = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return out;
}

double AssumedModes::tip_deflection(double force, double load_per_length) const {
  return tip_values.dot(stiffness.ldlt().solve(force * tip_values + load_per_length * integrals));
}

}  // namespace tdsim
