#include "tdsim/radiation.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <optional>
#include <set>

#include "meshes/error.hpp"

namespace tdsim {

namespace {

/// A piecewise-linear function of x through (x_k, f_k) (f_k flattened n×n matrices, one per column),
/// integrated exactly against cos(yx) and sin(yx) over [x_0, x_N]. Summing the segments' antiderivatives
/// leaves the end values and, at every node, the jump of the slope s_{k−1} − s_k (s_{−1} = s_N = 0).
struct PiecewiseLinear {
  Eigen::VectorXd x;
  Eigen::MatrixXd f;           ///< entries × nodes
  Eigen::MatrixXd slope_jump;  ///< entries × nodes

  PiecewiseLinear(Eigen::VectorXd nodes, Eigen::MatrixXd values) : x(std::move(nodes)), f(std::move(values)) {
    const Eigen::Index n = x.size();
    slope_jump = Eigen::MatrixXd::Zero(f.rows(), n);
    for (Eigen::Index k = 0; k + 1 < n; ++k) {
      const Eigen::VectorXd s = (f.col(k + 1) - f.col(k)) / (x(k + 1) - x(k));
      slope_jump.col(k) -= s;
      slope_jump.col(k + 1) += s;
    }
  }

  /// ∫ f(x) dx (y → 0 of the cosine transform).
  Eigen::VectorXd integral() const {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(f.rows());
    for (Eigen::Index k = 0; k + 1 < x.size(); ++k) sum += 0.5 * (x(k + 1) - x(k)) * (f.col(k) + f.col(k + 1));
    return sum;
  }
  /// ∫ x f(x) dx (the limit y → 0 of the sine transform divided by y); Simpson is exact on each segment.
  Eigen::VectorXd first_moment() const {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(f.rows());
    for (Eigen::Index k = 0; k + 1 < x.size(); ++k) {
      const double h = x(k + 1) - x(k), mid = 0.5 * (x(k) + x(k + 1));
      sum += h / 6.0 * (x(k) * f.col(k) + 2.0 * mid * (f.col(k) + f.col(k + 1)) + x(k + 1) * f.col(k + 1));
    }
    return sum;
  }
  Eigen::VectorXd cosine(double y) const {
    const Eigen::Index last = x.size() - 1;
    const Eigen::VectorXd weights = (x * y).array().cos() / (y * y);
    return slope_jump * weights + (f.col(last) * std::sin(y * x(last)) - f.col(0) * std::sin(y * x(0))) / y;
  }
  Eigen::VectorXd sine(double y) const {
    const Eigen::Index last = x.size() - 1;
    const Eigen::VectorXd weights = (x * y).array().sin() / (y * y);
    return slope_jump * weights + (f.col(0) * std::cos(y * x(0)) - f.col(last) * std::cos(y * x(last))) / y;
  }
};

Eigen::MatrixXd as_matrix(const Eigen::VectorXd& flat, Eigen::Index n) {
  return Eigen::Map<const Eigen::MatrixXd>(flat.data(), n, n);
}

PiecewiseLinear retardation_curve(const RetardationFunctions& k) {
  const Eigen::Index n = k.dof_count(), steps = Eigen::Index(k.values.size());
  Eigen::MatrixXd values(n * n, steps);
  for (Eigen::Index s = 0; s < steps; ++s) values.col(s) = k.values[s].reshaped();
  return {Eigen::VectorXd::LinSpaced(steps, 0.0, k.dt * double(steps - 1)), std::move(values)};
}

// Below this ω·dt the transforms use their ω → 0 limits (the node sums cancel to round-off there).
constexpr double kSmallPhase = 1e-6;

}  // namespace

RetardationFunctions retardation_functions(const HydroDatabase& db, const RetardationOptions& options) {
  if (!(options.dt > 0.0) || !(options.duration >= options.dt)) {
    throw meshes::InputError(fmt::format(
        "retardation functions need dt > 0 and a duration ≥ dt, got dt = {} s and {} s", options.dt, options.duration));
  }
  const Eigen::Index n = db.mode_count(), m = db.omega.size();
  const double w_max = db.omega(m - 1);
  // Tail nodes: a geometric grid (ratio 1.05: linear interpolation of ω^−p within p(p+1)/8·0.05², 0.2 %
  // for p = 2) up to 10⁴ ω_max, where even a p = 2 tail has given all but 10⁻⁴ of its integral.
  std::vector<double> tail;
  for (double w = w_max * 1.05; w <= 1e4 * w_max; w *= 1.05) tail.push_back(w);
  const Eigen::Index nodes = 1 + m + Eigen::Index(tail.size());
  Eigen::VectorXd w(nodes);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n * n, nodes);  // B(0) = 0
  w(0) = 0.0;
  for (Eigen::Index k = 0; k < m; ++k) {
    w(1 + k) = db.omega(k);
    b.col(1 + k) = db.damping[k].reshaped();
  }
  const Eigen::VectorXd p = db.damping_tail_exponents().reshaped();
  const Eigen::VectorXd b_max = db.damping[m - 1].reshaped();
  for (std::size_t k = 0; k < tail.size(); ++k) {
    const Eigen::Index node = 1 + m + Eigen::Index(k);
    w(node) = tail[k];
    for (Eigen::Index e = 0; e < n * n; ++e) b(e, node) = b_max(e) * std::pow(w_max / tail[k], p(e));
  }
  const PiecewiseLinear curve(std::move(w), std::move(b));

  RetardationFunctions k;
  k.dt = options.dt;
  const auto steps = static_cast<Eigen::Index>(std::round(options.duration / options.dt));
  k.values.reserve(std::size_t(steps + 1));
  for (Eigen::Index s = 0; s <= steps; ++s) {
    const double t = options.dt * double(s);
    const Eigen::VectorXd flat = (s == 0 ? curve.integral() : curve.cosine(t)) * (2.0 / std::numbers::pi);
    k.values.push_back(as_matrix(flat, n));
  }
  return k;
}

Eigen::MatrixXd damping_from_retardation(const RetardationFunctions& k, double omega) {
  const PiecewiseLinear curve = retardation_curve(k);
  const Eigen::Index n = k.dof_count();
  if (omega * k.dt < kSmallPhase) return as_matrix(curve.integral(), n);
  return as_matrix(curve.cosine(omega), n);
}

Eigen::MatrixXd added_mass_from_retardation(const RetardationFunctions& k, double omega, const Eigen::MatrixXd& a_inf) {
  const PiecewiseLinear curve = retardation_curve(k);
  const Eigen::Index n = k.dof_count();
  if (omega * k.dt < kSmallPhase) return a_inf - as_matrix(curve.first_moment(), n);
  return a_inf - as_matrix(curve.sine(omega), n) / omega;
}

Eigen::MatrixXd infinite_frequency_added_mass(const HydroDatabase& db, const RetardationFunctions& k) {
  // Per entry the median of the estimates at the frequencies with ω T ≥ 4π (there the cut-off of K at
  // its duration T matters little): an irregular-frequency spike in A(ω), which Ogilvie's relation
  // then carries into the estimates of its band, moves a mean but not the median.
  const Eigen::Index n = db.mode_count(), m = db.omega.size();
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(n, n);
  const double reliable = 4.0 * std::numbers::pi / k.duration();
  const double lowest = db.omega(m - 1) >= reliable ? reliable : 0.0;  // a table below 4π/T: all of it
  std::vector<Eigen::MatrixXd> estimates;
  for (Eigen::Index s = 0; s < m; ++s) {
    if (db.omega(s) >= lowest)
      estimates.push_back(db.added_mass[std::size_t(s)] - added_mass_from_retardation(k, db.omega(s), zero));
  }
  Eigen::MatrixXd median(n, n);
  std::vector<double> values(estimates.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      for (std::size_t e = 0; e < estimates.size(); ++e) values[e] = estimates[e](i, j);
      const auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
      std::nth_element(values.begin(), middle, values.end());
      median(i, j) = *middle;
      if (values.size() % 2 == 0) median(i, j) = 0.5 * (*middle + *std::max_element(values.begin(), middle));
    }
  }
  return median;
}

ConvolutionRadiation::ConvolutionRadiation(RetardationFunctions k) : k_(std::move(k)) {
  if (k_.values.size() < 2 || !(k_.dt > 0.0))
    throw meshes::InputError("convolution radiation needs retardation functions of at least two samples");
  // Lags steps .. 1 side by side, so that one product with the window's velocities (oldest first)
  // gives the whole sum.
  const Eigen::Index n = dof_count(), steps = Eigen::Index(k_.values.size()) - 1;
  kernel_.resize(n, n * steps);
  for (Eigen::Index lag = 1; lag <= steps; ++lag)
    kernel_.middleCols((steps - lag) * n, n) = k_.values[std::size_t(lag)];
  reset();
}

void ConvolutionRadiation::reset() {
  history_ = Eigen::MatrixXd::Zero(dof_count(), 2 * Eigen::Index(k_.values.size()));
  older_part_ = Eigen::VectorXd::Zero(dof_count());
  next_part_ = older_part_;
  k0_last_ = older_part_;
  k1_last_ = older_part_;
  pushes_ = 0;
}

void ConvolutionRadiation::push(const Eigen::VectorXd& velocity) {
  if (velocity.size() != dof_count()) {
    throw meshes::InputError(fmt::format("convolution radiation: {} velocities pushed, the database has {} modes",
                                         velocity.size(), dof_count()));
  }
  const long window = long(k_.values.size()), steps = window - 1;
  const long m = pushes_++;  // the time index t_m = m dt of this sample
  // Each sample is stored twice, window columns apart: the last `window` samples are then always
  // contiguous, oldest first, in columns slot + 1 .. slot + window (samples before t = 0 are zero).
  const long slot = m % window;
  history_.col(slot) = velocity;
  history_.col(slot + window) = velocity;
  // The sum over lags ≥ 1 of t_m is the one formed at the previous push for the next step; the one
  // of t_{m+1} takes every lag 1 .. steps of the samples up to t_m (this one included) at weight dt,
  // then half of it back from the oldest end sample (lag min(m + 1, steps)).
  older_part_.swap(next_part_);
  const Eigen::Map<const Eigen::VectorXd> newest(history_.data() + (slot + 2) * dof_count(), dof_count() * steps);
  next_part_.noalias() = kernel_ * newest;
  const long end = std::min(m + 1, steps);
  next_part_.noalias() -= 0.5 * k_.values[std::size_t(end)] * history_.col((m + 1 - end) % window);
  next_part_ *= k_.dt;
  k0_last_.noalias() = k_.values[0] * velocity;
  k1_last_.noalias() = k_.values[1] * velocity;
}

void ConvolutionRadiation::add_force(const Eigen::VectorXd& velocity, double offset, Eigen::VectorXd& force) const {
  if (pushes_ == 0) return;
  const double c = std::clamp(offset, 0.0, 1.0), h = 0.5 * k_.dt;
  // With A = older + ½dt K(0) q̇_m (the trapezoid of t_m; no interval at the first push) and B = next −
  // ½dt K(dt) q̇_m (the history at lags shifted by one step), μ = (1 − c) A + c B + ½ c dt [K(c dt) q̇_m +
  // K(0) q̇], with K(c dt) = (1 − c) K(0) + c K(dt).
  const double first = pushes_ == 1 ? 0.0 : 1.0;
  force -= (1.0 - c) * older_part_ + c * next_part_;
  force -= h * ((1.0 - c) * (first + c) * k0_last_ - c * (1.0 - c) * k1_last_);
  force.noalias() -= (h * c) * (k_.values[0] * velocity);
}

Eigen::VectorXd ConvolutionRadiation::force(const Eigen::VectorXd& velocity, double offset) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dof_count());
  add_force(velocity, offset, f);
  return f;
}

Eigen::MatrixXcd StateSpaceRadiation::transfer(double omega) const {
  const Eigen::Index n = C.rows();
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(n, n);
  const std::complex<double> iw(0.0, omega);
  for (const auto& blk : blocks) {
    const Eigen::MatrixXcd shifted = iw * Eigen::MatrixXcd::Identity(blk.order, blk.order) -
                                     A.block(blk.offset, blk.offset, blk.order, blk.order).cast<std::complex<double>>();
    const Eigen::VectorXcd solved =
        shifted.partialPivLu().solve(B.block(blk.offset, blk.col, blk.order, 1).cast<std::complex<double>>());
    h(blk.row, blk.col) = (C.block(blk.row, blk.offset, 1, blk.order).cast<std::complex<double>>() * solved)(0);
  }
  return h;
}

StateSpaceRates::StateSpaceRates(const StateSpaceRadiation& fit) {
  const int ns = fit.state_count();
  diagonal_.resize(ns);
  lower_.setZero(ns);
  upper_.setZero(ns);
  input_.setZero(ns);
  output_.setZero(ns);
  column_.assign(std::size_t(ns), 0);
  row_.assign(std::size_t(ns), 0);
  for (const auto& blk : fit.blocks) {
    const auto a = fit.A.block(blk.offset, blk.offset, blk.order, blk.order);
    for (int r = 0; r < blk.order; ++r) {
      for (int c = 0; c < blk.order; ++c) {
        if (std::abs(r - c) > 1 && a(r, c) != 0.0) throw meshes::Error("state-space radiation: A is not tridiagonal");
      }
    }
    for (int k = blk.offset; k < blk.offset + blk.order; ++k) {
      diagonal_(k) = fit.A(k, k);
      if (k > blk.offset) lower_(k) = fit.A(k, k - 1);
      if (k + 1 < blk.offset + blk.order) upper_(k) = fit.A(k, k + 1);
      input_(k) = fit.B(k, blk.col);
      output_(k) = fit.C(blk.row, k);
      column_[std::size_t(k)] = blk.col;
      row_[std::size_t(k)] = blk.row;
    }
  }
}

void StateSpaceRates::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::VectorXd& velocity,
                               Eigen::Ref<Eigen::VectorXd> rates, Eigen::VectorXd& force) const {
  const Eigen::Index ns = diagonal_.size();
  if (ns == 0) return;
  rates = diagonal_.cwiseProduct(x);
  rates.tail(ns - 1) += lower_.tail(ns - 1).cwiseProduct(x.head(ns - 1));
  rates.head(ns - 1) += upper_.head(ns - 1).cwiseProduct(x.tail(ns - 1));
  for (Eigen::Index k = 0; k < ns; ++k) {
    rates(k) += input_(k) * velocity(column_[std::size_t(k)]);
    force(row_[std::size_t(k)]) -= output_(k) * x(k);
  }
}

namespace {

/// One entry's realisation in real modal form: 1×1 blocks [s] for real poles, 2×2 blocks
/// [[σ, ω₀], [−ω₀, σ]] for pairs σ ± iω₀; input vector b, output row c; K(t) ≈ c e^{At} b.
struct EntryFit {
  std::vector<std::complex<double>> poles;  ///< one per block (Im ≥ 0)
  Eigen::MatrixXd a;
  Eigen::VectorXd b, c;
  double rms_error = std::numeric_limits<double>::infinity();       ///< of K, relative to max |K|
  double transfer_error = std::numeric_limits<double>::infinity();  ///< of H, relative to max |H|

  double error() const { return std::max(rms_error, transfer_error); }
  /// φ(iω) with c (pI − a)⁻¹ b = φ · c at p = iω, block by block: 1/(p − s) for a real pole, and for
  /// a pair (ω₀, p − σ) / ((p − σ)² + ω₀²), the Laplace transform of e^{σt}(sin ω₀t, cos ω₀t).
  Eigen::VectorXcd transfer_row(double omega) const {
    const std::complex<double> p(0.0, omega);
    Eigen::VectorXcd row(c.size());
    Eigen::Index col = 0;
    for (const auto& s : poles) {
      if (s.imag() == 0.0) {
        row(col++) = 1.0 / (p - s.real());
      } else {
        const std::complex<double> shifted = p - s.real(), denominator = shifted * shifted + s.imag() * s.imag();
        row(col++) = s.imag() / denominator;
        row(col++) = shifted / denominator;
      }
    }
    return row;
  }
  std::complex<double> transfer(double omega) const { return transfer_row(omega).cwiseProduct(c).sum(); }
};

/// Poles of the order-`order` Kung realisation (shift invariance of the observability factor), or
/// nothing when one is unstable or sits on the negative real axis of z (no continuous counterpart).
std::optional<std::vector<std::complex<double>>> kung_poles(const Eigen::MatrixXd& u, const Eigen::VectorXd& sigma,
                                                            int order, double spacing) {
  const Eigen::Index r = u.rows();
  const Eigen::MatrixXd factor = u.leftCols(order) * sigma.head(order).cwiseSqrt().asDiagonal();
  const Eigen::MatrixXd ad = factor.topRows(r - 1).colPivHouseholderQr().solve(factor.bottomRows(r - 1));
  const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(ad, false).eigenvalues();
  std::vector<std::complex<double>> poles;
  for (const auto& zk : z) {
    if (std::abs(zk) >= 1.0 || (zk.imag() == 0.0 && zk.real() <= 0.0)) return std::nullopt;
    if (zk.imag() < 0.0) continue;  // the conjugate of a pole kept
    poles.push_back(std::log(zk) / spacing);
  }
  return poles;
}

/// K_ij's samples and its transform H(iω) = ∫₀^T K e^{−iωt} dt on the check grid.
struct EntryData {
  Eigen::VectorXd samples;
  Eigen::VectorXcd transfer;
};

/// The fit's basis functions at every sample (spacing dt): e^{st}, or e^{σt} (sin ω₀t, cos ω₀t).
Eigen::MatrixXd sample_basis(const std::vector<std::complex<double>>& poles, Eigen::Index count, double dt) {
  int order = 0;
  for (const auto& s : poles) order += s.imag() == 0.0 ? 1 : 2;
  Eigen::MatrixXd basis(count, order);
  int col = 0;
  for (const auto& s : poles) {
    for (Eigen::Index k = 0; k < count; ++k) {
      const double t = dt * double(k), decay = std::exp(s.real() * t);
      basis(k, col) = decay * (s.imag() == 0.0 ? 1.0 : std::sin(s.imag() * t));
      if (s.imag() != 0.0) basis(k, col + 1) = decay * std::cos(s.imag() * t);
    }
    col += s.imag() == 0.0 ? 1 : 2;
  }
  return basis;
}

/// An orthonormal basis N of the residues c with ∫₀^∞ K_fit dt = H_fit(0) = 0, i.e. B_fit(0) = 0 like
/// B(0): the complement of g, g_m = ∫₀^∞ (basis function m) dt.
Eigen::MatrixXd zero_integral_complement(const std::vector<std::complex<double>>& poles, Eigen::Index order) {
  Eigen::VectorXd g(order);
  Eigen::Index col = 0;
  for (const auto& s : poles) {
    if (s.imag() == 0.0) {
      g(col++) = -1.0 / s.real();
    } else {
      const double norm = std::norm(s);
      g(col++) = s.imag() / norm;
      g(col++) = -s.real() / norm;
    }
  }
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(g).householderQ();
  return q.rightCols(order - 1);
}

/// The fit's K (RMS over the samples) and H (max over the grid) errors, relative to the data's peaks.
void measure_errors(EntryFit& fit, const Eigen::MatrixXd& basis, const EntryData& data, const Eigen::VectorXd& grid) {
  fit.rms_error = std::sqrt((basis * fit.c - data.samples).squaredNorm() / double(data.samples.size())) /
                  data.samples.cwiseAbs().maxCoeff();
  double worst = 0.0;
  for (Eigen::Index g = 0; g < grid.size(); ++g)
    worst = std::max(worst, std::abs(fit.transfer(grid(g)) - data.transfer(g)));
  fit.transfer_error = worst / data.transfer.cwiseAbs().maxCoeff();
}

/// Residues of `poles` fitted to every sample (spacing dt) by least squares under B_fit(0) = 0, and
/// both errors.
EntryFit fit_residues(std::vector<std::complex<double>> poles, const EntryData& data, const Eigen::VectorXd& grid,
                      double dt) {
  const Eigen::MatrixXd basis = sample_basis(poles, data.samples.size(), dt);
  const Eigen::Index order = basis.cols();
  EntryFit fit;
  fit.a = Eigen::MatrixXd::Zero(order, order);
  fit.b = Eigen::VectorXd::Zero(order);
  Eigen::Index col = 0;
  for (const auto& s : poles) {
    if (s.imag() == 0.0) {
      fit.a(col, col) = s.real();
      fit.b(col) = 1.0;
      ++col;
    } else {  // e^{At} [0, 1]ᵀ = e^{σt} [sin ω₀t, cos ω₀t]ᵀ
      fit.a.block(col, col, 2, 2) << s.real(), s.imag(), -s.imag(), s.real();
      fit.b(col + 1) = 1.0;
      col += 2;
    }
  }
  fit.poles = std::move(poles);
  if (order == 1) return fit;  // one real pole cannot integrate to zero
  const Eigen::MatrixXd complement = zero_integral_complement(fit.poles, order);
  fit.c = complement * (basis * complement).colPivHouseholderQr().solve(data.samples);
  measure_errors(fit, basis, data, grid);
  return fit;
}

/// Realisations of one entry by increasing order, computed once and kept, so that a tighter
/// tolerance only adds orders.
class EntryFitter {
 public:
  EntryFitter(EntryData data, const Eigen::VectorXd& grid, double dt) : data_(std::move(data)), grid_(grid), dt_(dt) {
    // The Hankel matrix of at most ~200 samples (every stride-th); its singular values rank the orders.
    const Eigen::Index size = data_.samples.size();
    stride_ = std::max<Eigen::Index>(1, (size + 199) / 200);
    const Eigen::Index count = (size - 1) / stride_ + 1, rows = count / 2;
    Eigen::MatrixXd hankel(rows, count - rows);
    for (Eigen::Index a = 0; a < rows; ++a) {
      for (Eigen::Index b = 0; b < count - rows; ++b) hankel(a, b) = data_.samples((a + b) * stride_);
    }
    const Eigen::BDCSVD<Eigen::MatrixXd> svd(hankel, Eigen::ComputeThinU);
    u_ = svd.matrixU();
    sigma_ = svd.singularValues();
  }

  /// The lowest order whose K (RMS) and H(iω) (max over the grid) are both within the tolerance,
  /// else the most accurate one up to max_order.
  const EntryFit& fit(const StateSpaceOptions& options) {
    const int highest = std::min<int>(options.max_order, int(u_.rows()) - 2);
    // By index: adding an order may move the kept ones.
    std::optional<std::size_t> best;
    for (int order = 1; order <= highest; ++order) {
      while (int(by_order_.size()) < order) {
        auto poles = kung_poles(u_, sigma_, int(by_order_.size()) + 1, dt_ * double(stride_));
        by_order_.push_back(poles ? std::optional(fit_residues(std::move(*poles), data_, grid_, dt_)) : std::nullopt);
      }
      const std::size_t index = std::size_t(order - 1);
      const auto& candidate = by_order_[index];
      if (!candidate || !std::isfinite(candidate->error())) continue;
      if (!best || candidate->error() < by_order_[*best]->error()) best = index;
      if (by_order_[*best]->error() <= options.tolerance) break;
    }
    if (!best) throw meshes::Error("no stable realisation");
    return *by_order_[*best];
  }
  const EntryData& data() const { return data_; }

 private:
  EntryData data_;
  const Eigen::VectorXd& grid_;
  double dt_;
  Eigen::Index stride_;
  Eigen::MatrixXd u_;
  Eigen::VectorXd sigma_;
  std::vector<std::optional<EntryFit>> by_order_;
};

}  // namespace

namespace {

/// Passivity by residue perturbation (after Gustavsen & Semlyen, IEEE Trans. Power Systems 16(1),
/// 2001): the poles stay, and the residues of every entry move by the least change of the scaled K
/// over its samples — Σ_e s_i² s_j² ‖Φ_e Δc_e‖², Φ_e the sample basis, S = diag(s) = diag(1/√max_ω
/// B_fit,ii) — that lifts each negative eigenvalue of S B_fit(ω) S, B_fit = sym Re H(iω), on the grid
/// to a small positive margin. Δc_e = N_e Δy_e keeps B_fit(0) = 0. The eigenvalues are linearised
/// (∂λ = vᵀ S ΔB S v) at the deepest point of every negative band, the quadratic programme is solved
/// exactly in its dual (Lawson–Hanson active set), and the whole is repeated until no eigenvalue on
/// the grid, nor between its points, is negative.
class PassivityEnforcement {
 public:
  PassivityEnforcement(std::vector<EntryFit>& fits, const std::vector<std::pair<Eigen::Index, Eigen::Index>>& entries,
                       Eigen::Index n, std::vector<double> grid, Eigen::Index samples, double dt)
      : fits_(fits), entries_(entries), n_(n) {
    for (const auto& fit : fits_) {
      Entry e;
      e.complement = zero_integral_complement(fit.poles, fit.c.size());
      e.basis = sample_basis(fit.poles, samples, dt);
      e.start = fit.c;
      entries_data_.push_back(std::move(e));
    }
    set_grid(std::move(grid));
    scale_ = Eigen::VectorXd::Zero(n_);
    for (std::size_t g = 0; g < grid_.size(); ++g) scale_ = scale_.cwiseMax(damping(g).diagonal());
    scale_ = scale_.unaryExpr([](double p) { return p > 0.0 ? 1.0 / std::sqrt(p) : 0.0; });
    for (std::size_t e = 0; e < fits_.size(); ++e) {
      auto& d = entries_data_[e];
      const auto [i, j] = entries_[e];
      const Eigen::MatrixXd projected = d.basis * d.complement;
      Eigen::MatrixXd cost = std::pow(scale_(i) * scale_(j), 2) * projected.transpose() * projected / double(samples);
      cost.diagonal().array() += 1e-12 * cost.trace() + std::numeric_limits<double>::min();
      d.cost_inverse = cost.llt().solve(Eigen::MatrixXd::Identity(cost.rows(), cost.cols()));
    }
  }

  /// min over the grid of the smallest eigenvalue of S B_fit S.
  double lowest() const {
    double low = std::numeric_limits<double>::infinity();
    for (std::size_t g = 0; g < grid_.size(); ++g) low = std::min(low, scaled_eigen(grid_[g], g).eigenvalues()(0));
    return low;
  }

  /// Corrects the fits' residues; returns whether no eigenvalue is left below −kNegligible. Stops
  /// early (saying why in `stopped()`) at the deadline or when the constraints would outgrow
  /// kMaxConstraints (their dual matrix is dense: m² doubles).
  bool enforce(std::chrono::steady_clock::time_point deadline) {
    std::set<double> watched;  // frequencies kept constrained once they have been the deepest of a band
    for (int iteration = 0; iteration < kIterations; ++iteration) {
      if (std::chrono::steady_clock::now() > deadline) {
        stopped_ = fmt::format("the passivity correction ran out of time after {} iterations", iteration);
        break;
      }
      std::vector<Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>> eigen;
      for (std::size_t g = 0; g < grid_.size(); ++g) eigen.push_back(scaled_eigen(grid_[g], g));
      auto lambda = [&](std::size_t g) { return eigen[g].eigenvalues()(0); };
      bool negative = false;
      for (std::size_t g = 1; g < grid_.size(); ++g) {  // ω = 0: B_fit(0) = 0 whatever the correction
        if (lambda(g) < -kNegligible) negative = true;
        if (lambda(g) < 0.0 && (g == 1 || lambda(g - 1) >= lambda(g)) &&
            (g + 1 == grid_.size() || lambda(g + 1) > lambda(g))) {
          watched.insert(grid_[g]);
        }
      }
      if (!negative && !refine()) return true;
      if (!negative) continue;  // the refined grid is checked in the next pass
      std::vector<Eigen::VectorXd> rows;
      std::vector<double> bounds;
      for (std::size_t g = 1; g < grid_.size(); ++g) {
        if (!watched.contains(grid_[g])) continue;
        const Eigen::VectorXd& values = eigen[g].eigenvalues();
        const Eigen::MatrixXd& vectors = eigen[g].eigenvectors();
        const double margin = kMargin * std::max(values(n_ - 1), 0.0);
        Eigen::Index low = 0;
        while (low < n_ && values(low) < 2.0 * margin) ++low;
        // uᵀ(B + ΔB)u ≥ margin along each eigenvector of the low ones and along their pairwise sums and
        // differences: with (near-)equal eigenvalues (a symmetric body's surge–pitch and sway–roll)
        // the eigenvectors alone leave the cross terms free.
        auto constrain = [&](const Eigen::VectorXd& u) {
          Eigen::VectorXd row = eigenvalue_gradient(g, u);
          if (row.isZero(0.0)) return;  // a DOF without memory
          rows.push_back(std::move(row));
          const Eigen::VectorXd along = vectors.leftCols(low).transpose() * u;  // u in the low eigenvectors
          bounds.push_back(margin - along.dot(values.head(low).asDiagonal() * along));
        };
        for (Eigen::Index m = 0; m < low; ++m) {
          constrain(vectors.col(m));
          for (Eigen::Index other = m + 1; other < low; ++other) {
            constrain((vectors.col(m) + vectors.col(other)) / std::sqrt(2.0));
            constrain((vectors.col(m) - vectors.col(other)) / std::sqrt(2.0));
          }
        }
      }
      if (rows.size() > kMaxConstraints) {
        stopped_ = fmt::format("the passivity correction stopped at {} constraints (at most {})", rows.size(),
                               kMaxConstraints);
        break;
      }
      apply(solve(rows, bounds));
    }
    return lowest() >= -kNegligible;
  }
  const std::string& stopped() const { return stopped_; }

  /// Max over the entries of the RMS change of K the correction made, relative to each entry's max |K|.
  double change(const std::vector<const EntryData*>& data) const {
    double worst = 0.0;
    for (std::size_t e = 0; e < fits_.size(); ++e) {
      const auto& d = entries_data_[e];
      const Eigen::VectorXd delta = d.basis * (fits_[e].c - d.start);
      worst = std::max(worst,
                       std::sqrt(delta.squaredNorm() / double(delta.size())) / data[e]->samples.cwiseAbs().maxCoeff());
    }
    return worst;
  }
  const Eigen::MatrixXd& basis(std::size_t e) const { return entries_data_[e].basis; }

  static constexpr double kNegligible = 1e-9;  ///< scaled: round-off next to peak diagonals of 1
  static constexpr double kMargin = 1e-3;      ///< of the largest scaled eigenvalue at that frequency
  static constexpr int kIterations = 200;
  static constexpr std::size_t kMaxConstraints = 4000;  ///< 128 MB of dual matrix

 private:
  struct Entry {
    Eigen::MatrixXd complement, basis;
    Eigen::MatrixXd real_rows;  ///< Re φ(iω_g) per grid point (grid × order)
    Eigen::VectorXd start;
    Eigen::MatrixXd cost_inverse;  ///< W_e⁻¹, W_e the entry's block of the cost
  };

  void set_grid(std::vector<double> grid) {
    grid_ = std::move(grid);
    for (std::size_t e = 0; e < fits_.size(); ++e) {
      auto& d = entries_data_[e];
      d.real_rows.resize(Eigen::Index(grid_.size()), fits_[e].c.size());
      for (std::size_t g = 0; g < grid_.size(); ++g)
        d.real_rows.row(Eigen::Index(g)) = fits_[e].transfer_row(grid_[g]).real();
    }
  }
  /// Adds the geometric midpoints where the smallest eigenvalue is negative; false when there is none.
  bool refine() {
    std::vector<double> grid = grid_;
    for (std::size_t g = 1; g + 1 < grid_.size(); ++g) {
      const double middle = std::sqrt(grid_[g] * grid_[g + 1]);
      if (scaled_eigen(middle).eigenvalues()(0) < -kNegligible) grid.push_back(middle);
    }
    if (grid.size() == grid_.size()) return false;
    std::sort(grid.begin(), grid.end());
    set_grid(std::move(grid));
    return true;
  }

  /// sym Re H at ω (the grid's stored rows when `g` is given).
  Eigen::MatrixXd damping(std::size_t g) const { return damping(grid_[g], g); }
  Eigen::MatrixXd damping(double omega, std::optional<std::size_t> g = std::nullopt) const {
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n_, n_);
    for (std::size_t e = 0; e < fits_.size(); ++e) {
      const double value =
          g ? entries_data_[e].real_rows.row(Eigen::Index(*g)).dot(fits_[e].c) : fits_[e].transfer(omega).real();
      b(entries_[e].first, entries_[e].second) += value;
    }
    return 0.5 * (b + b.transpose());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> scaled_eigen(double omega,
                                                              std::optional<std::size_t> g = std::nullopt) const {
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scale_.asDiagonal() * damping(omega, g) *
                                                          scale_.asDiagonal());
  }
  /// ∂(vᵀ S B_fit S v)/∂y for a unit vector v: entry (i, j) contributes v_i v_j s_i s_j Re φ N.
  Eigen::VectorXd eigenvalue_gradient(std::size_t g, const Eigen::VectorXd& v) const {
    Eigen::VectorXd row(variables());
    Eigen::Index offset = 0;
    for (std::size_t e = 0; e < fits_.size(); ++e) {
      const auto& d = entries_data_[e];
      const auto [i, j] = entries_[e];
      const Eigen::Index size = d.complement.cols();
      row.segment(offset, size) =
          v(i) * v(j) * scale_(i) * scale_(j) * (d.real_rows.row(Eigen::Index(g)) * d.complement).transpose();
      offset += size;
    }
    return row;
  }
  Eigen::Index variables() const {
    Eigen::Index count = 0;
    for (const auto& d : entries_data_) count += d.complement.cols();
    return count;
  }
  /// min ½ yᵀ W y subject to G y ≥ h, through its dual min_{μ ≥ 0} ½ μᵀ Q μ − hᵀμ, Q = G W⁻¹ Gᵀ, by the
  /// active-set method of Lawson & Hanson's NNLS (Solving Least Squares Problems, 1974, ch. 23): exact
  /// where coordinate ascent crawls, as the gradients at neighbouring frequencies are nearly parallel.
  Eigen::VectorXd solve(const std::vector<Eigen::VectorXd>& rows, const std::vector<double>& bounds) const {
    const Eigen::Index m = Eigen::Index(rows.size()), count = variables();
    Eigen::MatrixXd g(m, count), w_inverse_gt(count, m);
    for (Eigen::Index r = 0; r < m; ++r) g.row(r) = rows[std::size_t(r)].transpose();
    Eigen::Index offset = 0;
    for (const auto& d : entries_data_) {
      const Eigen::Index size = d.complement.cols();
      w_inverse_gt.middleRows(offset, size) = d.cost_inverse * g.middleCols(offset, size).transpose();
      offset += size;
    }
    const Eigen::MatrixXd q = g * w_inverse_gt;
    const Eigen::Map<const Eigen::VectorXd> h(bounds.data(), m);
    const double tolerance = 1e-10 * h.cwiseAbs().maxCoeff();
    Eigen::VectorXd mu = Eigen::VectorXd::Zero(m);
    std::vector<bool> free(std::size_t(m), false);
    Eigen::Index rejected = -1;  // the last multiplier that entered and left at once
    for (Eigen::Index outer = 0; outer < 3 * m; ++outer) {
      const Eigen::VectorXd descent = h - q * mu;
      Eigen::Index entering = -1;
      for (Eigen::Index r = 0; r < m; ++r) {
        if (!free[std::size_t(r)] && descent(r) > tolerance && (entering < 0 || descent(r) > descent(entering)))
          entering = r;
      }
      if (entering < 0 || entering == rejected) break;  // round-off: it cannot enter after all
      free[std::size_t(entering)] = true;
      for (Eigen::Index inner = 0; inner < m; ++inner) {
        std::vector<Eigen::Index> set;
        for (Eigen::Index r = 0; r < m; ++r)
          if (free[std::size_t(r)]) set.push_back(r);
        if (set.empty()) break;
        const Eigen::VectorXd z_set = q(set, set).completeOrthogonalDecomposition().solve(h(set).eval());
        Eigen::VectorXd z = Eigen::VectorXd::Zero(m);
        z(set) = z_set;
        if (z_set.minCoeff() > 0.0) {
          mu = z;
          break;
        }
        // Back along μ → z to where the first free multiplier reaches zero; it leaves the set.
        double step = 1.0;
        for (Eigen::Index r : set)
          if (z(r) <= 0.0) step = std::min(step, mu(r) / (mu(r) - z(r)));
        mu += step * (z - mu);
        for (Eigen::Index r : set)
          if (mu(r) <= 0.0 || (z(r) <= 0.0 && mu(r) <= 1e-14 * mu.cwiseAbs().maxCoeff())) {
            free[std::size_t(r)] = false;
            mu(r) = 0.0;
            if (r == entering) rejected = r;
          }
      }
    }
    return w_inverse_gt * mu;
  }
  void apply(const Eigen::VectorXd& y) {
    Eigen::Index offset = 0;
    for (std::size_t e = 0; e < fits_.size(); ++e) {
      const auto& d = entries_data_[e];
      fits_[e].c += d.complement * y.segment(offset, d.complement.cols());
      offset += d.complement.cols();
    }
  }

  std::vector<EntryFit>& fits_;
  const std::vector<std::pair<Eigen::Index, Eigen::Index>>& entries_;
  Eigen::Index n_;
  std::vector<double> grid_;
  std::vector<Entry> entries_data_;
  Eigen::VectorXd scale_;
  std::string stopped_;
};

/// The passivity grid: the check grid, down to 10⁻³ of its first frequency (B_fit ∝ ω² there), on to
/// 100 π/dt (where B_fit only decays), and five points across the half-power band of every resonant
/// pole, where B_fit can turn faster than the grid.
std::vector<double> passivity_grid(const Eigen::VectorXd& check, const std::vector<EntryFit>& fits) {
  std::vector<double> w(check.data(), check.data() + check.size());
  const double bottom = check(1), top = check(check.size() - 1);
  for (int g = 1; g <= 30; ++g) w.push_back(bottom * std::pow(1e-3, double(g) / 30.0));
  for (int g = 1; g <= 60; ++g) w.push_back(top * std::pow(100.0, double(g) / 60.0));
  for (const auto& fit : fits) {
    for (const auto& s : fit.poles) {
      if (s.imag() == 0.0) continue;
      for (double offset : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
        const double omega = s.imag() + offset * std::abs(s.real());
        if (omega > 0.0) w.push_back(omega);
      }
    }
  }
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return w;
}

}  // namespace

StateSpaceRadiation fit_state_space(const RetardationFunctions& k, const StateSpaceOptions& options) {
  if (options.max_order < 1 || !(options.tolerance > 0.0)) {
    throw meshes::InputError(fmt::format("state-space fit needs max_order ≥ 1 and tolerance > 0, got {} and {}",
                                         options.max_order, options.tolerance));
  }
  const Eigen::Index n = k.dof_count(), count = Eigen::Index(k.values.size());
  Eigen::MatrixXd peak = Eigen::MatrixXd::Zero(n, n);
  for (const auto& v : k.values) peak = peak.cwiseMax(v.cwiseAbs());
  const double largest_diagonal = peak.diagonal().maxCoeff();

  // The check grid: ω = 0, then geometric from π/T to π/dt; K's exact transform on it.
  constexpr int kGrid = 400;
  const double low = std::numbers::pi / k.duration(), high = std::numbers::pi / k.dt;
  Eigen::VectorXd grid(kGrid + 1);
  grid(0) = 0.0;
  for (int g = 0; g < kGrid; ++g) grid(g + 1) = low * std::pow(high / low, double(g) / double(kGrid - 1));
  const PiecewiseLinear curve = retardation_curve(k);
  Eigen::MatrixXcd transform(n * n, grid.size());
  transform.col(0) = curve.integral().cast<std::complex<double>>();
  for (Eigen::Index g = 1; g < grid.size(); ++g) {
    transform.col(g) = curve.cosine(grid(g)).cast<std::complex<double>>() -
                       std::complex<double>(0.0, 1.0) * curve.sine(grid(g)).cast<std::complex<double>>();
  }

  // Entries that carry memory: a diagonal against the largest one, an off-diagonal against the
  // bound √(K_ii(0) K_jj(0)) that a positive semidefinite B(ω) imposes on it.
  std::vector<std::pair<Eigen::Index, Eigen::Index>> entries;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const double bound = i == j ? 1e-9 * largest_diagonal : 1e-4 * std::sqrt(peak(i, i) * peak(j, j));
      if (peak(i, j) > bound && peak(i, j) > 0.0) entries.emplace_back(i, j);
    }
  }

  std::vector<EntryFitter> fitters;
  for (auto [i, j] : entries) {
    EntryData data{Eigen::VectorXd(count), transform.row(j * n + i).transpose()};  // column-major flattening
    for (Eigen::Index s = 0; s < count; ++s) data.samples(s) = k.values[std::size_t(s)](i, j);
    fitters.emplace_back(std::move(data), grid, k.dt);
  }
  // Fit to the stated tolerance and correct the residues until dissipative. A fit of few poles may
  // need a correction beyond the tolerance (its residues move the whole curve); then the tolerance
  // is tightened (up to 4 halvings) and the more accurate fit corrected instead.
  StateSpaceRadiation ss;
  StateSpaceOptions attempt = options;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(options.passivity_seconds));
  for (int tightening = 0; tightening <= 4; ++tightening, attempt.tolerance *= 0.5) {
    std::vector<EntryFit> fits;
    std::vector<const EntryData*> data;
    for (std::size_t e = 0; e < entries.size(); ++e) {
      try {
        fits.push_back(fitters[e].fit(attempt));
      } catch (const meshes::Error&) {
        throw meshes::Error(fmt::format("the retardation function K({},{}) has no stable realisation up to order {}",
                                        entries[e].first + 1, entries[e].second + 1, options.max_order));
      }
      data.push_back(&fitters[e].data());
    }
    std::vector<double> raw_errors;
    for (const auto& fit : fits) raw_errors.push_back(fit.error());
    PassivityEnforcement passivity(fits, entries, n, passivity_grid(grid, fits), count, k.dt);
    ss = StateSpaceRadiation{};
    ss.tolerance = attempt.tolerance;
    ss.raw_scaled_dissipation = passivity.lowest();
    ss.dissipative = passivity.enforce(deadline);
    ss.scaled_dissipation = passivity.lowest();
    ss.passivity_stopped = passivity.stopped();
    ss.passivity_change = passivity.change(data);

    ss.entry_order.assign(std::size_t(n * n), 0);
    int states = 0;
    bool within = true;  // each entry's error after the correction, against this attempt's tolerance
    for (std::size_t e = 0; e < entries.size(); ++e) {
      measure_errors(fits[e], passivity.basis(e), *data[e], grid);
      within = within && fits[e].error() <= std::max(attempt.tolerance, raw_errors[e]);
      const auto [i, j] = entries[e];
      const int order = int(fits[e].a.rows());
      ss.entry_order[std::size_t(i * n + j)] = order;
      ss.max_relative_rms_error = std::max(ss.max_relative_rms_error, fits[e].rms_error);
      ss.max_relative_transfer_error = std::max(ss.max_relative_transfer_error, fits[e].transfer_error);
      ss.blocks.push_back({int(i), int(j), states, order});
      states += order;
    }
    ss.A = Eigen::MatrixXd::Zero(states, states);
    ss.B = Eigen::MatrixXd::Zero(states, n);
    ss.C = Eigen::MatrixXd::Zero(n, states);
    for (std::size_t e = 0; e < entries.size(); ++e) {
      const auto& blk = ss.blocks[e];
      ss.A.block(blk.offset, blk.offset, blk.order, blk.order) = fits[e].a;
      ss.B.block(blk.offset, blk.col, blk.order, 1) = fits[e].b;
      ss.C.block(blk.row, blk.offset, 1, blk.order) = fits[e].c.transpose();
    }
    if ((ss.dissipative && within) || !ss.passivity_stopped.empty()) break;
  }
  return ss;
}

}  // namespace tdsim
