// Which frequencies had an ill-conditioned system: a spike against the neighbours or κ > 10⁸.
#include "bemgen/conditioning.hpp"

#include <algorithm>
#include <cmath>

namespace bemgen {

std::vector<IllConditioned> ill_conditioned(std::span<const double> omegas, std::span<const double> conditions) {
  std::vector<IllConditioned> flagged;
  std::vector<double> neighbours;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    neighbours.clear();
    for (std::size_t j = 0; j < omegas.size(); ++j) {
      if (j != i && std::abs(omegas[j] - omegas[i]) <= kSpikeWindow * omegas[i]) neighbours.push_back(conditions[j]);
    }
    double median = 0.0;
    bool spike = false;
    if (neighbours.size() >= 2) {
      const auto middle = neighbours.begin() + static_cast<std::ptrdiff_t>(neighbours.size() / 2);
      std::nth_element(neighbours.begin(), middle, neighbours.end());
      median = *middle;
      if (neighbours.size() % 2 == 0) median = 0.5 * (median + *std::max_element(neighbours.begin(), middle));
      spike = conditions[i] >= *std::max_element(neighbours.begin(), neighbours.end()) &&
              conditions[i] > kSpikeRatio * median;
    }
    if (spike || conditions[i] > kLargeCondition) flagged.push_back({i, spike ? median : 0.0});
  }
  return flagged;
}

}  // namespace bemgen
