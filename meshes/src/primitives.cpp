#include "meshes/primitives.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "meshes/error.hpp"

namespace meshes {

namespace {

constexpr double kPi = std::numbers::pi;

struct Sizing {
  double size, waterline_size;
  double edge_size = 0.0;
  std::vector<Eigen::Vector2d> edges;  ///< (radius, z) of the profile's sharp corners
  /// The graded size at a profile point: towards the waterline and towards each sharp corner.
  double at(const Eigen::Vector2d& p) const {
    double h = graded_panel_size(p.y(), size, waterline_size);
    for (const auto& e : edges) h = std::min(h, graded_panel_size((p - e).norm(), size, edge_size));
    return h;
  }
};

// Nodes 0..n along a curve p(t), t in [0, 1], spaced by the graded panel size: the count is the
// integral of ds / h, the nodes sit at equal increments of it.
template <typename Curve>
std::vector<Eigen::Vector2d> discretize_curve(const Curve& p, const Sizing& sizing) {
  constexpr int kSamples = 256;
  std::vector<double> cumulative(kSamples + 1, 0.0);
  for (int i = 0; i < kSamples; ++i) {
    const Eigen::Vector2d a = p(double(i) / kSamples), b = p(double(i + 1) / kSamples);
    const double h = sizing.at(0.5 * (a + b));
    cumulative[i + 1] = cumulative[i] + (b - a).norm() / h;
  }
  const int pieces = std::max(1, static_cast<int>(std::ceil(cumulative.back() - 1e-6)));
  std::vector<Eigen::Vector2d> nodes{p(0.0)};
  int sample = 0;
  for (int k = 1; k < pieces; ++k) {
    const double target = cumulative.back() * k / pieces;
    while (cumulative[sample + 1] < target) ++sample;
    const double f = (target - cumulative[sample]) / (cumulative[sample + 1] - cumulative[sample]);
    nodes.push_back(p((sample + f) / kSamples));
  }
  nodes.push_back(p(1.0));
  return nodes;
}

// Clips a top-to-keel profile at z = 0 and closes it on the axis at both ends.
std::vector<Eigen::Vector2d> wetted_profile(const std::vector<Eigen::Vector2d>& profile, const Component& c) {
  std::vector<Eigen::Vector2d> wet;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const auto& p = profile[i];
    if (p.y() > 0.0) {
      if (i + 1 < profile.size() && profile[i + 1].y() < 0.0) {
        const auto& q = profile[i + 1];
        const double f = p.y() / (p.y() - q.y());
        wet.emplace_back(p.x() + f * (q.x() - p.x()), 0.0);
      }
      continue;
    }
    // At z = 0 only the last point counts: earlier ones lie in the waterplane, not on the hull.
    if (p.y() == 0.0 && i + 1 < profile.size() && profile[i + 1].y() == 0.0) continue;
    if (wet.empty() || (wet.back() - p).norm() > 1e-12) wet.push_back(p);
  }
  if (wet.size() < 2 || wet.back().y() >= 0.0) {
    throw GeometryError(fmt::format("{}: component '{}' has no part below the waterline (z < 0)", c.where, c.name));
  }
  if (wet.front().y() < 0.0 && wet.front().x() > 0.0) wet.insert(wet.begin(), {0.0, wet.front().y()});
  if (wet.back().x() > 0.0) wet.emplace_back(0.0, wet.back().y());
  for (std::size_t i = 1; i + 1 < wet.size(); ++i) {
    if (wet[i].x() == 0.0) {
      throw InputError(fmt::format("{}: component '{}': the profile touches the axis at z = {} between its ends",
                                   c.where, c.name, wet[i].y()));
    }
  }
  double max_radius = 0.0;
  for (const auto& p : wet) max_radius = std::max(max_radius, p.x());
  if (max_radius <= 0.0) {
    throw InputError(fmt::format("{}: component '{}': the profile has no radius below the waterline", c.where, c.name));
  }
  return wet;
}

std::vector<Eigen::Vector2d> discretize_profile(const std::vector<Eigen::Vector2d>& wet, const Sizing& sizing) {
  std::vector<Eigen::Vector2d> nodes{wet.front()};
  for (std::size_t i = 0; i + 1 < wet.size(); ++i) {
    const Eigen::Vector2d a = wet[i], b = wet[i + 1];
    const auto piece = discretize_curve([&](double t) -> Eigen::Vector2d { return a + t * (b - a); }, sizing);
    nodes.insert(nodes.end(), piece.begin() + 1, piece.end());
  }
  return nodes;
}

// Surface of revolution through the (radius, z) nodes, about the vertical axis through `axis`.
PanelMesh revolve(const std::vector<Eigen::Vector2d>& nodes, const Component& c, const Eigen::Vector2d& axis) {
  double max_radius = 0.0;
  for (const auto& p : nodes) max_radius = std::max(max_radius, p.x());
  // Multiples of 4 keep vertices on the xz and yz planes through the axis (symmetry).
  const int n_max = std::max(16, 4 * static_cast<int>(std::ceil(2.0 * kPi * max_radius / (4.0 * c.panel_size))));
  const int rings = static_cast<int>(nodes.size());
  // halvings[k]: ring k has n_max / 2^halvings[k] vertices; halve while panels stay below panel_size.
  std::vector<int> halvings(rings, 0);
  for (int k = 0; k < rings; ++k) {
    int n = n_max;
    while (n % 8 == 0 && 2.0 * kPi * nodes[k].x() / (n / 2) <= c.panel_size) {
      n /= 2;
      ++halvings[k];
    }
  }
  // Neighbouring rings differ by at most one halving, so every strip is quads or a 2:1 transition.
  for (int pass = 0; pass < 2; ++pass) {
    for (int k = 1; k < rings; ++k) halvings[k] = std::min(halvings[k], halvings[k - 1] + 1);
    for (int k = rings - 2; k >= 0; --k) halvings[k] = std::min(halvings[k], halvings[k + 1] + 1);
  }

  PanelMesh mesh;
  mesh.component_names = {c.name};
  std::vector<std::vector<int>> ring_vertices(rings);
  for (int k = 0; k < rings; ++k) {
    const double r = nodes[k].x(), z = nodes[k].y();
    if (r == 0.0) {
      ring_vertices[k] = {static_cast<int>(mesh.vertices.size())};
      mesh.vertices.emplace_back(axis.x(), axis.y(), z);
      continue;
    }
    const int n = n_max >> halvings[k];
    const double rho = c.discretization == Discretization::EqualArea ? r * equal_area_factor(n) : r;
    for (int i = 0; i < n; ++i) {
      // Exact zeros on the symmetry planes, so that mirrored vertices coincide bit for bit.
      const int quarter = n / 4;
      double cx = std::cos(2.0 * kPi * i / n), sy = std::sin(2.0 * kPi * i / n);
      if (i % quarter == 0) {
        const int q = i / quarter;
        cx = q == 0 ? 1.0 : q == 2 ? -1.0 : 0.0;
        sy = q == 1 ? 1.0 : q == 3 ? -1.0 : 0.0;
      }
      ring_vertices[k].push_back(static_cast<int>(mesh.vertices.size()));
      mesh.vertices.emplace_back(axis.x() + rho * cx, axis.y() + rho * sy, z);
    }
  }

  auto triangle = [&mesh](int a, int b, int d) { mesh.panels.push_back({{a, b, d, -1}, 0}); };
  for (int k = 0; k + 1 < rings; ++k) {
    const auto& a = ring_vertices[k];
    const auto& b = ring_vertices[k + 1];
    const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size());
    if (na == 1 && nb == 1) continue;
    // Vertex order (upper_i, lower_i, lower_i+1, upper_i+1) points the normal out of the body
    // for a profile that runs from top to keel.
    if (na == 1) {
      for (int i = 0; i < nb; ++i) triangle(a[0], b[i], b[(i + 1) % nb]);
    } else if (nb == 1) {
      for (int i = 0; i < na; ++i) triangle(a[i], b[0], a[(i + 1) % na]);
    } else if (na == nb) {
      for (int i = 0; i < na; ++i) mesh.panels.push_back({{a[i], b[i], b[(i + 1) % nb], a[(i + 1) % na]}, 0});
    } else if (na == 2 * nb) {
      for (int j = 0; j < nb; ++j) {
        const int a0 = a[2 * j], a1 = a[2 * j + 1], a2 = a[(2 * j + 2) % na];
        const int b0 = b[j], b1 = b[(j + 1) % nb];
        triangle(a0, b0, a1);
        triangle(a1, b0, b1);
        triangle(a1, b1, a2);
      }
    } else {
      for (int j = 0; j < na; ++j) {
        const int a0 = a[j], a1 = a[(j + 1) % na];
        const int b0 = b[2 * j], b1 = b[2 * j + 1], b2 = b[(2 * j + 2) % nb];
        triangle(a0, b0, b1);
        triangle(a0, b1, a1);
        triangle(a1, b1, b2);
      }
    }
  }
  return mesh;
}

// Corners of the wetted profile below the waterline that turn by more than 45° (a keel or deck
// edge): the flow is singular along such an edge, and panels sized for the smooth parts leave an
// error of the order of the edge panels' size there (OC3 heave added mass: 2.7 % at 1.5 m,
// ≤ 0.3 % at 0.3 m; meshes/README.md).
std::vector<Eigen::Vector2d> sharp_corners(const std::vector<Eigen::Vector2d>& wet) {
  std::vector<Eigen::Vector2d> corners;
  for (std::size_t k = 1; k + 1 < wet.size(); ++k) {
    const Eigen::Vector2d in = (wet[k] - wet[k - 1]).normalized(), out = (wet[k + 1] - wet[k]).normalized();
    if (wet[k].y() < 0.0 && in.dot(out) < std::cos(kPi / 4.0)) corners.push_back(wet[k]);
  }
  return corners;
}

PanelMesh panel_revolution(const RevolutionGeometry& g, const Component& c) {
  std::vector<Eigen::Vector2d> profile;
  for (const auto& p : g.profile) profile.emplace_back(p.x(), p.y() + c.position.z());
  const auto wet = wetted_profile(profile, c);
  const Sizing sizing{c.panel_size, c.waterline_panel_size, c.edge_panel_size, sharp_corners(wet)};
  return revolve(discretize_profile(wet, sizing), c, c.position.head<2>());
}

PanelMesh panel_sphere(const SphereGeometry& g, const Component& c) {
  const Eigen::Vector3d center = g.center + c.position;
  const double R = g.radius;
  if (center.z() - R >= 0.0) {
    throw GeometryError(fmt::format("{}: component '{}' has no part below the waterline (z < 0)", c.where, c.name));
  }
  // Polar angle from the top: the wetted arc runs from the waterline (or the top pole) to the keel.
  const double phi0 = center.z() + R <= 0.0 ? 0.0 : std::acos(std::clamp(-center.z() / R, -1.0, 1.0));
  const auto arc = [&](double t) -> Eigen::Vector2d {
    const double phi = phi0 + t * (kPi - phi0);
    return {R * std::sin(phi), center.z() + R * std::cos(phi)};
  };
  auto nodes = discretize_curve(arc, {c.panel_size, c.waterline_panel_size, c.edge_panel_size, {}});
  nodes.back() = {0.0, center.z() - R};
  if (phi0 == 0.0) {
    nodes.front() = {0.0, center.z() + R};
  } else {
    nodes.front().y() = 0.0;
  }
  if (c.discretization == Discretization::EqualArea) {
    // Each chord loses the segment between it and the arc; moving the nodes out by sqrt(Δ/sin Δ)
    // (Δ the angle a chord subtends, averaged at shared nodes) gives the meridian section back its area.
    const int n = static_cast<int>(nodes.size());
    std::vector<double> angle(n - 1);
    const Eigen::Vector2d o(0.0, center.z());
    for (int k = 0; k + 1 < n; ++k) {
      const Eigen::Vector2d u = nodes[k] - o, v = nodes[k + 1] - o;
      angle[k] = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
      angle[k] = std::abs(angle[k]);
    }
    for (int k = 0; k < n; ++k) {
      const double delta = k == 0 ? angle[0] : k == n - 1 ? angle[n - 2] : 0.5 * (angle[k - 1] + angle[k]);
      const double f = std::sqrt(delta / std::sin(delta));
      if (k == 0 && phi0 > 0.0) {
        nodes[k].x() *= f;  // the waterline node stays on z = 0
      } else {
        nodes[k] = o + f * (nodes[k] - o);
      }
    }
  }
  return revolve(nodes, c, center.head<2>());
}

PanelMesh panel_box(const BoxGeometry& g, const Component& c) {
  const double z_top = std::min(g.z_top + c.position.z(), 0.0);
  const double z_bottom = g.z_bottom + c.position.z();
  if (z_bottom >= 0.0) {
    throw GeometryError(fmt::format("{}: component '{}' has no part below the waterline (z < 0)", c.where, c.name));
  }
  const Sizing sizing{c.panel_size, c.waterline_panel_size, c.edge_panel_size, {}};
  std::vector<double> zs;
  for (const auto& n : discretize_curve(
           [&](double t) -> Eigen::Vector2d {
             return {0.0, z_top + t * (z_bottom - z_top)};
           },
           sizing)) {
    zs.push_back(n.y());
  }
  // Even counts put vertices on the box's own mid-planes (symmetry).
  auto even_grid = [&](double length) {
    const int n = 2 * std::max(1, static_cast<int>(std::ceil(length / (2.0 * c.panel_size) - 1e-9)));
    std::vector<double> s(n + 1);
    for (int i = 0; i <= n; ++i) s[i] = -0.5 * length + length * i / n;
    s[n / 2] = 0.0;
    return s;
  };
  const auto xs = even_grid(g.length), ys = even_grid(g.width);
  PanelMesh mesh;
  mesh.component_names = {c.name};
  const Eigen::Vector3d center(c.position.x(), c.position.y(), 0.5 * (z_top + z_bottom));
  // One face: a tensor grid point(u_i, v_j), oriented so that its normal points away from the centre.
  auto face = [&](const std::vector<double>& us, const std::vector<double>& vs, auto point) {
    const int nu = static_cast<int>(us.size()), nv = static_cast<int>(vs.size());
    const int base = static_cast<int>(mesh.vertices.size());
    for (int i = 0; i < nu; ++i) {
      for (int j = 0; j < nv; ++j) mesh.vertices.push_back(point(us[i], vs[j]));
    }
    const auto id = [&](int i, int j) { return base + i * nv + j; };
    const Eigen::Vector3d p00 = mesh.vertices[id(0, 0)], p10 = mesh.vertices[id(1, 0)], p01 = mesh.vertices[id(0, 1)];
    const bool flip = (p10 - p00).cross(p01 - p00).dot(p00 - center) < 0.0;
    for (int i = 0; i + 1 < nu; ++i) {
      for (int j = 0; j + 1 < nv; ++j) {
        Panel p{{id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}, 0};
        if (flip) std::swap(p.vertex[1], p.vertex[3]);
        mesh.panels.push_back(p);
      }
    }
  };
  const double x0 = c.position.x(), y0 = c.position.y();
  for (double side : {-0.5, 0.5}) {
    face(ys, zs, [&](double y, double z) { return Eigen::Vector3d(x0 + side * g.length, y0 + y, z); });
    face(xs, zs, [&](double x, double z) { return Eigen::Vector3d(x0 + x, y0 + side * g.width, z); });
  }
  face(xs, ys, [&](double x, double y) { return Eigen::Vector3d(x0 + x, y0 + y, z_bottom); });
  if (z_top < 0.0) face(xs, ys, [&](double x, double y) { return Eigen::Vector3d(x0 + x, y0 + y, z_top); });
  mesh.weld();
  return mesh;
}

}  // namespace

double graded_panel_size(double distance, double size, double near_size) {
  constexpr double kGrowth = 0.25;  // panel size grows by a quarter of the distance
  return std::min(size, near_size + kGrowth * std::abs(distance));
}

double equal_area_factor(int sides) {
  const double theta = 2.0 * kPi / sides;
  return std::sqrt(theta / std::sin(theta));
}

PanelMesh panel_primitive(const Component& component) {
  return std::visit(
      [&](const auto& g) -> PanelMesh {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, RevolutionGeometry>) {
          return panel_revolution(g, component);
        } else if constexpr (std::is_same_v<G, SphereGeometry>) {
          return panel_sphere(g, component);
        } else if constexpr (std::is_same_v<G, BoxGeometry>) {
          return panel_box(g, component);
        } else {
          throw InputError(
              fmt::format("{}: component '{}' is a file, not a primitive", component.where, component.name));
        }
      },
      component.geometry);
}

}  // namespace meshes
