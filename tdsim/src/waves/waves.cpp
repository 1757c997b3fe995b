#include "tdsim/waves.hpp"

#include <fftw3.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>

#include "meshes/error.hpp"

namespace tdsim {

long fft_size(long n) {
  for (long m = std::max(n, 1L);; ++m) {
    long r = m;
    for (long f : {2L, 3L, 5L}) {
      while (r % f == 0) r /= f;
    }
    if (r == 1) return m;
  }
}

std::vector<std::pair<double, double>> read_elevation(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw meshes::IoError(fmt::format("{}: cannot open the wave elevation file", path.string()));
  std::vector<std::pair<double, double>> samples;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    double t, eta;
    if (!(words >> t)) continue;
    if (!(words >> eta) || !std::isfinite(t) || !std::isfinite(eta)) {
      throw meshes::InputError(
          fmt::format("{}:{}: expected two numbers, time (s) and elevation (m)", path.string(), number));
    }
    if (!samples.empty() && t <= samples.back().first) {
      throw meshes::InputError(fmt::format("{}:{}: times must increase", path.string(), number));
    }
    samples.emplace_back(t, eta);
  }
  if (samples.size() < 2) throw meshes::InputError(fmt::format("{}: needs at least two samples", path.string()));
  return samples;
}

namespace {

constexpr double pi = std::numbers::pi;

constexpr double megabyte = 1024.0 * 1024.0;

}  // namespace

double wavenumber(double omega, double depth, double gravity) {
  if (omega <= 0.0) return 0.0;  // the Newton step below is 0/0 there in finite depth
  const double deep = omega * omega / gravity;
  if (!std::isfinite(depth) || deep * depth > 20.0) return deep;
  // Newton on k tanh(kh) = ω²/g from the shallow-water guess; monotone, converges in a few steps.
  double k = std::max(deep, omega / std::sqrt(gravity * depth));
  for (int i = 0; i < 50; ++i) {
    const double t = std::tanh(k * depth);
    const double step = (k * t - deep) / (t + k * depth * (1.0 - t * t));
    k -= step;
    if (std::abs(step) < 1e-14 * k) break;
  }
  return k;
}

double jonswap_density(double omega, double hs, double tp, double gamma) {
  if (omega <= 0.0) return 0.0;
  const double wp = 2.0 * pi / tp, f = omega / wp;
  const double sigma = omega <= wp ? 0.07 : 0.09;
  return (1.0 / (2.0 * pi)) * (5.0 / 16.0) * hs * hs * tp * std::pow(f, -5.0) * std::exp(-1.25 * std::pow(f, -4.0)) *
         (1.0 - 0.287 * std::log(gamma)) * std::pow(gamma, std::exp(-0.5 * std::pow((f - 1.0) / sigma, 2)));
}

WaveField::WaveField(const Waves& waves, double duration, double ramp, double depth, double gravity)
    : depth_(depth),
      gravity_(gravity),
      heading_(waves.heading_deg * pi / 180.0),
      heading_deg_(waves.heading_deg),
      ramp_(ramp),
      duration_(duration),
      memory_limit_mb_(waves.memory_limit_mb) {
  double highest = 0.0;
  switch (waves.type) {
    case Waves::Type::Still:
      delta_omega_ = 2.0 * pi / duration;
      break;
    case Waves::Type::Regular: {
      // The wave's frequency on the grid: the grid period is a whole number of wave periods.
      const auto periods = static_cast<std::size_t>(std::ceil(duration / waves.period - 1e-9));
      delta_omega_ = 2.0 * pi / (static_cast<double>(periods) * waves.period);
      amplitudes_.assign(periods + 1, 0.0);
      amplitudes_[periods] = 0.5 * waves.height;
      highest = 2.0 * pi / waves.period;
      break;
    }
    case Waves::Type::Jonswap:
    case Waves::Type::PiersonMoskowitz: {
      delta_omega_ = 2.0 * pi / duration;
      const double wp = 2.0 * pi / waves.tp;
      const double lo = waves.omega_min > 0.0 ? waves.omega_min : 0.5 * wp;
      const double hi = waves.omega_max > 0.0 ? waves.omega_max : 5.0 * wp;
      const double gamma = waves.type == Waves::Type::Jonswap ? waves.gamma : 1.0;
      const auto last = static_cast<std::size_t>(std::floor(hi / delta_omega_));
      std::vector<double> density(last + 1, 0.0);
      double variance = 0.0;
      for (std::size_t k = 1; k <= last; ++k) {
        const double w = static_cast<double>(k) * delta_omega_;
        if (w < lo) continue;
        density[k] = jonswap_density(w, waves.hs, waves.tp, gamma);
        variance += density[k] * delta_omega_;
      }
      if (variance <= 0.0)
        throw meshes::InputError(fmt::format(
            "waves: the spectrum (tp = {} s) has no frequency of the run's grid (2π/simulation.duration = {:.4g} "
            "rad/s) between omega_min = {:.4g} and omega_max = {:.4g} rad/s; lengthen simulation.duration or widen "
            "the band",
            waves.tp, delta_omega_, lo, hi));
      const double scale = waves.hs * waves.hs / 16.0 / variance;  // exact Hs on this grid
      std::mt19937_64 random(waves.seed);
      std::uniform_real_distribution<double> phase(0.0, 2.0 * pi);
      amplitudes_.assign(last + 1, 0.0);
      for (std::size_t k = 1; k <= last; ++k) {
        const double eps = phase(random);  // drawn for every bin, so a band change keeps the others
        if (density[k] > 0.0) amplitudes_[k] = std::polar(std::sqrt(2.0 * scale * density[k] * delta_omega_), eps);
      }
      highest = hi;
      break;
    }
    case Waves::Type::Elevation: {
      const auto samples = read_elevation(waves.file);
      const double first = samples.front().first, last = samples.back().first;
      if (first > 0.0 || last < duration) {
        throw meshes::InputError(
            fmt::format("{}: the elevation record spans {} .. {} s but the run needs 0 .. {} s; give a record that "
                        "covers the run or shorten simulation.duration",
                        waves.file.string(), first, last, duration));
      }
      double step = INFINITY;  // the finest interval of the record
      for (std::size_t j = 1; j < samples.size(); ++j) step = std::min(step, samples[j].first - samples[j - 1].first);
      // The padded grid holds the record at its finest interval (eta, its spectrum and the FFT's buffers:
      // ~24 bytes a point); a record with one near-duplicate time would ask for billions of points.
      const double points = 2.0 * (last - first) / step;
      if (!(step > 0.0) || 24.0 * points > waves.memory_limit_mb * 1048576.0 || points > 1e9) {
        throw meshes::InputError(fmt::format(
            "{}: the record's finest time interval, {:g} s, over its span of {:g} s needs {:.3g} grid points (more "
            "than waves.memory_limit_mb = {:g} allows); resample the record evenly",
            waves.file.string(), step, last - first, points, waves.memory_limit_mb));
      }
      const auto lo = static_cast<long>(std::ceil(first / step - 1e-9));
      const auto hi = static_cast<long>(std::floor(last / step + 1e-9));
      // Zero-padded to at least twice the record; times before 0 sit at the grid's end (one period
      // earlier), so the run's start sees the record's own past and its end sees zeros.
      const long n = fft_size(2 * (hi - lo + 1));
      delta_omega_ = 2.0 * pi / (static_cast<double>(n) * step);
      std::vector<double> eta(static_cast<std::size_t>(n), 0.0);
      std::size_t j = 0;
      for (long i = lo; i <= hi; ++i) {
        const double t = std::clamp(static_cast<double>(i) * step, first, last);
        while (j + 2 < samples.size() && samples[j + 1].first < t) ++j;
        const auto& [t0, e0] = samples[j];
        const auto& [t1, e1] = samples[j + 1];
        eta[static_cast<std::size_t>((i % n + n) % n)] = e0 + (e1 - e0) * (t - t0) / (t1 - t0);
      }
      // The record's mean level is removed: tdsim's hydrostatics are about the still-water level, and
      // a mean left in the zero-padded record would leak into the lowest bins as slow waves.
      record_mean_ = 0.0;
      for (long i = lo; i <= hi; ++i) record_mean_ += eta[static_cast<std::size_t>((i % n + n) % n)];
      record_mean_ /= static_cast<double>(hi - lo + 1);
      for (long i = lo; i <= hi; ++i) eta[static_cast<std::size_t>((i % n + n) % n)] -= record_mean_;
      std::vector<std::complex<double>> spectrum(static_cast<std::size_t>(n / 2 + 1));
      fftw_plan plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), eta.data(),
                                            reinterpret_cast<fftw_complex*>(spectrum.data()), FFTW_ESTIMATE);
      fftw_execute(plan);
      fftw_destroy_plan(plan);
      // Y_k = Σ η_n e^{−iω_k t_n}, so η_n = Re Σ a_k e^{+iω_k t_n} with a_0 = Y_0/N, a_k = 2 Y_k/N;
      // omega_max, when given, drops what lies above it.
      amplitudes_.resize(spectrum.size());
      double largest = 0.0;
      for (std::size_t k = 0; k < spectrum.size(); ++k) {
        const double weight = (k == 0 || 2 * k == static_cast<std::size_t>(n)) ? 1.0 : 2.0;
        const bool kept = waves.omega_max <= 0.0 || static_cast<double>(k) * delta_omega_ <= waves.omega_max;
        amplitudes_[k] = kept ? weight * spectrum[k] / static_cast<double>(n) : 0.0;
        largest = std::max(largest, std::abs(amplitudes_[k]));
      }
      // Sampled for the highest frequency that carries more than 1e-6 of the largest amplitude (a
      // record's noise floor up to its Nyquist frequency would otherwise set the sampling).
      for (std::size_t k = 1; k < amplitudes_.size(); ++k) {
        if (std::abs(amplitudes_[k]) > 1e-6 * largest) highest = static_cast<double>(k) * delta_omega_;
      }
      break;
    }
  }
  // Samples fine enough for the highest frequency (128 per period: cubic interpolation error < 1e-6).
  highest_ = highest;
  sample_step_ = highest > 0.0 ? std::min(2.0 * pi / highest / 128.0, duration / 64.0) : duration / 64.0;
}

namespace {
double ramp_factor(double ramp, double t) {
  if (ramp <= 0.0 || t >= ramp) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(pi * t / ramp));
}
}  // namespace

double WaveField::ramp(double t) const { return ramp_factor(ramp_, t); }

WaveField::Responses::Stencil WaveField::Responses::stencil(double t) const {
  const long rows = static_cast<long>(values.size()) / std::max(count, 1);
  const double s = t / step;
  const auto i = static_cast<long>(std::floor(s));
  const double u = s - static_cast<double>(i);
  if (rows < period_samples && (i - 1 < first || i + 2 >= first + rows)) {
    throw meshes::Error(
        fmt::format("wave responses were asked for at t = {} s, outside the {} .. {} s they were "
                    "sampled for",
                    t, static_cast<double>(first + 1) * step, static_cast<double>(first + rows - 2) * step));
  }
  Stencil st;
  // Catmull-Rom weights of the samples i − 1 … i + 2, times the ramp.
  const double r = ramp_factor(ramp, t);
  st.weight = {r * 0.5 * u * (-1.0 + u * (2.0 - u)), r * (1.0 + 0.5 * u * u * (-5.0 + 3.0 * u)),
               r * 0.5 * u * (1.0 + u * (4.0 - 3.0 * u)), r * 0.5 * u * u * (u - 1.0)};
  for (int k = 0; k < 4; ++k) {
    const long index = i - 1 + k;
    const long row = rows < period_samples ? index - first : (index % rows + rows) % rows;
    st.row[k] = values.data() + row * count;
  }
  return st;
}

void WaveField::Responses::at(double t, double* out) const {
  const Stencil st = stencil(t);
  for (int k = 0; k < count; ++k) {
    out[k] = st.weight[0] * st.row[0][k] + st.weight[1] * st.row[1][k] + st.weight[2] * st.row[2][k] +
             st.weight[3] * st.row[3][k];
  }
}

double WaveField::Responses::at(double t, int response) const {
  const Stencil st = stencil(t);
  double v = 0.0;
  for (int k = 0; k < 4; ++k) v += st.weight[k] * st.row[k][response];
  return v;
}

WaveField::SamplingGrid WaveField::sampling_grid() const {
  const double period = 2.0 * pi / delta_omega_;
  long n = std::max(static_cast<long>(std::ceil(period / sample_step_)), static_cast<long>(2 * amplitudes_.size() + 2));
  n = fft_size(n + n % 2);
  while (n % 2) n = fft_size(n + 1);
  SamplingGrid grid;
  grid.period_samples = n;
  grid.step = period / static_cast<double>(n);
  // The run's window (with a margin for the last steps' stages), or the whole period when that is shorter.
  const long window = static_cast<long>(std::ceil(1.05 * duration_ / grid.step)) + 8;
  grid.first = window < n ? -4 : 0;
  grid.rows = window < n ? window : n;
  return grid;
}

WaveField::SamplingMemory WaveField::sampling_memory(const std::vector<int>& counts) const {
  const SamplingGrid grid = sampling_grid();
  const auto bins = static_cast<double>(
      std::count_if(amplitudes_.begin(), amplitudes_.end(), [](const auto& a) { return a != 0.0; }));
  const auto series = static_cast<double>(grid.period_samples) * sizeof(double);
  const auto spectrum = static_cast<double>(grid.period_samples / 2 + 1) * sizeof(fftw_complex);
  SamplingMemory memory;
  memory.kept = memory.peak = static_cast<double>(sampled_bytes_);
  for (const int count : counts) {
    const double kept = static_cast<double>(grid.rows) * count * sizeof(double);
    const double working = count > 0 ? series + spectrum + bins * count * sizeof(std::complex<double>) : 0.0;
    memory.peak = std::max(memory.peak, memory.kept + kept + working);
    memory.kept += kept;
  }
  return memory;
}

void WaveField::require_memory(const std::vector<int>& counts) const {
  const double limit = memory_limit_mb_ * megabyte;
  const SamplingMemory memory = sampling_memory(counts);
  if (still() || memory.peak <= limit) return;
  const SamplingGrid grid = sampling_grid();
  const double held = static_cast<double>(sampled_bytes_) / megabyte;
  throw meshes::InputError(fmt::format(
      "waves: sampling {} wave response(s) every {:.3g} s over {:.6g} s needs {:.0f} MB{}, above "
      "waves.memory_limit_mb = {:g}; shorten simulation.duration, lower waves.omega_max (the highest frequency "
      "sampled is {:.3g} rad/s), use fewer drag strips, or raise waves.memory_limit_mb",
      std::accumulate(counts.begin(), counts.end(), 0), grid.step, static_cast<double>(grid.rows) * grid.step,
      memory.peak / megabyte, held > 0.0 ? fmt::format(" with the {:.0f} MB already sampled", held) : "",
      memory_limit_mb_, highest_));
}

WaveField::Responses WaveField::sample(
    int count, const std::function<void(double, Eigen::Ref<Eigen::VectorXcd>)>& transfer) const {
  require_memory({count});
  const SamplingGrid grid = sampling_grid();
  const long n = grid.period_samples, rows = grid.rows;
  Responses out;
  out.count = count;
  out.step = grid.step;
  out.ramp = ramp_;
  out.period_samples = n;
  out.first = grid.first;
  out.values.assign(static_cast<std::size_t>(rows * count), 0.0);
  sampled_bytes_ += out.values.size() * sizeof(double);
  if (still() || count == 0) return out;

  // Every transfer function once per wave frequency, then one inverse FFT per response into one buffer.
  std::vector<std::size_t> used;
  for (std::size_t k = 0; k < amplitudes_.size(); ++k) {
    if (amplitudes_[k] != 0.0) used.push_back(k);
  }
  Eigen::MatrixXcd coefficients(count, static_cast<Eigen::Index>(used.size()));
  for (std::size_t b = 0; b < used.size(); ++b) {
    const std::size_t k = used[b];
    transfer(static_cast<double>(k) * delta_omega_, coefficients.col(static_cast<Eigen::Index>(b)));
    // FFTW's c2r sums Y_0 + 2 Re Σ Y_k e^{+iω_k t}: Y_k = a_k H / 2 gives Re Σ a_k H e^{iω_k t}.
    coefficients.col(static_cast<Eigen::Index>(b)) *= amplitudes_[k] * (k == 0 ? 1.0 : 0.5);
  }
  const auto spectrum_size = static_cast<std::size_t>(n / 2 + 1);
  auto* spectrum = static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * spectrum_size));
  auto* series = static_cast<double*>(fftw_malloc(sizeof(double) * static_cast<std::size_t>(n)));
  fftw_plan plan = fftw_plan_dft_c2r_1d(static_cast<int>(n), spectrum, series, FFTW_ESTIMATE);
  for (int r = 0; r < count; ++r) {
    std::fill(reinterpret_cast<double*>(spectrum), reinterpret_cast<double*>(spectrum + spectrum_size), 0.0);
    for (std::size_t b = 0; b < used.size(); ++b) {
      const std::complex<double> y = coefficients(r, static_cast<Eigen::Index>(b));
      spectrum[used[b]][0] = y.real();
      spectrum[used[b]][1] = used[b] == 0 ? 0.0 : y.imag();
    }
    fftw_execute(plan);
    for (long row = 0; row < rows; ++row) {
      const long i = ((row + out.first) % n + n) % n;
      out.values[static_cast<std::size_t>(row * count + r)] = series[i];
    }
  }
  fftw_destroy_plan(plan);
  fftw_free(series);
  fftw_free(spectrum);
  return out;
}

std::complex<double> WaveField::elevation_transfer(double omega, double x, double y) const {
  const double k = wavenumber(omega, depth_, gravity_);
  return std::exp(std::complex<double>(0.0, -k * (x * std::cos(heading_) + y * std::sin(heading_))));
}

Eigen::Vector3cd WaveField::velocity_transfer(double omega, const Eigen::Vector3d& p) const {
  if (p.z() > 0.0 || omega <= 0.0) return Eigen::Vector3cd::Zero();
  const double k = wavenumber(omega, depth_, gravity_);
  // φ = (ig/ω) Z(z) e^{−ik(x cos β + y sin β)}, η = e^{−ik…}: u = ∇φ.
  double z_h, z_v;  // Z(z) and Z'(z)/k
  if (!std::isfinite(depth_) || k * depth_ > 20.0) {
    z_h = z_v = std::exp(k * p.z());
  } else {
    z_h = std::cosh(k * (p.z() + depth_)) / std::cosh(k * depth_);
    z_v = std::sinh(k * (p.z() + depth_)) / std::cosh(k * depth_);
  }
  const std::complex<double> e = elevation_transfer(omega, p.x(), p.y());
  const double c = gravity_ * k / omega;
  return {c * z_h * std::cos(heading_) * e, c * z_h * std::sin(heading_) * e, std::complex<double>(0.0, c * z_v) * e};
}

}  // namespace tdsim
