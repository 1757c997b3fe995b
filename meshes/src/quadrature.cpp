#include "meshes/quadrature.hpp"

#include <cmath>
#include <numbers>

namespace meshes {

GaussRule::GaussRule(int n) {
  for (int i = 0; i < n; ++i) {
    double t = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1);
      const double step = p1 / dp;
      t -= step;
      if (std::abs(step) < 1e-16) break;
    }
    node.push_back(0.5 * (1 + t));
    weight.push_back(1.0 / ((1 - t * t) * dp * dp));
  }
}

}  // namespace meshes
