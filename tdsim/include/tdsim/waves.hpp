// Incident waves (tdsim/README.md, *Waves*): linear, long-crested, one heading; regular, JONSWAP, Pierson-Moskowitz
// (random phases from a seed) or a given elevation record at the origin. Every wave is a set of
// complex amplitudes a_k on a frequency grid ω_k = k Δω, η(0, t) = Re Σ a_k e^{iω_k t} — the grid
// period 2π/Δω is at least the run, so an irregular sea does not repeat within it. Any linear
// response with transfer function H(ω) per unit amplitude (the exciting force X(ω, β), the elevation
// or the undisturbed velocity at a point) is Re Σ a_k H(ω_k) e^{iω_k t}, sampled once by an inverse
// FFT and interpolated (cubic) in time. The start ramp multiplies every response. A given record is
// zero-padded to at least twice its span before its transform, so a response's delayed or non-causal
// part runs into zeros rather than wrapping round to the record's other end; only the run's window of
// such a grid is kept. What the samples will hold is estimated (sampling_memory, the one estimate) and
// refused above waves.memory_limit_mb before anything is allocated.
// Units: m, s, rad/s; memory in bytes (MB = 2^20 bytes in messages).
#pragma once

#include <Eigen/Core>
#include <array>
#include <complex>
#include <filesystem>
#include <functional>
#include <utility>
#include <vector>

#include "tdsim/model_config.hpp"

namespace tdsim {

/// Wavenumber of ω in water of depth h (+inf: deep water), from ω² = g k tanh(k h).
double wavenumber(double omega, double depth, double gravity);

struct WaveSpectrumPoint {
  double omega, density;  ///< rad/s; m² s/rad (one-sided, ∫ S dω = Hs²/16)
};
/// JONSWAP (γ ≥ 1; γ = 1 is Pierson-Moskowitz) in the IEC 61400-3 form, normalised numerically so
/// that its integral over [ω_min, ω_max] is Hs²/16.
double jonswap_density(double omega, double hs, double tp, double gamma);

/// A wave elevation record (`waves: {type: elevation, file: …}`): two columns, t (s) and η (m), '#'
/// comments, strictly increasing times, at least two samples; an InputError naming the line.
std::vector<std::pair<double, double>> read_elevation(const std::filesystem::path& path);

/// The smallest length ≥ n of the form 2^a 3^b 5^c (fast for FFTW): the sea's and the wind's records.
long fft_size(long n);

class WaveField {
 public:
  /// Builds the amplitudes for a run of `duration` s with a start ramp of `ramp` s (1 − cos shape).
  WaveField(const Waves& waves, double duration, double ramp, double depth, double gravity);
  WaveField(const WaveField&) = delete;
  WaveField& operator=(const WaveField&) = delete;

  bool still() const { return amplitudes_.empty(); }
  double heading_rad() const { return heading_; }
  double heading_deg() const { return heading_deg_; }  ///< as given (no round trip through radians)
  double delta_omega() const { return delta_omega_; }
  const std::vector<std::complex<double>>& amplitudes() const { return amplitudes_; }  ///< at ω_k = k Δω
  double ramp(double t) const;
  /// An elevation record's mean level (m), removed from the record (0 for the other wave types).
  double record_mean() const { return record_mean_; }
  /// The highest frequency the sampling resolves (128 samples per period), rad/s.
  double highest_omega() const { return highest_; }
  /// Bytes held by every Responses sampled from this field so far.
  std::size_t sampled_bytes() const { return sampled_bytes_; }

  /// Sampled responses on one time grid of period 2π/Δω: Re Σ a_k H_r(ω_k) e^{iω_k t} × ramp(t),
  /// stored sample-major so that all of them at one time cost one interpolation stencil. When the
  /// grid period is much longer than the run (a zero-padded record) only the run's window is kept.
  struct Responses {
    int count = 0;
    double step = 0.0, ramp = 0.0;
    long period_samples = 0;     ///< samples in one grid period
    long first = 0;              ///< grid index of the first stored row
    std::vector<double> values;  ///< values[(i − first) · count + r]: response r at t = i · step
    /// Every response at t (cubic Catmull-Rom interpolation), times the ramp, into out[0..count);
    /// periodic when the whole grid period is stored, else an Error outside the stored window.
    void at(double t, double* out) const;
    double at(double t, int response) const;

   private:
    struct Stencil {
      std::array<const double*, 4> row;
      std::array<double, 4> weight;
    };
    Stencil stencil(double t) const;
  };
  /// Samples `count` responses at once; `transfer(omega, out)` fills H_r(ω) for r < count. Checks
  /// require_memory({count}) first (a safeguard: the System checks all its samplings up front).
  Responses sample(int count, const std::function<void(double, Eigen::Ref<Eigen::VectorXcd>)>& transfer) const;

  /// What samplings of `counts` responses, one after the other on top of what is sampled already,
  /// hold: the samples kept in the end, and the peak while one of them also has its transform's
  /// buffers (the FFT's series and spectrum, the coefficients of every used bin). Bytes.
  struct SamplingMemory {
    double kept = 0.0, peak = 0.0;
  };
  SamplingMemory sampling_memory(const std::vector<int>& counts) const;
  /// An InputError saying what to change when sampling_memory(counts).peak is above
  /// waves.memory_limit_mb; nothing for still water (nothing is sampled).
  void require_memory(const std::vector<int>& counts) const;

  /// Undisturbed horizontal and vertical particle velocity per unit amplitude at (x, y, z ≤ 0).
  Eigen::Vector3cd velocity_transfer(double omega, const Eigen::Vector3d& point) const;
  std::complex<double> elevation_transfer(double omega, double x, double y) const;

 private:
  /// The time grid every sampling uses: its samples per period, step (s) and the stored window.
  struct SamplingGrid {
    long period_samples = 0, first = 0, rows = 0;
    double step = 0.0;
  };
  SamplingGrid sampling_grid() const;

  double depth_, gravity_, heading_, heading_deg_, ramp_, duration_;
  double delta_omega_ = 0.0, sample_step_ = 0.0, highest_ = 0.0, record_mean_ = 0.0;
  double memory_limit_mb_;
  std::vector<std::complex<double>> amplitudes_;
  mutable std::size_t sampled_bytes_ = 0;  ///< what sample() has handed out, for the limit and the report
};

}  // namespace tdsim
