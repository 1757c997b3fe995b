// Which frequencies of a run had an ill-conditioned system (issue #16): bemgen reports them, and
// still writes every frequency. Frequencies in rad/s; condition numbers are LAPACK's 1-norm
// estimates κ₁ (dimensionless), one per frequency (the worst symmetry class's).
//
// Why two rules: a second-kind equation like the source method's is well conditioned (κ ~ 5–500,
// growing slowly with the frequency, faster with the lid) except near an irregular frequency,
// where κ rises in a narrow spike (the truncated cylinder of examples/cylinder: 7 → 410 at
// ω = 4.90 rad/s). A fixed threshold would miss the spike or flag the lid's smooth growth, so the
// spike is found against its neighbours: a local maximum above twice the median of the condition
// numbers within 10 % of its ω. Beyond κ = 10⁸ the double-precision results have lost half their
// digits, whatever the neighbours.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace bemgen {

constexpr double kSpikeRatio = 2.0;      ///< κ against the median of its neighbours
constexpr double kSpikeWindow = 0.1;     ///< the neighbours: |ω' − ω| ≤ 0.1 ω
constexpr double kLargeCondition = 1e8;  ///< half of double precision's 16 digits

struct IllConditioned {
  std::size_t index = 0;          ///< into the frequencies given
  double neighbour_median = 0.0;  ///< of the neighbours' κ (0 when flagged by κ > 10⁸ alone)
};

/// The ill-conditioned ones of `conditions[i]` at `omegas[i]` (rad/s, finite frequencies, any order).
std::vector<IllConditioned> ill_conditioned(std::span<const double> omegas, std::span<const double> conditions);

}  // namespace bemgen
