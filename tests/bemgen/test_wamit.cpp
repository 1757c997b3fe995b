// WAMIT output: the same column layout as the real WAMIT files of the OC3 spar
// (../shared/data/oc3, skipped when absent), WAMIT's number format, and the ULEN exponents.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>

#include "bemgen/wamit.hpp"
#include "helpers.hpp"

namespace {

bemgen::WamitDatabase two_mode_database(double ulen) {
  bemgen::WamitDatabase db;
  db.rotational = {false, true};
  db.ulen = ulen;
  Eigen::MatrixXd a(2, 2), b(2, 2);
  a << 1000.0, -500.0, -500.0, 8000.0;
  b << 10.0, 2.0, 2.0, 40.0;
  db.radiation = {{0.0, a, Eigen::MatrixXd::Zero(2, 2)}, {1.0, a, b}};
  Eigen::MatrixXcd x(2, 1);
  x << std::complex<double>(3000.0, -4000.0), std::complex<double>(0.0, 20000.0);
  db.excitation = {{1.0, {30.0}, x}};
  db.stiffness = Eigen::Matrix2d::Identity() * 5000.0;
  return db;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// Column ends of a line (where a field stops), the layout a fixed-format reader relies on.
std::vector<std::size_t> field_ends(const std::string& line) {
  std::vector<std::size_t> ends;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] != ' ' && line[i] != '\r' && (i + 1 == line.size() || line[i + 1] == ' ' || line[i + 1] == '\r')) {
      ends.push_back(i);
    }
  }
  return ends;
}

TEST(Wamit, FortranNumberFormat) {
  EXPECT_EQ(bemgen::fortran_e(-1.0), "-0.100000E+01");
  EXPECT_EQ(bemgen::fortran_e(125.6637), " 0.125664E+03");
  EXPECT_EQ(bemgen::fortran_e(0.0), " 0.000000E+00");
  EXPECT_EQ(bemgen::fortran_e(0.9999999), " 0.100000E+01");
  EXPECT_EQ(bemgen::fortran_e(-180.0), "-0.180000E+03");
  EXPECT_EQ(bemgen::wamit_period(0.0), -1.0);
  EXPECT_EQ(bemgen::wamit_period(std::numeric_limits<double>::infinity()), 0.0);
}

TEST(Wamit, SameColumnsAsRealWamitFiles) {
  const auto data = test::shared_data();
  if (data.empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto db = two_mode_database(1.0);
  std::ostringstream one, three, hst;
  bemgen::write_wamit_1(one, db);
  bemgen::write_wamit_3(three, db);
  bemgen::write_wamit_hst(hst, db);
  const auto read_first = [&](const char* name, int skip) {
    std::ifstream in(data / "oc3" / name);
    std::string line;
    for (int k = 0; k <= skip; ++k) std::getline(in, line);
    return line;
  };
  // PER = −1 lines (4 fields), finite-period lines (5 fields), .3 and .hst lines.
  EXPECT_EQ(field_ends(first_line(one.str())), field_ends(read_first("Spar.1", 0)));
  std::string finite_line;
  std::istringstream lines(one.str());
  while (std::getline(lines, finite_line) && finite_line.rfind(" -0.1", 0) == 0) {
  }
  std::ifstream real1(data / "oc3/Spar.1");
  std::string real_finite;
  while (std::getline(real1, real_finite) && field_ends(real_finite).size() != 5) {
  }
  EXPECT_EQ(field_ends(finite_line), field_ends(real_finite));
  EXPECT_EQ(field_ends(first_line(three.str())), field_ends(read_first("Spar.3", 0)));
  EXPECT_EQ(field_ends(first_line(hst.str())), field_ends(read_first("Spar.hst", 0)));
}

TEST(Wamit, NondimensionalisedWithUlenExponents) {
  // WAMIT manual: Ā = A/(ρL^k), B̄ = B/(ρωL^k), k = 3, 4, 5; X̄ = X/(ρgL^m), m = 2, 3; C̄ = C/(ρgL^(k−1)).
  const double L = 2.0, rho = 1025.0, g = 9.80665;
  const auto db = two_mode_database(L);
  std::ostringstream one, three, hst;
  bemgen::write_wamit_1(one, db);
  bemgen::write_wamit_3(three, db);
  bemgen::write_wamit_hst(hst, db);
  std::istringstream in1(one.str());
  double per, a, b;
  int i, j;
  std::string line;
  std::vector<std::tuple<double, int, int, double, double>> rows;
  while (std::getline(in1, line)) {
    std::istringstream fields(line);
    fields >> per >> i >> j >> a;
    b = 0.0;
    fields >> b;
    rows.emplace_back(per, i, j, a, b);
  }
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_NEAR(std::get<3>(rows[1]), -500.0 / (rho * std::pow(L, 4)),
              1e-6 * std::abs(-500.0 / (rho * std::pow(L, 4))));  // ω = 0, (1, 2)
  const auto& finite22 = rows[7];
  EXPECT_NEAR(std::get<0>(finite22), 2 * std::numbers::pi, 1e-5);
  EXPECT_NEAR(std::get<3>(finite22), 8000.0 / (rho * std::pow(L, 5)), 1e-6 * std::abs(8000.0 / (rho * std::pow(L, 5))));
  EXPECT_NEAR(std::get<4>(finite22), 40.0 / (rho * 1.0 * std::pow(L, 5)), 1e-6 * 40.0 / (rho * std::pow(L, 5)));
  std::istringstream in3(three.str());
  double beta, modulus, phase, re, im;
  in3 >> per >> beta >> i >> modulus >> phase >> re >> im;
  EXPECT_NEAR(beta, 30.0, 1e-6 * std::abs(30.0));
  EXPECT_NEAR(modulus, 5000.0 / (rho * g * L * L), 1e-6 * std::abs(5000.0 / (rho * g * L * L)));
  EXPECT_NEAR(phase, std::atan2(-4000.0, 3000.0) * 180 / std::numbers::pi, 1e-4);  // degrees, 7 digits
  in3 >> per >> beta >> i >> modulus >> phase >> re >> im;
  EXPECT_NEAR(im, 20000.0 / (rho * g * L * L * L), 1e-6 * std::abs(20000.0 / (rho * g * L * L * L)));
  std::istringstream inh(hst.str());
  double c;
  inh >> i >> j >> c;
  EXPECT_NEAR(c, 5000.0 / (rho * g * L * L), 1e-6 * std::abs(5000.0 / (rho * g * L * L)));
}

}  // namespace
