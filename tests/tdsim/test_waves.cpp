// Waves against closed forms: linear dispersion, regular-wave elevation and kinematics (Airy), a
// 3-hour JONSWAP sea's Hs and Tp (issue #5), and a given elevation record reproduced.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "../meshes/helpers.hpp"
#include "meshes/error.hpp"
#include "tdsim/waves.hpp"

namespace {
constexpr double pi = std::numbers::pi, g = 9.80665;
}

TEST(Waves, DispersionRelation) {
  EXPECT_DOUBLE_EQ(tdsim::wavenumber(1.0, INFINITY, g), 1.0 / g);
  for (double h : {5.0, 50.0, 320.0}) {
    for (double omega : {0.05, 0.3, 1.0, 3.0}) {
      const double k = tdsim::wavenumber(omega, h, g);
      EXPECT_NEAR(g * k * std::tanh(k * h), omega * omega, 1e-12 * omega * omega) << h << " " << omega;
    }
  }
  // Shallow water: k → ω/√(gh).
  EXPECT_NEAR(tdsim::wavenumber(0.01, 10.0, g), 0.01 / std::sqrt(g * 10.0), 1e-4 * 0.01 / std::sqrt(g * 10.0));
}

TEST(Waves, RegularWaveIsAiry) {
  tdsim::Waves w;
  w.type = tdsim::Waves::Type::Regular;
  w.height = 2.0;
  w.period = 10.0;
  w.heading_deg = 30.0;
  const tdsim::WaveField field(w, 600.0, 0.0, INFINITY, g);
  const double omega = 2.0 * pi / 10.0, k = omega * omega / g;
  const Eigen::Vector3d p(10.0, 5.0, -8.0);
  const auto series = field.sample(4, [&](double om, Eigen::Ref<Eigen::VectorXcd> out) {
    out[0] = field.elevation_transfer(om, 0.0, 0.0);
    out.tail<3>() = field.velocity_transfer(om, p);
  });
  const double phase_shift = k * (p.x() * std::cos(pi / 6) + p.y() * std::sin(pi / 6));
  for (double t : {0.0, 3.3, 17.1, 599.0}) {
    EXPECT_NEAR(series.at(t, 0), std::cos(omega * t), 1e-5);
    const double u = omega * std::exp(k * p.z()) * std::cos(omega * t - phase_shift);
    EXPECT_NEAR(series.at(t, 1), u * std::cos(pi / 6), 1e-5);
    EXPECT_NEAR(series.at(t, 2), u * std::sin(pi / 6), 1e-5);
    EXPECT_NEAR(series.at(t, 3), -omega * std::exp(k * p.z()) * std::sin(omega * t - phase_shift), 1e-5);
  }
}

TEST(Waves, RampStartsAtZero) {
  tdsim::Waves w;
  w.type = tdsim::Waves::Type::Regular;
  w.height = 2.0;
  w.period = 10.0;
  const tdsim::WaveField field(w, 100.0, 20.0, INFINITY, g);
  EXPECT_DOUBLE_EQ(field.ramp(0.0), 0.0);
  EXPECT_DOUBLE_EQ(field.ramp(10.0), 0.5);
  EXPECT_DOUBLE_EQ(field.ramp(25.0), 1.0);
}

// Hs = 4σ_η of the record within 2 %, and the record's periodogram peak within one bin of Tp.
TEST(Waves, JonswapSeaReproducesHsAndTp) {
  tdsim::Waves w;
  w.type = tdsim::Waves::Type::Jonswap;
  w.hs = 3.6;
  w.tp = 10.2;
  w.gamma = 3.3;
  w.seed = 7;
  const double duration = 10800.0;
  const tdsim::WaveField field(w, duration, 0.0, INFINITY, g);
  const auto eta = field.sample(
      1, [&](double om, Eigen::Ref<Eigen::VectorXcd> out) { out[0] = field.elevation_transfer(om, 0.0, 0.0); });
  double sum = 0.0, squares = 0.0;
  const double dt = 0.25;
  const auto n = static_cast<long>(duration / dt);
  std::vector<double> record;
  for (long i = 0; i < n; ++i) {
    const double v = eta.at(i * dt, 0);
    record.push_back(v);
    sum += v;
    squares += v * v;
  }
  const double mean = sum / n, hs = 4.0 * std::sqrt(squares / n - mean * mean);
  EXPECT_NEAR(hs, 3.6, 0.02 * 3.6);
  // Periodogram on the wave grid's own bins (Δω = 2π/3 h): the peak bin.
  const double dw = 2.0 * pi / duration, wp = 2.0 * pi / 10.2;
  double best = 0.0, peak = 0.0;
  for (int k = static_cast<int>(0.5 * wp / dw); k < static_cast<int>(2.0 * wp / dw); ++k) {
    std::complex<double> c = 0.0;
    for (long i = 0; i < n; ++i)
      c += record[static_cast<std::size_t>(i)] * std::exp(std::complex<double>(0, -k * dw * i * dt));
    if (std::abs(c) > best) best = std::abs(c), peak = k * dw;
  }
  // Within one bin of the wave grid (Δω = 2π/3 h = 5.8e-4 rad/s).
  EXPECT_NEAR(peak, wp, dw);
}

TEST(Waves, ElevationRecordIsReproduced) {
  const auto dir = test::scratch_dir("tdsim-elevation");
  {
    std::ofstream f(dir / "eta.txt");
    f << "# t eta\n";
    for (int i = 0; i <= 4000; ++i) {
      const double t = i * 0.05;
      f << t << ' ' << 0.7 * std::cos(0.6 * t + 0.3) + 0.2 * std::sin(1.3 * t) << '\n';
    }
  }
  tdsim::Waves w;
  w.type = tdsim::Waves::Type::Elevation;
  w.file = dir / "eta.txt";
  const tdsim::WaveField field(w, 200.0, 0.0, INFINITY, g);
  const auto eta = field.sample(
      1, [&](double om, Eigen::Ref<Eigen::VectorXcd> out) { out[0] = field.elevation_transfer(om, 0.0, 0.0); });
  for (double t : {1.0, 50.025, 123.4}) {
    EXPECT_NEAR(eta.at(t, 0), 0.7 * std::cos(0.6 * t + 0.3) + 0.2 * std::sin(1.3 * t), 1e-3) << t;
  }
  tdsim::Waves longer = w;
  EXPECT_THROW(tdsim::WaveField(longer, 500.0, 0.0, INFINITY, g), meshes::InputError);
}
