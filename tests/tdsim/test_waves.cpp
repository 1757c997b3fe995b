// Waves against closed forms: linear dispersion, regular-wave elevation and kinematics (Airy), a
// 3-hour JONSWAP sea's Hs and Tp (issue #5), a given elevation record reproduced, used as given (the
// spectral definition's responses away from the record's ends, no wrap-around), and the memory limit.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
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

// The record comes back less its mean level (tdsim's hydrostatics are about the still-water level),
// here 0.25 m of offset plus what the cosines leave over the 200 s.
TEST(Waves, ElevationRecordIsReproduced) {
  const auto dir = test::scratch_dir("tdsim-elevation");
  const auto record = [](double t) { return 0.25 + 0.7 * std::cos(0.6 * t + 0.3) + 0.2 * std::sin(1.3 * t); };
  double mean = 0.0;
  {
    std::ofstream f(dir / "eta.txt");
    f << "# t eta\n";
    for (int i = 0; i <= 4000; ++i) {
      const double t = i * 0.05;
      f << fmt::format("{} {:.17g}\n", t, record(t));
      mean += record(t) / 4001.0;
    }
  }
  tdsim::Waves w;
  w.type = tdsim::Waves::Type::Elevation;
  w.file = dir / "eta.txt";
  const tdsim::WaveField field(w, 200.0, 0.0, INFINITY, g);
  const auto eta = field.sample(
      1, [&](double om, Eigen::Ref<Eigen::VectorXcd> out) { out[0] = field.elevation_transfer(om, 0.0, 0.0); });
  EXPECT_NEAR(field.record_mean(), mean, 1e-12);
  for (double t : {1.0, 50.025, 123.4}) EXPECT_NEAR(eta.at(t, 0), record(t) - mean, 1e-3) << t;
  try {
    const tdsim::WaveField longer(w, 500.0, 0.0, INFINITY, g);
    ADD_FAILURE() << "a run longer than the record was accepted";
  } catch (const meshes::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("eta.txt"), std::string::npos) << message;
    EXPECT_NE(message.find("spans 0 .. 200 s but the run needs 0 .. 500 s"), std::string::npos) << message;
  }
  // One near-duplicate time would make the record's finest interval 1e-7 s: refused, not allocated.
  {
    std::ofstream f(dir / "eta.txt", std::ios::app);
    f << "200.0000001 0.0\n";
  }
  try {
    const tdsim::WaveField uneven(w, 200.0, 0.0, INFINITY, g);
    ADD_FAILURE() << "a record with a 1e-7 s interval was accepted";
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("resample the record evenly"), std::string::npos) << e.what();
  }
}

namespace {

/// Writes η(t) at t = t0, t0 + dt, …, t1 with full precision.
std::filesystem::path write_record(const std::string& name, double t0, double t1, double dt,
                                   const std::function<double(double)>& eta) {
  const auto path = test::scratch_dir("tdsim-" + name) / "eta.txt";
  std::ofstream f(path);
  for (long i = 0; t0 + i * dt <= t1 + 1e-9; ++i) f << fmt::format("{:.17g} {:.17g}\n", t0 + i * dt, eta(t0 + i * dt));
  return path;
}

tdsim::Waves record_waves(const std::filesystem::path& file) {
  tdsim::Waves w;
  w.type = tdsim::Waves::Type::Elevation;
  w.file = file;
  return w;
}

/// The elevation 60 m down-wave and the velocity 5 m below the origin: responses with a delay and
/// a non-causal transfer function of the elevation at the origin.
tdsim::WaveField::Responses kinematics(const tdsim::WaveField& field) {
  return field.sample(4, [&](double om, Eigen::Ref<Eigen::VectorXcd> out) {
    out[0] = field.elevation_transfer(om, 60.0, 0.0);
    out.tail<3>() = field.velocity_transfer(om, Eigen::Vector3d(0.0, 0.0, -5.0));
  });
}

}  // namespace

// A record written from a regular wave and from a JONSWAP sea gives, away from the record's ends,
// the same responses as the spectral definition it came from (two independent routes to one sea);
// the record starts before the run, which the run's start then sees as its past.
TEST(Waves, ElevationRecordGivesTheResponsesOfTheSeaItCameFrom) {
  const double duration = 800.0;
  tdsim::Waves regular;
  regular.type = tdsim::Waves::Type::Regular;
  regular.height = 2.0;
  regular.period = 9.0;
  tdsim::Waves sea;
  sea.type = tdsim::Waves::Type::Jonswap;
  sea.hs = 3.0;
  sea.tp = 8.0;
  sea.seed = 3;
  for (const auto& waves : {regular, sea}) {
    const tdsim::WaveField spectral(waves, duration, 0.0, INFINITY, g);
    const auto origin = spectral.sample(
        1, [&](double om, Eigen::Ref<Eigen::VectorXcd> out) { out[0] = spectral.elevation_transfer(om, 0.0, 0.0); });
    // From 300 s before the run: what a record's abrupt start sends down-wave (its short waves
    // travel at g/(2ω), 60 m in ≤ 380 s below the record's Nyquist frequency) is past by t = 200 s.
    const auto file = write_record("record-of-a-sea", -300.0, duration, 0.1, [&](double t) { return origin.at(t, 0); });
    const tdsim::WaveField recorded(record_waves(file), duration, 0.0, INFINITY, g);
    const auto expected = kinematics(spectral), got = kinematics(recorded);
    double worst = 0.0, largest = 0.0;
    for (double t = 200.0; t <= 600.0; t += 0.37) {
      for (int r = 0; r < 4; ++r) {
        worst = std::max(worst, std::abs(got.at(t, r) - expected.at(t, r)));
        largest = std::max(largest, std::abs(expected.at(t, r)));
      }
    }
    EXPECT_GT(largest, 0.5);
    EXPECT_LT(worst, 1e-3 * largest) << (waves.type == tdsim::Waves::Type::Regular ? "regular" : "jonswap");
  }
}

// A wave group at the record's end reaches a point 300 m down-wave after the run (group velocity
// g/(2ω) = 6.1 m/s at 0.8 rad/s: 49 s later); it must not wrap round to the run's start, and the same
// group does show 300 m up-wave, 49 s earlier.
TEST(Waves, ElevationRecordDoesNotWrapAround) {
  const double duration = 400.0, omega = 0.8, centre = 370.0;
  const auto file = write_record("record-with-a-group", 0.0, duration, 0.1, [&](double t) {
    return std::exp(-std::pow((t - centre) / 10.0, 2)) * std::cos(omega * t);
  });
  const tdsim::WaveField field(record_waves(file), duration, 0.0, INFINITY, g);
  const auto points = field.sample(2, [&](double om, Eigen::Ref<Eigen::VectorXcd> out) {
    out[0] = field.elevation_transfer(om, 300.0, 0.0);
    out[1] = field.elevation_transfer(om, -300.0, 0.0);
  });
  double at_start = 0.0, up_wave = 0.0;
  for (double t = 0.0; t <= 200.0; t += 0.1) at_start = std::max(at_start, std::abs(points.at(t, 0)));
  for (double t = 300.0; t <= 340.0; t += 0.1) up_wave = std::max(up_wave, std::abs(points.at(t, 1)));
  EXPECT_LT(at_start, 1e-4);
  EXPECT_GT(up_wave, 0.3);
  // Only the run's window of the zero-padded grid is kept.
  EXPECT_LT(points.values.size(), 2u * static_cast<std::size_t>(points.period_samples) * 2u / 3u);
  EXPECT_THROW(points.at(2.0 * duration, 0), meshes::Error);
}

// A short peak period over a long run asks for many samples: refused before allocating, with what to
// change; under the limit the same sampling holds what it reports.
TEST(Waves, SamplingMemoryIsLimited) {
  tdsim::Waves w;
  w.type = tdsim::Waves::Type::Jonswap;
  w.hs = 1.0;
  w.tp = 0.5;
  w.memory_limit_mb = 64.0;
  const tdsim::WaveField field(w, 10800.0, 0.0, INFINITY, g);
  const auto transfer = [&](double, Eigen::Ref<Eigen::VectorXcd> out) { out.setOnes(); };
  try {
    field.sample(7, transfer);
    ADD_FAILURE() << "a sampling above the memory limit was accepted";
  } catch (const meshes::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("above waves.memory_limit_mb = 64"), std::string::npos) << message;
    EXPECT_NE(message.find("omega_max"), std::string::npos) << message;
  }
  EXPECT_EQ(field.sampled_bytes(), 0u);
  // 128 samples per period of 5 ω_p over 600 s, 7 responses of 8 bytes.
  const tdsim::WaveField shorter(w, 600.0, 0.0, INFINITY, g);
  const auto series = shorter.sample(7, transfer);
  const double expected = 600.0 / (2.0 * pi / (5.0 * 2.0 * pi / 0.5) / 128.0) * 7 * 8;
  EXPECT_NEAR(static_cast<double>(shorter.sampled_bytes()), expected, 0.01 * expected);
  EXPECT_EQ(shorter.sampled_bytes(), series.values.size() * sizeof(double));
}
