// Splitting problems across MPI ranks and the byte form of their results: every problem on exactly
// one rank, shares within one of each other, and results that come back bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "bemgen/distribute.hpp"

namespace {

using namespace bemgen;

TEST(Distribute, EveryProblemOnExactlyOneRankAndSharesBalanced) {
  for (int ranks : {1, 2, 3, 7}) {
    for (std::size_t problems : {0, 1, 2, 5, 12, 61}) {
      std::vector<int> owner(problems, -1);
      std::size_t smallest = problems, largest = 0;
      for (int rank = 0; rank < ranks; ++rank) {
        const auto share = problems_of_rank(problems, rank, ranks);
        smallest = std::min(smallest, share.size());
        largest = std::max(largest, share.size());
        for (std::size_t k : share) {
          ASSERT_LT(k, problems);
          EXPECT_EQ(owner[k], -1) << "problem " << k << " on two ranks";
          owner[k] = rank;
        }
      }
      for (std::size_t k = 0; k < problems; ++k) EXPECT_GE(owner[k], 0) << "problem " << k << " on no rank";
      EXPECT_LE(largest - smallest, 1u) << problems << " problems on " << ranks << " ranks";
      if (ranks >= 2 && problems >= 2) {
        EXPECT_NE(owner[0], owner[1]);  // the two limits, listed first
      }
    }
  }
  EXPECT_THROW(problems_of_rank(4, 2, 2), std::invalid_argument);
}

// Values that print differently in the last bit would change the WAMIT files: check the bits.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <typename Matrix>
void expect_same_bits(const Matrix& a, const Matrix& b) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  const auto* x = reinterpret_cast<const double*>(a.data());
  const auto* y = reinterpret_cast<const double*>(b.data());
  const auto doubles = a.size() * static_cast<Eigen::Index>(sizeof(typename Matrix::Scalar) / sizeof(double));
  for (Eigen::Index k = 0; k < doubles; ++k) EXPECT_TRUE(same_bits(x[k], y[k])) << k;
}

TEST(Distribute, OutcomesSurvivePackingBitForBit) {
  std::vector<Outcome> sent(3);
  sent[0].index = 4;
  sent[0].result.problem = {Problem::Kind::Finite, 0.1 + 0.2, {0.0, std::acos(-1.0) / 3}};
  sent[0].result.added_mass = Eigen::MatrixXd::Random(7, 7) * 1e6;
  sent[0].result.damping = Eigen::MatrixXd::Random(7, 7);
  sent[0].result.damping(2, 3) = -0.0;
  sent[0].result.excitation = Eigen::MatrixXcd::Random(7, 2);
  sent[0].result.froude_krylov = Eigen::MatrixXcd::Random(7, 2);
  sent[0].result.scattering = Eigen::MatrixXcd::Random(7, 2);
  sent[0].result.haskind = Eigen::MatrixXcd::Random(7, 2);
  sent[0].result.assembly_seconds = 1.25;
  sent[0].result.solve_seconds = 1.0 / 3.0;
  sent[0].result.reciprocal_condition = 1.0 / 7.0;
  sent[1].index = 1;
  sent[1].result.problem = {Problem::Kind::Infinite, std::numeric_limits<double>::infinity(), {}};
  sent[1].result.added_mass = Eigen::MatrixXd::Random(7, 7);
  sent[1].result.damping = Eigen::MatrixXd::Zero(7, 7);
  sent[2].index = 9;
  sent[2].error = "the influence matrix is singular";
  sent[2].result.problem = {Problem::Kind::Finite, 2.0, {0.0}};

  const auto received = unpack(pack(sent));
  ASSERT_EQ(received.size(), sent.size());
  for (std::size_t k = 0; k < sent.size(); ++k) {
    const auto &a = sent[k].result, &b = received[k].result;
    EXPECT_EQ(received[k].index, sent[k].index);
    EXPECT_EQ(received[k].error, sent[k].error);
    EXPECT_EQ(b.problem.kind, a.problem.kind);
    EXPECT_TRUE(same_bits(b.problem.omega, a.problem.omega));
    ASSERT_EQ(b.problem.headings_rad.size(), a.problem.headings_rad.size());
    for (std::size_t h = 0; h < a.problem.headings_rad.size(); ++h)
      EXPECT_TRUE(same_bits(b.problem.headings_rad[h], a.problem.headings_rad[h]));
    expect_same_bits(b.added_mass, a.added_mass);
    expect_same_bits(b.damping, a.damping);
    expect_same_bits(b.excitation, a.excitation);
    expect_same_bits(b.froude_krylov, a.froude_krylov);
    expect_same_bits(b.scattering, a.scattering);
    expect_same_bits(b.haskind, a.haskind);
    EXPECT_TRUE(same_bits(b.assembly_seconds, a.assembly_seconds));
    EXPECT_TRUE(same_bits(b.solve_seconds, a.solve_seconds));
    EXPECT_TRUE(same_bits(b.reciprocal_condition, a.reciprocal_condition));
  }
  EXPECT_TRUE(unpack({}).empty());
}

TEST(Distribute, TruncatedBytesAreRefused) {
  std::vector<Outcome> sent(1);
  sent[0].result.added_mass = Eigen::MatrixXd::Ones(6, 6);
  auto bytes = pack(sent);
  bytes.resize(bytes.size() - 5);
  EXPECT_THROW(unpack(bytes), std::runtime_error);
}

}  // namespace
