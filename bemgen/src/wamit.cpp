#include "bemgen/wamit.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <numbers>

namespace bemgen {

namespace {

int exponent(const WamitDatabase& db, int i, int j) { return 3 + int(db.rotational[i]) + int(db.rotational[j]); }

// Entries WAMIT leaves out: those that vanish (by symmetry) relative to the largest.
bool negligible(double a, double b, double scale) {
  return std::abs(a) <= 1e-12 * scale && std::abs(b) <= 1e-12 * scale;
}

}  // namespace

double wamit_period(double omega) {
  if (omega == 0.0) return -1.0;
  if (std::isinf(omega)) return 0.0;
  return 2.0 * std::numbers::pi / omega;
}

std::string fortran_e(double value) {
  if (value == 0.0) return " 0.000000E+00";
  int e = static_cast<int>(std::floor(std::log10(std::abs(value)))) + 1;
  double mantissa = value / std::pow(10.0, e);
  if (std::abs(std::round(mantissa * 1e6)) >= 1e6) {  // rounding up to 1.000000
    mantissa /= 10.0;
    ++e;
  }
  return fmt::format("{}0.{:06d}E{}{:02d}", mantissa < 0 ? "-" : " ",
                     static_cast<long>(std::round(std::abs(mantissa) * 1e6)), e < 0 ? '-' : '+', std::abs(e));
}

void write_wamit_1(std::ostream& out, const WamitDatabase& db) {
  const int n = static_cast<int>(db.rotational.size());
  for (const auto& r : db.radiation) {
    const bool limit = r.omega == 0.0 || std::isinf(r.omega);
    const double scale = std::max(r.added_mass.cwiseAbs().maxCoeff(), limit ? 0.0 : r.damping.cwiseAbs().maxCoeff());
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double norm = db.density * std::pow(db.ulen, exponent(db, i, j));
        const double a = r.added_mass(i, j), b = limit ? 0.0 : r.damping(i, j);
        if (negligible(a, b, scale)) continue;
        fmt::print(out, " {:>13} {:5d} {:5d} {:13.6E}", fortran_e(wamit_period(r.omega)), i + 1, j + 1, a / norm);
        if (!limit) fmt::print(out, " {:13.6E}", b / (norm * r.omega));
        fmt::print(out, "\n");
      }
    }
  }
}

void write_wamit_3(std::ostream& out, const WamitDatabase& db) {
  const int n = static_cast<int>(db.rotational.size());
  for (const auto& x : db.excitation) {
    for (std::size_t h = 0; h < x.headings_deg.size(); ++h) {
      for (int i = 0; i < n; ++i) {
        const double norm = db.density * db.gravity * std::pow(db.ulen, 2 + int(db.rotational[i]));
        const std::complex<double> f = x.force(i, static_cast<Eigen::Index>(h)) / norm;
        fmt::print(out, " {:>13} {:>13} {:5d} {:13.6E} {:13.6E} {:13.6E} {:13.6E}\n", fortran_e(wamit_period(x.omega)),
                   fortran_e(x.headings_deg[h]), i + 1, std::abs(f), std::arg(f) * 180.0 / std::numbers::pi, f.real(),
                   f.imag());
      }
    }
  }
}

void write_wamit_hst(std::ostream& out, const WamitDatabase& db) {
  const int n = static_cast<int>(db.rotational.size());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double norm = db.density * db.gravity * std::pow(db.ulen, exponent(db, i, j) - 1);
      fmt::print(out, "{:6d}{:6d} {:14.6E}\n", i + 1, j + 1, db.stiffness(i, j) / norm);
    }
  }
}

}  // namespace bemgen
