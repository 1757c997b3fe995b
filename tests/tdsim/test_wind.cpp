// Wind fields against closed forms and the standard they implement. The Kaimal generator against
// IEC 61400-1 ed. 3 (§6.3.1 normal turbulence model, annex B Kaimal spectra and the exponential
// coherence) as TurbSim's IEC model reads it (Jonkman 2009, TurbSim user's guide, NREL/TP-500-46198):
// the hub's σ, the spectra per octave band and the u coherence at three separations, averaged over
// seeds where the estimate is statistical. The .bts file written and read back (to its int16
// quantisation), Taylor's frozen turbulence and the grid's interpolation, steady and sheared wind,
// and bad input — each one sentence naming the file.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <random>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "../meshes/helpers.hpp"
#include "meshes/error.hpp"
#include "tdsim/wind/bts_file.hpp"
#include "tdsim/wind/kaimal.hpp"
#include "tdsim/wind/wind_field.hpp"

namespace {

constexpr double pi = std::numbers::pi;

/// The paper's case: class B, 11 m/s at a 90 m hub, on a small grid over a long record (3600 s at
/// 0.1 s: the 10-minute record's missing low frequencies would take ~5 % off σu).
tdsim::KaimalTurbulence paper_case(int ny, int nz, double width, double height, std::uint64_t seed) {
  tdsim::KaimalTurbulence r;
  r.turbulence_class = tdsim::TurbulenceClass::B;
  r.hub_speed = 11.0;
  r.hub_height = 90.0;
  r.ny = ny;
  r.nz = nz;
  r.width = width;
  r.height = height;
  r.time_step = 0.1;
  r.duration = 3600.0;
  r.seed = seed;
  return r;
}

/// The Fourier coefficients X_k = Σ x_n e^{−2πikn/N} of one component's series at grid point (iy, iz).
std::vector<std::complex<double>> spectrum(const tdsim::WindGrid& g, int iy, int iz, int component) {
  std::vector<double> series(static_cast<std::size_t>(g.nt));
  for (int t = 0; t < g.nt; ++t) series[t] = g.at(t, iz, iy, component);
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> out;
  fft.fwd(out, series);
  return out;
}

double standard_deviation(const tdsim::WindGrid& g, int iy, int iz, int component) {
  double sum = 0.0, squares = 0.0;
  for (int t = 0; t < g.nt; ++t) {
    const double v = g.at(t, iz, iy, component);
    sum += v;
    squares += v * v;
  }
  const double mean = sum / g.nt;
  return std::sqrt(squares / g.nt - mean * mean);
}

/// `call` throws an InputError of one sentence (no line break) that holds every one of `phrases`.
template <class F>
void expect_input_error(F&& call, const std::vector<std::string>& phrases) {
  try {
    call();
    ADD_FAILURE() << "no error for " << phrases.front();
  } catch (const meshes::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    for (const auto& phrase : phrases) EXPECT_NE(message.find(phrase), std::string::npos) << phrase << ": " << message;
  }
}

/// A small periodic grid with random velocities.
tdsim::WindGrid random_grid(bool periodic) {
  tdsim::WindGrid g;
  g.ny = 5;
  g.nz = 4;
  g.nt = 40;
  g.dy = 10.0;
  g.dz = 8.0;
  g.dt = 0.25;
  g.hub_speed = 10.0;
  g.hub_height = 90.0;
  g.bottom = 78.0;
  g.periodic = periodic;
  g.description = "test";
  std::mt19937_64 random(3);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  g.velocity.resize(static_cast<std::size_t>(3 * g.ny * g.nz * g.nt));
  for (float& v : g.velocity) v = normal(random);
  return g;
}

}  // namespace

TEST(Wind, SteadyAndShearAreTheirClosedForms) {
  const tdsim::SteadyWind steady(11.0, 30.0);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 90), Eigen::Vector3d(-50, 20, 3)}) {
    const Eigen::Vector3d v = steady.velocity(12.5, p);
    EXPECT_NEAR(v.x(), 11.0 * std::cos(pi / 6.0), 1e-12);
    EXPECT_NEAR(v.y(), 11.0 * std::sin(pi / 6.0), 1e-12);
    EXPECT_EQ(v.z(), 0.0);
  }
  const tdsim::PowerLawWind shear(11.0, 90.0, 0.2, 90.0);
  for (const double z : {10.0, 45.0, 90.0, 150.0}) {
    const Eigen::Vector3d v = shear.velocity(0.0, {5.0, -3.0, z});
    EXPECT_NEAR(v.x(), 0.0, 1e-12);
    EXPECT_NEAR(v.y(), 11.0 * std::pow(z / 90.0, 0.2), 1e-12) << z;
  }
  EXPECT_EQ(shear.velocity(0.0, {0.0, 0.0, -1.0}), Eigen::Vector3d::Zero());  // no wind under water
}

TEST(Wind, IecParametersAreTheStandards) {
  // §6.3.1: σ1 = I_ref (0.75 V_hub + 5.6), class B I_ref = 0.14; Λ1 = 42 m above a 60 m hub.
  const tdsim::IecTurbulence iec = tdsim::iec_turbulence(tdsim::TurbulenceClass::B, 11.0, 90.0);
  EXPECT_NEAR(iec.sigma[0], 1.939, 1e-12);
  EXPECT_NEAR(iec.sigma[1], 0.8 * 1.939, 1e-12);
  EXPECT_NEAR(iec.sigma[2], 0.5 * 1.939, 1e-12);
  EXPECT_NEAR(iec.length[0], 340.2, 1e-9);
  EXPECT_NEAR(iec.length[1], 113.4, 1e-9);
  EXPECT_NEAR(iec.length[2], 27.72, 1e-9);
  EXPECT_NEAR(iec.coherence_length, 340.2, 1e-9);
  EXPECT_NEAR(tdsim::iec_turbulence(tdsim::TurbulenceClass::A, 11.0, 40.0).length[0], 8.1 * 28.0, 1e-9);
  // Each Kaimal spectrum's integral is its σ² (∫ 4σ²T/(1 + 6fT)^(5/3) df = σ²): midpoint rule in log f.
  for (int c = 0; c < 3; ++c) {
    double integral = 0.0;
    for (double lf = -8.0; lf < 4.0; lf += 1e-3) {
      const double f = std::pow(10.0, lf + 5e-4);
      integral += tdsim::kaimal_density(iec, c, f) * f * std::log(10.0) * 1e-3;
    }
    EXPECT_NEAR(integral, iec.sigma[c] * iec.sigma[c], 1e-3 * iec.sigma[c] * iec.sigma[c]) << c;
  }
  EXPECT_NEAR(tdsim::iec_coherence(iec, 0.1, 10.0), std::exp(-12.0 * std::hypot(0.1 * 10.0 / 11.0, 1.2 / 340.2)),
              1e-15);
}

TEST(Wind, KaimalHubSigmaIsIec) {
  // The hub (the grid's centre) has the Kaimal amplitudes exactly, v and w every point: their σ² is the
  // spectrum's sum on the frequency grid. Against σ1 = 1.939 m/s (and σ2, σ3) within 5 %: an hour's
  // record lacks little below 1/3600 Hz; the 5 Hz Nyquist frequency takes 1 %, 2 % and 3 % off σu, σv, σw.
  const tdsim::IecTurbulence iec = tdsim::iec_turbulence(tdsim::TurbulenceClass::B, 11.0, 90.0);
  const tdsim::WindGrid g = tdsim::generate_kaimal(paper_case(5, 5, 40.0, 40.0, 7));
  EXPECT_EQ(g.nt, 36000);
  EXPECT_TRUE(g.periodic);
  const double df = 1.0 / (g.nt * g.dt);
  for (int c = 0; c < 3; ++c) {
    double variance = 0.0;
    for (int k = 1; k < g.nt / 2; ++k) variance += tdsim::kaimal_density(iec, c, k * df) * df;
    EXPECT_LT(test::relative_error(standard_deviation(g, 2, 2, c), std::sqrt(variance)), 1e-4) << c;
    if (c > 0) {
      EXPECT_LT(test::relative_error(standard_deviation(g, 0, 4, c), std::sqrt(variance)), 1e-4) << c;
    }
    EXPECT_LT(test::relative_error(standard_deviation(g, 2, 2, c), iec.sigma[c]), 0.05) << c;
  }
  EXPECT_LT(test::relative_error(standard_deviation(g, 2, 2, 0), 1.939), 0.05);
  double mean = 0.0;
  for (int t = 0; t < g.nt; ++t) mean += g.at(t, 2, 2, 0);
  EXPECT_NEAR(mean / g.nt, 11.0, 1e-4);
  double top = 0.0;
  for (int t = 0; t < g.nt; ++t) top += g.at(t, 4, 0, 0);
  EXPECT_NEAR(top / g.nt, 11.0 * std::pow(110.0 / 90.0, 0.2), 1e-4);  // the power-law mean profile
}

TEST(Wind, KaimalSpectraPerOctaveBand) {
  // Octave bands 0.04 … 5 Hz. At the hub and for v, w the spectrum is the target's (deterministic
  // amplitudes); u off the hub (Veers' mixing, random amplitudes) averaged over 8 seeds and 4 points
  // 10 m from the hub: 1152 bins in the lowest band per point, a statistical error of ~3 %.
  const tdsim::IecTurbulence iec = tdsim::iec_turbulence(tdsim::TurbulenceClass::B, 11.0, 90.0);
  const int seeds = 8;
  const std::vector<std::array<int, 2>> off_hub = {{1, 2}, {3, 2}, {2, 1}, {2, 3}};
  std::vector<double> bands;
  for (double f = 0.04; f < 5.0; f *= 2.0) bands.push_back(f);
  bands.push_back(5.0);
  std::vector<std::array<double, 4>> estimate(bands.size() - 1, {0.0, 0.0, 0.0, 0.0});  // hub u, v, w; off-hub u
  std::vector<std::array<double, 3>> model(bands.size() - 1, {0.0, 0.0, 0.0});
  double df = 0.0;
  for (int s = 0; s < seeds; ++s) {
    const tdsim::WindGrid g = tdsim::generate_kaimal(paper_case(5, 5, 40.0, 40.0, 100 + s));
    const double n = g.nt;
    df = 1.0 / (n * g.dt);
    // One-sided density estimate 2 |X_k|² / (N² Δf).
    auto add = [&](const std::vector<std::complex<double>>& x, int slot, double weight) {
      for (std::size_t b = 0; b + 1 < bands.size(); ++b) {
        for (auto k = static_cast<long>(std::ceil(bands[b] / df)); k * df < bands[b + 1]; ++k) {
          estimate[b][slot] += weight * 2.0 * std::norm(x[k]) / (n * n * df);
        }
      }
    };
    for (int c = 0; c < 3; ++c) add(spectrum(g, 2, 2, c), c, 1.0 / seeds);
    for (const auto& [iy, iz] : off_hub) add(spectrum(g, iy, iz, 0), 3, 1.0 / seeds / off_hub.size());
  }
  for (std::size_t b = 0; b + 1 < bands.size(); ++b) {
    for (auto k = static_cast<long>(std::ceil(bands[b] / df)); k * df < bands[b + 1]; ++k) {
      for (int c = 0; c < 3; ++c) model[b][c] += tdsim::kaimal_density(iec, c, k * df);
    }
    for (int c = 0; c < 3; ++c) {
      EXPECT_LT(test::relative_error(estimate[b][c], model[b][c]), 0.02) << "hub " << c << " " << bands[b] << " Hz";
    }
    EXPECT_LT(test::relative_error(estimate[b][3], model[b][0]), 0.10) << "off hub u " << bands[b] << " Hz";
  }
}

TEST(Wind, KaimalCoherenceIsIec) {
  // The u coherence Re Σ X₁X₂* / √(Σ|X₁|² Σ|X₂|²) between the hub and points 5 m across, 10 m up and
  // 18 m diagonally (15 m across, 10 m up), in the band [0.8, 1.25] f₀ around where the IEC model is
  // ~0.5 (f₀ = 0.63 m/s / r), over 16 seeds; against the model's density-weighted mean over those bins.
  const tdsim::IecTurbulence iec = tdsim::iec_turbulence(tdsim::TurbulenceClass::B, 11.0, 90.0);
  const int seeds = 16;
  const std::array<std::array<int, 2>, 3> offsets = {{{1, 0}, {0, 2}, {3, 2}}};  // 5 m grid steps from the hub
  auto separation = [&](int j) { return 5.0 * std::hypot(offsets[j][0], offsets[j][1]); };
  std::array<double, 3> cross{}, hub{}, other{};
  double df = 0.0;
  for (int s = 0; s < seeds; ++s) {
    const tdsim::WindGrid g = tdsim::generate_kaimal(paper_case(9, 5, 40.0, 20.0, 200 + s));
    df = 1.0 / (g.nt * g.dt);
    const auto x0 = spectrum(g, 4, 2, 0);
    for (int j = 0; j < 3; ++j) {
      const double f0 = 0.632 / separation(j);
      const auto x1 = spectrum(g, 4 + offsets[j][0], 2 + offsets[j][1], 0);
      for (auto k = static_cast<long>(std::ceil(0.8 * f0 / df)); k * df <= 1.25 * f0; ++k) {
        cross[j] += (x0[k] * std::conj(x1[k])).real();
        hub[j] += std::norm(x0[k]);
        other[j] += std::norm(x1[k]);
      }
    }
  }
  for (int j = 0; j < 3; ++j) {
    const double r = separation(j), f0 = 0.632 / r;
    double weighted = 0.0, weights = 0.0;
    for (auto k = static_cast<long>(std::ceil(0.8 * f0 / df)); k * df <= 1.25 * f0; ++k) {
      weighted += tdsim::kaimal_density(iec, 0, k * df) * tdsim::iec_coherence(iec, k * df, r);
      weights += tdsim::kaimal_density(iec, 0, k * df);
    }
    const double measured = cross[j] / std::sqrt(hub[j] * other[j]), expected = weighted / weights;
    EXPECT_NEAR(measured, expected, 0.1) << r << " m";
    EXPECT_GT(expected, 0.3);
    EXPECT_LT(expected, 0.7);
  }
}

TEST(Wind, BtsWrittenAndReadBack) {
  // Every velocity comes back within half an int16 step of its component's range, (max − min)/65535/2,
  // plus float32's rounding of the value read (≤ 1e-6 m/s at these speeds).
  tdsim::KaimalTurbulence r = paper_case(7, 5, 60.0, 40.0, 11);
  r.duration = 60.0;
  const tdsim::WindGrid g = tdsim::generate_kaimal(r);
  const auto path = test::scratch_dir("wind-bts") / "field.bts";
  tdsim::write_bts(path, g);
  EXPECT_EQ(std::filesystem::file_size(path), 70 + g.description.size() + 2 * g.velocity.size());
  const tdsim::WindGrid back = tdsim::read_bts(path);
  EXPECT_EQ(back.ny, g.ny);
  EXPECT_EQ(back.nz, g.nz);
  EXPECT_EQ(back.nt, g.nt);
  EXPECT_EQ(back.periodic, g.periodic);
  EXPECT_EQ(back.description, g.description);
  for (const auto& [a, b] : {std::pair{back.dy, g.dy},
                             {back.dz, g.dz},
                             {back.dt, g.dt},
                             {back.hub_speed, g.hub_speed},
                             {back.hub_height, g.hub_height},
                             {back.bottom, g.bottom}}) {
    EXPECT_EQ(a, static_cast<double>(static_cast<float>(b)));  // float32 in the file
  }
  for (int c = 0; c < 3; ++c) {
    float lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = c; i < g.velocity.size(); i += 3) {
      lo = std::min(lo, g.velocity[i]);
      hi = std::max(hi, g.velocity[i]);
    }
    const double half_step = 0.5 * (hi - lo) / 65535.0;
    double worst = 0.0;
    for (std::size_t i = c; i < g.velocity.size(); i += 3) {
      worst = std::max(worst, static_cast<double>(std::abs(back.velocity[i] - g.velocity[i])));
    }
    EXPECT_LE(worst, half_step + 1e-6) << c;
    EXPECT_GT(worst, 0.2 * half_step) << c;  // the quantisation is there: the file is int16
  }
}

TEST(Wind, BtsTowerPointsAreSkipped) {
  // A TurbSim file with 2 tower points per step after the grid reads as the same grid.
  tdsim::WindGrid g = random_grid(false);
  const auto dir = test::scratch_dir("wind-tower");
  tdsim::write_bts(dir / "plain.bts", g);
  std::ifstream in(dir / "plain.bts", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t head = 70 + g.description.size(), step = 2 * 3 * g.ny * g.nz;
  std::string towered = bytes.substr(0, head);
  const std::int32_t towers = 2;
  std::memcpy(towered.data() + 10, &towers, 4);
  for (int t = 0; t < g.nt; ++t) towered += bytes.substr(head + t * step, step) + std::string(12, '\x11');
  std::ofstream(dir / "tower.bts", std::ios::binary) << towered;
  const tdsim::WindGrid plain = tdsim::read_bts(dir / "plain.bts"), tower = tdsim::read_bts(dir / "tower.bts");
  EXPECT_EQ(plain.velocity, tower.velocity);
}

TEST(Wind, FullFieldInterpolatesAndAdvects) {
  // A field linear in y, z and time is reproduced exactly by the bilinear-in-space, linear-in-time
  // lookup; Taylor's hypothesis: a point x downstream sees the hub plane's signal x/U later.
  tdsim::WindGrid g = random_grid(true);
  auto linear = [](int c, double y, double z, double t) { return 1.0 + c + 0.05 * y - 0.03 * (z - 78.0) + 0.2 * t; };
  // Linear in time within one period (the wrap from the last plane to the first is not).
  for (int t = 0; t < g.nt; ++t) {
    for (int iz = 0; iz < g.nz; ++iz) {
      for (int iy = 0; iy < g.ny; ++iy) {
        for (int c = 0; c < 3; ++c)
          g.at(t, iz, iy, c) = static_cast<float>(linear(c, -20.0 + 10.0 * iy, 78.0 + 8.0 * iz, t * g.dt));
      }
    }
  }
  const tdsim::FullFieldWind linear_field(g, 0.0, "linear");
  for (const auto& [t, y, z] : {std::array{1.3, -17.0, 80.5}, {6.0, 20.0, 102.0}, {9.7, 3.3, 78.0}}) {
    const Eigen::Vector3d v = linear_field.velocity(t, {0.0, y, z});
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(v(c), linear(c, y, z, t), 1e-5) << t << " " << y << " " << z;
  }

  const tdsim::FullFieldWind random_field(random_grid(true), 0.0, "random");
  for (const double x : {-35.0, 12.0, 80.0}) {
    for (const double t : {0.0, 3.1, 17.9}) {
      const Eigen::Vector3d here = random_field.velocity(t, {x, 4.0, 90.0});
      const Eigen::Vector3d hub = random_field.velocity(t - x / 10.0, {0.0, 4.0, 90.0});
      EXPECT_LT((here - hub).norm(), 1e-6) << x << " " << t;
    }
  }
  // Periodic: one period later is the same wind.
  EXPECT_LT((random_field.velocity(2.2, {0, 1, 85}) - random_field.velocity(2.2 + 40 * 0.25, {0, 1, 85})).norm(), 1e-5);

  // The heading turns the field about z: the field blowing towards +y is the x one turned by 90°.
  const tdsim::FullFieldWind turned(random_grid(true), 90.0, "turned");
  const Eigen::Vector3d p(3.0, -7.0, 95.0);
  const Eigen::Vector3d local = random_field.velocity(1.7, {p.y(), -p.x(), p.z()});
  const Eigen::Vector3d v = turned.velocity(1.7, p);
  EXPECT_LT((v - Eigen::Vector3d(-local.y(), local.x(), local.z())).norm(), 1e-6);

  // Not periodic (TurbSim's usual file): t = 0 at x = 0 is the file's plane of (width/2)/U, as InflowWind.
  const tdsim::WindGrid plain = random_grid(false);
  const tdsim::FullFieldWind plain_field(plain, 0.0, "plain");
  const Eigen::Vector3d at_start = plain_field.velocity(0.0, {0.0, -20.0, 78.0});
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(at_start(c), plain.at(8, 0, 0, c), 1e-6);  // 20 m / 10 m/s = 8 steps
}

TEST(Wind, BadInputIsOneSentence) {
  const auto dir = test::scratch_dir("wind-bad");
  const tdsim::WindGrid g = random_grid(false);
  const auto good = dir / "good.bts";
  tdsim::write_bts(good, g);
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto variant = [&](const std::string& name, std::string content) {
    std::ofstream(dir / name, std::ios::binary) << content;
    return dir / name;
  };

  const auto truncated = variant("truncated.bts", bytes.substr(0, bytes.size() - 100));
  expect_input_error([&] { tdsim::read_bts(truncated); }, {truncated.string(), "truncated"});
  const auto header_only = variant("short.bts", bytes.substr(0, 30));
  expect_input_error([&] { tdsim::read_bts(header_only); }, {header_only.string(), "70-byte header"});
  std::string wrong = bytes;
  wrong[0] = 9;
  const auto wrong_id = variant("wrong-id.bts", wrong);
  expect_input_error([&] { tdsim::read_bts(wrong_id); }, {wrong_id.string(), "format ID 7", "its ID is 9"});
  std::string huge = bytes;
  const std::int32_t absurd = 2'000'000'000;
  std::memcpy(huge.data() + 2, &absurd, 4);  // nz: asks for terabytes, refused before any allocation
  const auto sizes = variant("sizes.bts", huge);
  expect_input_error([&] { tdsim::read_bts(sizes); }, {sizes.string(), "2000000000", "holds"});
  EXPECT_THROW(tdsim::read_bts(dir / "missing.bts"), meshes::IoError);

  const tdsim::FullFieldWind field(random_grid(true), 0.0, good.string());
  expect_input_error(
      [&] {
        field.velocity(1.0, {0.0, 25.0, 90.0});
      },
      {good.string(), "(0, 25, 90) m", "y = -20 … 20 m, z = 78 … 102 m"});
  expect_input_error([&] { field.velocity(1.0, {0.0, 0.0, 60.0}); }, {"outside the wind grid"});
  const tdsim::FullFieldWind plain(random_grid(false), 0.0, "plain.bts");
  expect_input_error([&] { plain.velocity(30.0, {0.0, 0.0, 90.0}); }, {"plain.bts", "outside its 0 … 9.75 s"});

  tdsim::KaimalTurbulence low = paper_case(5, 5, 40.0, 200.0, 1);
  expect_input_error([&] { tdsim::generate_kaimal(low); }, {"bottom", "-10 m", "above the still water line"});
}
