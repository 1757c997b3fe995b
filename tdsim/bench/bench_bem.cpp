// BEM benchmark (not a test): one aerodynamic evaluation of the NREL 5 MW rotor (3 blades × the
// blade file's 19 nodes), warm-started from the previous time step, as tdsim will call it: the rotor
// turning at 12.1 rpm in 11.4 m/s with a power-law shear (exponent 0.14) and the 5° shaft tilt, so
// every element's inflow changes from one step (0.01 s) to the next.
// Usage: bench_tdsim_bem <examples/nrel5mw/turbine.yaml> [tolerance]. Times per evaluation: the thread's CPU time
// (what the evaluation costs) and the wall time (what it took on a possibly shared core).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <string>

#include "tdsim/aero/bem.hpp"

namespace {

using namespace tdsim::aero;

/// CPU time of this thread (s): on a shared machine wall time also counts the other processes.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The elements' inflows at `steps` time steps: shear scales each element's wind by its height.
std::vector<std::vector<ElementInflow>> time_steps(const BladeElementMomentum& bem, int steps, double dt) {
  const Rotor& rotor = bem.rotor();
  const double omega = 12.1 * std::numbers::pi / 30.0;
  const double tilt = -rotor.shaft_tilt;  // ShftTilt < 0 tilts the rotor's axis up
  const Eigen::Vector3d wind = 11.4 * Eigen::Vector3d(std::cos(tilt), 0.0, std::sin(tilt));
  std::vector<std::vector<ElementInflow>> out;
  const std::size_t n = bem.node_count();
  for (int step = 0; step < steps; ++step) {
    const double azimuth = omega * dt * step;
    std::vector<ElementInflow> inflows =
        bem.inflows({.wind = wind, .rotor_speed = omega, .pitch = 0.0, .azimuth = azimuth});
    for (std::size_t i = 0; i < inflows.size(); ++i) {
      const double psi = azimuth + 2.0 * std::numbers::pi * static_cast<double>(i / n) / rotor.blade_count;
      const double radius = (rotor.hub_radius + rotor.nodes[i % n].span) * std::cos(rotor.precone);
      const double height = rotor.hub_height + radius * std::cos(psi);
      inflows[i].wind *= std::pow(height / rotor.hub_height, 0.14);
    }
    out.push_back(std::move(inflows));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    fmt::print(stderr, "usage: bench_tdsim_bem <turbine.yaml> [tolerance]\n");
    return 2;
  }
  BemOptions options;
  if (argc == 3) options.tolerance = std::stod(argv[2]);
  const BladeElementMomentum bem(read_rotor_file(argv[1]), options);
  const int steps = 1000;
  const auto inflows = time_steps(bem, steps, 0.01);
  const std::size_t elements = inflows.front().size();
  std::vector<WarmStart> warm(elements);
  std::vector<ElementSolution> solutions(elements);
  bem.solve_all(inflows.front(), warm, solutions);  // the first, cold, solve

  const int sweeps = 20;
  long evaluations = 0;
  double thrust_check = 0.0;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    // Forwards then backwards, so the steps stay consecutive when a sweep restarts.
    for (int k = 0; k < steps; ++k) {
      const auto& step = inflows[sweep % 2 == 0 ? k : steps - 1 - k];
      bem.solve_all(step, warm, solutions);
      for (const ElementSolution& s : solutions) evaluations += s.residual_evaluations;
      thrust_check += solutions[10].normal_force;
    }
  }
  const double cpu = cpu_seconds() - cpu_start;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double calls = static_cast<double>(sweeps) * steps;

  std::vector<WarmStart> cold(elements);
  long cold_evaluations = 0;
  const double cold_start = cpu_seconds();
  for (int k = 0; k < steps; ++k) {
    for (WarmStart& w : cold) w = WarmStart{};
    bem.solve_all(inflows[k], cold, solutions);
    for (const ElementSolution& s : solutions) cold_evaluations += s.residual_evaluations;
  }
  const double cold_cpu = cpu_seconds() - cold_start;

  fmt::print("rotor: {} blades x {} nodes = {} elements, tolerance {:g}\n", bem.rotor().blade_count, bem.node_count(),
             elements, options.tolerance);
  fmt::print(
      "warm-started evaluation (time step 0.01 s): {:.2f} us CPU ({:.2f} us wall), {:.2f} residuals per element\n",
      1e6 * cpu / calls, 1e6 * seconds / calls,
      static_cast<double>(evaluations) / (calls * static_cast<double>(elements)));
  fmt::print("cold evaluation (Ning's brackets + Brent):  {:.2f} us CPU, {:.2f} residuals per element\n",
             1e6 * cold_cpu / steps, static_cast<double>(cold_evaluations) / (steps * static_cast<double>(elements)));
  fmt::print("(check: mean normal force at blade 1 node 11 {:.1f} N/m)\n", thrust_check / calls);
  return 0;
}
