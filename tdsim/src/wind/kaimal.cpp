#include "tdsim/wind/kaimal.hpp"

#include <fftw3.h>
#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "meshes/error.hpp"
#include "tdsim/waves.hpp"

namespace tdsim {

namespace {

constexpr double pi = std::numbers::pi;

/// The largest ρ = κ₂/κ₁ for which max over r of e^{−κ₁r} − e^{−κ₂r} (at r = ln ρ/(κ₂ − κ₁), where it is
/// ρ^{−1/(ρ−1)} (1 − 1/ρ)) stays within `tolerance`. It grows with ρ: bisection.
double coherence_ratio(double tolerance) {
  auto departure = [](double rho) { return std::pow(rho, -1.0 / (rho - 1.0)) * (1.0 - 1.0 / rho); };
  double lo = 1.0, hi = 1e6;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * lo; ++i) {
    const double mid = std::sqrt(lo * hi);
    (departure(mid) <= tolerance ? lo : hi) = mid;
  }
  return lo;
}

/// One grid line of m points split by its mirror symmetry i ↔ m − 1 − i: the even vectors (the centre
/// point first when m is odd, then (δ_i + δ_{m−1−i})/√2) and the odd ones ((δ_i − δ_{m−1−i})/√2).
struct Member {
  int index;
  double weight;
};
struct LineBasis {
  std::array<std::vector<std::vector<Member>>, 2> vectors;  ///< [parity][vector] → its points
};
LineBasis line_basis(int m) {
  LineBasis basis;
  const double h = std::sqrt(0.5);
  if (m % 2 == 1) basis.vectors[0].push_back({{m / 2, 1.0}});
  for (int i = 0; i < m / 2; ++i) {
    basis.vectors[0].push_back({{i, h}, {m - 1 - i, h}});
    basis.vectors[1].push_back({{i, h}, {m - 1 - i, -h}});
  }
  return basis;
}

/// The u coherence matrix exp(−κ r_pq) on the grid, block-diagonal in the basis of the grid's two
/// mirror symmetries (y and z): four blocks of about n/4 points, factored independently.
class SymmetricCoherence {
 public:
  SymmetricCoherence(int ny, int nz, double dy, double dz) : ny_(ny), nz_(nz), dy_(dy), dz_(dz) {
    const LineBasis by = line_basis(ny), bz = line_basis(nz);
    for (int py = 0; py < 2; ++py) {
      for (int pz = 0; pz < 2; ++pz) {
        Block block;
        for (const auto& vz : bz.vectors[pz]) {
          for (const auto& vy : by.vectors[py]) {
            std::vector<Member> members;
            for (const Member& z : vz) {
              for (const Member& y : vy) members.push_back({z.index * ny + y.index, z.weight * y.weight});
            }
            block.vectors.push_back(std::move(members));
          }
        }
        if (!block.vectors.empty()) blocks_.push_back(std::move(block));
      }
    }
  }

  struct Block {
    std::vector<std::vector<Member>> vectors;  ///< every basis vector's grid points and weights
    Eigen::MatrixXd factor;                    ///< lower Cholesky factor of the block at the last factor() call
  };
  std::vector<Block>& blocks() { return blocks_; }

  /// Factors every block at decay rate κ (1/m); the factors' product reproduces exp(−κ r).
  void factor(double kappa) {
    Eigen::MatrixXd table(ny_, nz_);  // the coherence by index offset |Δiy|, |Δiz|
    for (int a = 0; a < ny_; ++a) {
      for (int b = 0; b < nz_; ++b) table(a, b) = std::exp(-kappa * std::hypot(a * dy_, b * dz_));
    }
    for (Block& block : blocks_) {
      const auto n = static_cast<Eigen::Index>(block.vectors.size());
      Eigen::MatrixXd matrix(n, n);
      for (Eigen::Index i = 0; i < n; ++i) {
        const int p = block.vectors[i].front().index, py = p % ny_, pz = p / ny_;
        for (Eigen::Index j = 0; j <= i; ++j) {
          double sum = 0.0;
          for (const Member& q : block.vectors[j]) {
            sum += q.weight * table(std::abs(py - q.index % ny_), std::abs(pz - q.index / ny_));
          }
          // Σ_m Σ_q w_m w_q C_mq: by the symmetry every member m of vector i gives what its first does.
          matrix(i, j) = static_cast<double>(block.vectors[i].size()) * block.vectors[i].front().weight * sum;
        }
      }
      Eigen::LLT<Eigen::MatrixXd> llt(matrix);
      if (llt.info() != Eigen::Success) {
        throw meshes::Error(fmt::format("the IEC coherence matrix at κ = {:g}/m could not be factored", kappa));
      }
      block.factor = llt.matrixL();
    }
  }

 private:
  int ny_, nz_;
  double dy_, dz_;
  std::vector<Block> blocks_;
};

void require(bool condition, const std::string& message) {
  if (!condition) throw meshes::InputError("wind (Kaimal turbulence): " + message);
}

}  // namespace

IecTurbulence iec_turbulence(TurbulenceClass turbulence_class, double hub_speed, double hub_height) {
  const double reference = turbulence_class == TurbulenceClass::A   ? 0.16
                           : turbulence_class == TurbulenceClass::B ? 0.14
                                                                    : 0.12;
  const double sigma = reference * (0.75 * hub_speed + 5.6);  // normal turbulence model, eq. (11)
  const double scale = 0.7 * std::min(hub_height, 60.0);      // Λ1, eq. (5)
  IecTurbulence iec;
  iec.sigma = {sigma, 0.8 * sigma, 0.5 * sigma};
  iec.length = {8.1 * scale, 2.7 * scale, 0.66 * scale};
  iec.coherence_length = 8.1 * scale;
  iec.hub_speed = hub_speed;
  return iec;
}

double kaimal_density(const IecTurbulence& iec, int component, double frequency) {
  const double time_scale = iec.length[component] / iec.hub_speed, s = iec.sigma[component];
  return 4.0 * s * s * time_scale / std::pow(1.0 + 6.0 * frequency * time_scale, 5.0 / 3.0);
}

double iec_coherence(const IecTurbulence& iec, double frequency, double separation) {
  return std::exp(-12.0 * std::hypot(frequency * separation / iec.hub_speed, 0.12 * separation / iec.coherence_length));
}

WindGrid generate_kaimal(const KaimalTurbulence& r) {
  require(r.hub_speed > 0.0 && std::isfinite(r.hub_speed),
          fmt::format("hub_speed must be > 0 m/s, not {}", r.hub_speed));
  require(r.hub_height > 0.0 && std::isfinite(r.hub_height),
          fmt::format("hub_height must be > 0 m, not {}", r.hub_height));
  require(r.ny >= 2 && r.nz >= 2 && r.ny <= 1000 && r.nz <= 1000,
          fmt::format("the grid needs 2 to 1000 points across and up, not {} × {}", r.ny, r.nz));
  require(r.width > 0.0 && r.height > 0.0 && std::isfinite(r.width) && std::isfinite(r.height),
          fmt::format("the grid's width and height must be > 0 m, not {} × {}", r.width, r.height));
  require(std::isfinite(r.shear_exponent), fmt::format("shear_exponent must be a number, not {}", r.shear_exponent));
  require(r.hub_height - 0.5 * r.height > 0.0,
          fmt::format("the grid's bottom, hub_height − height/2 = {} m, must be above the still water line",
                      r.hub_height - 0.5 * r.height));
  require(r.time_step > 0.0 && r.duration >= 2.0 * r.time_step,
          fmt::format("needs time_step > 0 s and duration ≥ two steps, not {} s and {} s", r.time_step, r.duration));
  require(r.coherence_tolerance > 0.0 && r.coherence_tolerance < 1.0,
          fmt::format("coherence_tolerance must lie between 0 and 1, not {}", r.coherence_tolerance));
  const double values = 3.0 * r.ny * r.nz * std::ceil(r.duration / r.time_step);
  require(
      values * sizeof(float) <= 16.0 * 1024 * 1024 * 1024,
      fmt::format("{} × {} points over {} s every {} s would hold {:.0f} MB, above the 16 GB a field may hold; use a "
                  "coarser grid, a longer time step or a shorter (periodic) field",
                  r.ny, r.nz, r.duration, r.time_step, values * sizeof(float) / 1048576.0));

  const IecTurbulence iec = iec_turbulence(r.turbulence_class, r.hub_speed, r.hub_height);
  const int ny = r.ny, nz = r.nz, n = ny * nz;
  const long steps = fft_size(static_cast<long>(std::ceil(r.duration / r.time_step - 1e-9)));
  const long bins = steps / 2 + 1;       // FFTW's half spectrum, 0 … N/2
  const long highest = (steps - 1) / 2;  // the highest bin below Nyquist (left empty, as bin 0)
  const double df = 1.0 / (steps * r.time_step);

  WindGrid grid;
  grid.ny = ny;
  grid.nz = nz;
  grid.nt = static_cast<int>(steps);
  grid.dy = r.width / (ny - 1);
  grid.dz = r.height / (nz - 1);
  grid.dt = r.time_step;
  grid.hub_speed = r.hub_speed;
  grid.hub_height = r.hub_height;
  grid.bottom = r.hub_height - 0.5 * r.height;
  grid.periodic = true;
  grid.description = fmt::format(
      "tdsim: IEC 61400-1 ed. 3 Kaimal turbulence, class {}, {:g} m/s at {:g} m, alpha {:g}, "
      "seed {}",
      "ABC"[static_cast<int>(r.turbulence_class)], r.hub_speed, r.hub_height, r.shear_exponent, r.seed);
  grid.velocity.assign(static_cast<std::size_t>(3 * n * steps), 0.0f);

  // FFTW's c2r sums Y_0 + 2 Re Σ Y_k e^{+2πikn/N}: Y_k = ½ √(2 S(f_k) Δf) e^{iθ} is a cosine of variance S Δf.
  std::array<std::vector<double>, 3> amplitude;
  for (int c = 0; c < 3; ++c) {
    amplitude[c].assign(static_cast<std::size_t>(bins), 0.0);
    for (long k = 1; k <= highest; ++k) amplitude[c][k] = 0.5 * std::sqrt(2.0 * kaimal_density(iec, c, k * df) * df);
  }
  std::uniform_real_distribution<double> phase(0.0, 2.0 * pi);
  std::array<std::mt19937_64, 3> random;
  for (int c = 0; c < 3; ++c) {
    std::seed_seq seeds{static_cast<std::uint32_t>(r.seed), static_cast<std::uint32_t>(r.seed >> 32),
                        static_cast<std::uint32_t>(c)};
    random[c].seed(seeds);
  }

  // u's coherent bins (Veers): Y(f) = amplitude · H(κ) e^{iθ}, H Hᵀ = exp(−κ r), κ = 12 √((f/V)² + (0.12/L_c)²).
  // Past the bin where even the nearest points' coherence is below the tolerance the points are
  // independent; below it one factor serves every bin whose κ is within a ratio ρ² of the first's,
  // factored at their geometric mean, so the coherence used is within the tolerance of each bin's.
  auto kappa = [&](long k) { return 12.0 * std::hypot(k * df / r.hub_speed, 0.12 / iec.coherence_length); };
  const double nearest = std::min(grid.dy, grid.dz);
  long coherent = 1;  // bins 1 … coherent − 1 are correlated
  while (coherent <= highest && std::exp(-kappa(coherent) * nearest) >= r.coherence_tolerance) ++coherent;
  Eigen::MatrixXcd spectrum_u = Eigen::MatrixXcd::Zero(coherent, n);  // [bin][point]
  SymmetricCoherence coherence(ny, nz, grid.dy, grid.dz);
  const double band_ratio = std::pow(coherence_ratio(r.coherence_tolerance), 2);
  for (long first = 1; first < coherent;) {
    long end = first + 1;
    while (end < coherent && kappa(end) <= band_ratio * kappa(first)) ++end;
    coherence.factor(std::sqrt(kappa(first) * kappa(end - 1)));
    const long m = end - first;
    std::vector<Eigen::MatrixXd> phases;  // per block: [cos θ | sin θ], vectors × 2m
    for (auto& block : coherence.blocks()) phases.emplace_back(block.vectors.size(), 2 * m);
    for (long j = 0; j < m; ++j) {
      for (auto& p : phases) {
        for (Eigen::Index v = 0; v < p.rows(); ++v) {
          const double theta = phase(random[0]);
          p(v, j) = std::cos(theta);
          p(v, m + j) = std::sin(theta);
        }
      }
    }
    for (std::size_t b = 0; b < phases.size(); ++b) {
      auto& block = coherence.blocks()[b];
      const Eigen::MatrixXd mixed = block.factor.triangularView<Eigen::Lower>() * phases[b];
      for (std::size_t v = 0; v < block.vectors.size(); ++v) {
        for (long j = 0; j < m; ++j) {
          const std::complex<double> y(mixed(static_cast<Eigen::Index>(v), j),
                                       mixed(static_cast<Eigen::Index>(v), m + j));
          const double a = amplitude[0][first + j];
          for (const Member& q : block.vectors[v]) spectrum_u(first + j, q.index) += a * q.weight * y;
        }
      }
    }
    first = end;
  }

  // Every point's three series by inverse FFTs, a batch of points at a time; the mean profile on u.
  constexpr int batch = 16;
  auto* in = static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * bins * batch));
  auto* out = static_cast<double*>(fftw_malloc(sizeof(double) * steps * batch));
  const int length = static_cast<int>(steps);
  fftw_plan plan = fftw_plan_many_dft_c2r(1, &length, batch, in, nullptr, 1, static_cast<int>(bins), out, nullptr, 1,
                                          length, FFTW_ESTIMATE);
  for (int c = 0; c < 3; ++c) {
    for (int p0 = 0; p0 < n; p0 += batch) {
      const int count = std::min(batch, n - p0);
      std::fill(reinterpret_cast<double*>(in), reinterpret_cast<double*>(in + bins * batch), 0.0);
      for (int b = 0; b < count; ++b) {
        fftw_complex* y = in + static_cast<long>(b) * bins;
        long k = 1;
        if (c == 0) {
          for (; k < coherent; ++k) {
            y[k][0] = spectrum_u(k, p0 + b).real();
            y[k][1] = spectrum_u(k, p0 + b).imag();
          }
        }
        for (; k <= highest; ++k) {
          const std::complex<double> z = std::polar(amplitude[c][k], phase(random[c]));
          y[k][0] = z.real();
          y[k][1] = z.imag();
        }
      }
      fftw_execute(plan);
      std::array<double, batch> mean{};
      for (int b = 0; b < count && c == 0; ++b) {
        const double z = grid.bottom + ((p0 + b) / ny) * grid.dz;
        mean[b] = r.hub_speed * std::pow(z / r.hub_height, r.shear_exponent);
      }
      // Each point's series in its place: the field holds a point's planes side by side.
      for (int b = 0; b < count; ++b) {
        float* field = grid.velocity.data() + grid.index(0, (p0 + b) / ny, (p0 + b) % ny) + c;
        for (long t = 0; t < steps; ++t) field[3 * t] = static_cast<float>(mean[b] + out[b * steps + t]);
      }
    }
  }
  fftw_destroy_plan(plan);
  fftw_free(out);
  fftw_free(in);
  return grid;
}

}  // namespace tdsim
