// Radiation-memory benchmark (not a test): retardation functions and state-space fit of the OC3 spar
// (real WAMIT output, ../shared/data/oc3), and the cost per time step of the convolution and of the
// state space for n = 7 (the spar's 6 modes plus a synthetic 7th coupled to surge, heave and pitch).
// Usage: bench_tdsim_radiation <shared data dir>. Times in seconds (wall, one core).
#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "tdsim/hydro_database.hpp"
#include "tdsim/radiation.hpp"

namespace {

template <class F>
double seconds_per_call(F&& call, int repeats) {
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r) call();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / repeats;
}

/// The spar's database grown by one mode: B77(ω) = b ω²/(1+ω²)², coupled at 0.3 √(B77 B_jj) to surge,
/// heave and pitch.
tdsim::HydroDatabase seven_modes(const tdsim::HydroDatabase& spar) {
  tdsim::HydroDatabase db = spar;
  db.modes.push_back({"wec_ry", true});
  auto grow = [](Eigen::MatrixXd& m) {
    m.conservativeResize(7, 7);
    m.row(6).setZero();
    m.col(6).setZero();
  };
  for (Eigen::Index k = 0; k < db.omega.size(); ++k) {
    const double w = db.omega(k);
    grow(db.added_mass[k]);
    grow(db.damping[k]);
    db.damping[k](6, 6) = 1e9 * w * w / std::pow(1.0 + w * w, 2);
    for (int j : {0, 2, 4}) {
      db.damping[k](6, j) = db.damping[k](j, 6) = 0.3 * std::sqrt(db.damping[k](6, 6) * std::abs(db.damping[k](j, j)));
    }
  }
  return db;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    fmt::print(stderr, "usage: bench_tdsim_radiation <shared data dir>\n");
    return 2;
  }
  const meshes::Water sea{320.0, 1025.0, 9.80665};
  tdsim::HydroDatabase spar;
  const double read = seconds_per_call([&] { spar = tdsim::read_wamit(std::string(argv[1]) + "/oc3/Spar", sea); }, 5);
  tdsim::RetardationFunctions k;
  const double transform = seconds_per_call([&] { k = tdsim::retardation_functions(spar, {0.05, 60.0}); }, 5);
  tdsim::StateSpaceRadiation ss;
  const double fit = seconds_per_call([&] { ss = tdsim::fit_state_space(k, {}); }, 3);
  fmt::print("OC3 spar (n = 6): read {:.3f} s, K(t) (1201 samples) {:.3f} s, state-space fit {:.3f} s\n", read,
             transform, fit);
  fmt::print(
      "  fit: {} states, tolerance used {}, max K RMS error {:.2e}, max H error {:.2e}, min scaled dissipation "
      "{:.1e} before the residue correction ({:.1e} of K), {:.1e} after\n",
      ss.state_count(), ss.tolerance, ss.max_relative_rms_error, ss.max_relative_transfer_error,
      ss.raw_scaled_dissipation, ss.passivity_change, ss.scaled_dissipation);

  const auto db7 = seven_modes(spar);
  const auto k7 = tdsim::retardation_functions(db7, {0.05, 60.0});
  const double fit7 = seconds_per_call([&] { ss = tdsim::fit_state_space(k7, {}); }, 3);
  tdsim::ConvolutionRadiation convolution(k7);
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(7, 0.1, 0.7);
  for (std::size_t s = 0; s < k7.values.size(); ++s) convolution.push(v);  // a full history window
  Eigen::VectorXd sink = Eigen::VectorXd::Zero(7);
  const int repeats = 20000;
  // One committed step: RK4 evaluates the memory force at 4 stages.
  const double conv_step = seconds_per_call(
      [&] {
        convolution.push(v);
        for (int stage = 0; stage < 4; ++stage) sink += convolution.force(v);
      },
      repeats);
  const tdsim::StateSpaceRates rates(ss);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(ss.state_count(), 1e-3), dx(ss.state_count());
  const double ss_step = seconds_per_call(
      [&] {
        for (int stage = 0; stage < 4; ++stage) {
          rates.evaluate(x, v, dx, sink);
          x += 1e-9 * dx;
        }
      },
      repeats);
  fmt::print(
      "n = 7: state-space fit {:.3f} s, {} states; per RK4 step: convolution {:.2f} us ({} lags), "
      "state space {:.2f} us, ratio {:.1f} (checksum {:.3g})\n",
      fit7, ss.state_count(), conv_step * 1e6, k7.values.size() - 1, ss_step * 1e6, conv_step / ss_step, sink.sum());
  return 0;
}
