// Wind benchmark (not a test): a 10-minute 31 × 31 IEC class B Kaimal field (11 m/s at a 90 m hub,
// 145 m × 145 m grid, dt = 0.05 s) generated, then one full-field velocity lookup (Taylor's hypothesis,
// bilinear in y–z, linear in time) at 64 points spread over a rotor, all of them every 0.0125 s as the
// rotor will ask. Wall times, one core.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "tdsim/wind/kaimal.hpp"

int main() {
  const tdsim::KaimalTurbulence request;  // the defaults are the reference case
  const auto start = std::chrono::steady_clock::now();
  tdsim::WindGrid grid = tdsim::generate_kaimal(request);
  const double generate = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("Kaimal field {} × {} points, {} steps of {} s: generated in {:.2f} s ({:.0f} MB)\n", grid.ny, grid.nz,
             grid.nt, grid.dt, generate, grid.velocity.size() * sizeof(float) / 1048576.0);

  const tdsim::FullFieldWind wind(std::move(grid), 0.0, "benchmark");
  std::vector<Eigen::Vector3d> points;  // 64 nodes over a 61 m rotor, within 1 m of the rotor plane
  for (int i = 0; i < 64; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 64.0, radius = 61.0 * (i % 16 + 1) / 16.0;
    points.emplace_back(std::sin(angle), radius * std::cos(angle), 90.0 + radius * std::sin(angle));
  }
  // As the rotor asks: every node at each time step (80 Hz), so the field's planes are shared.
  const int steps = 62'500;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const auto begin = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    for (const Eigen::Vector3d& p : points) sum += wind.velocity(0.0125 * i, p);
  }
  const double lookup = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  const double lookups = static_cast<double>(steps) * points.size();
  fmt::print("velocity lookup: {:.1f} ns (mean u {:.3f} m/s)\n", 1e9 * lookup / lookups, sum.x() / lookups);
}
