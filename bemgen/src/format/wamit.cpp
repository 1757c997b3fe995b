// WAMIT's .1 / .3 / .hst files: writer, reader and the nondimensionalisation both share (SI units
// on the dimensional side).
#include "bemgen/format/wamit.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "meshes/error.hpp"
#include "meshes/files.hpp"

namespace bemgen::format {

namespace {

using meshes::InputError;

/// k of ρ L^k for Ā (and k − 1 of ρ g L^(k−1) for C̄): 3 plus one per rotation among the two modes.
int exponent(const std::vector<bool>& rotational, int i, int j) { return 3 + int(rotational[i]) + int(rotational[j]); }
int exponent(const WamitDatabase& db, int i, int j) { return exponent(db.rotational, i, j); }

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

namespace {

/// The numbers of one line of a WAMIT file, or an error naming file:line and the expected layout.
struct Line {
  int number;
  std::vector<double> values;
};

std::vector<Line> read_numbers(const std::filesystem::path& path, const std::string& layout,
                               std::initializer_list<std::size_t> counts) {
  std::ifstream in(path);
  if (!in) throw meshes::IoError(fmt::format("cannot open the WAMIT file '{}'", path.string()));
  std::vector<Line> lines;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    std::istringstream words(text);
    std::vector<double> values;
    bool header = false;
    for (std::string word; words >> word;) {
      std::replace_if(
          word.begin(), word.end(), [](char c) { return c == 'D' || c == 'd'; }, 'E');
      char* end = nullptr;
      const double value = std::strtod(word.c_str(), &end);
      if (end != word.c_str() + word.size()) {
        // WAMIT's NUMHDR = 1 header (" WAMIT Numeric Output -- Filename ...") before the first numbers.
        header = lines.empty() && values.empty() && std::isalpha(static_cast<unsigned char>(word[0]));
        if (header) break;
        throw InputError(fmt::format("{}:{}: expected '{}', got '{}'", path.string(), number, layout, text));
      }
      if (!std::isfinite(value)) {
        throw InputError(
            fmt::format("{}:{}: non-finite number '{}' (expected '{}')", path.string(), number, word, layout));
      }
      values.push_back(value);
    }
    if (header || values.empty()) continue;
    if (std::find(counts.begin(), counts.end(), values.size()) == counts.end()) {
      throw InputError(fmt::format("{}:{}: expected '{}', got '{}'", path.string(), number, layout, text));
    }
    lines.push_back({number, std::move(values)});
  }
  return lines;
}

/// The largest mode index read: every frequency's matrices are n × n (1,000 modes: 8 MB each), and
/// no WAMIT run of a floating system comes near it (6 per body and the generalized modes).
constexpr double kMaxModes = 1000.0;

/// A WAMIT mode index (1-based) from a parsed field; returns it 0-based.
int mode_index(double field, const std::filesystem::path& path, int line) {
  if (field < 1.0 || field != std::floor(field) || field > kMaxModes) {
    throw InputError(
        fmt::format("{}:{}: mode index {} is not an integer from 1 to {:.0f}", path.string(), line, field, kMaxModes));
  }
  return static_cast<int>(field) - 1;
}

std::filesystem::path with(const std::filesystem::path& prefix, const char* extension) {
  return prefix.string() + extension;
}

}  // namespace

WamitTables read_wamit_tables(const std::filesystem::path& prefix) {
  WamitTables t;
  t.dot1 = with(prefix, ".1");
  t.dot3 = with(prefix, ".3");
  t.hst = with(prefix, ".hst");
  for (const auto& p : {t.dot1, t.hst}) {
    if (!meshes::is_file(p)) {
      throw meshes::IoError(fmt::format("the WAMIT file '{}' does not exist", p.string()));
    }
  }
  t.has_excitation_file = meshes::is_file(t.dot3);
  for (const auto& l : read_numbers(t.dot1, "PER I J A [B]", {4, 5})) {
    const double period = l.values[0];
    const int i = mode_index(l.values[1], t.dot1, l.number), j = mode_index(l.values[2], t.dot1, l.number);
    const bool limit = period == -1.0 || period == 0.0;
    if (!limit && period < 0.0) {
      throw InputError(fmt::format("{}:{}: period {} s (expected > 0, or −1 for ω = 0, 0 for ω = ∞)", t.dot1.string(),
                                   l.number, period));
    }
    if (!limit && l.values.size() != 5) {
      throw InputError(fmt::format("{}:{}: expected 'PER I J A B' at a finite period", t.dot1.string(), l.number));
    }
    t.radiation.push_back({l.number, period, i, j, l.values[3], limit ? 0.0 : l.values[4]});
    t.mode_count = std::max({t.mode_count, i + 1, j + 1});
  }
  if (t.radiation.empty()) throw InputError(fmt::format("{}: no added-mass entries", t.dot1.string()));
  if (t.has_excitation_file) {
    for (const auto& l : read_numbers(t.dot3, "PER BETA I |X| phase Re Im", {7})) {
      if (l.values[0] <= 0.0) continue;  // ω = 0 and ω = ∞ are no wave frequencies
      t.excitation.push_back({l.number, l.values[0], l.values[1], mode_index(l.values[2], t.dot3, l.number),
                              std::complex<double>(l.values[5], l.values[6])});
    }
  }
  for (const auto& l : read_numbers(t.hst, "I J C", {3})) {
    const int i = mode_index(l.values[0], t.hst, l.number), j = mode_index(l.values[1], t.hst, l.number);
    t.stiffness.push_back({l.number, i, j, l.values[2]});
    t.mode_count = std::max({t.mode_count, i + 1, j + 1});
  }
  return t;
}

WamitDatabase dimensional(const WamitTables& tables, const std::vector<bool>& rotational, double density,
                          double gravity, double ulen) {
  const int n = static_cast<int>(rotational.size());
  auto check_index = [&](int index, const std::filesystem::path& path, int line) {
    if (index >= n) {
      throw InputError(fmt::format("{}:{}: mode index {} beyond the {} modes of {} and {}", path.string(), line,
                                   index + 1, n, tables.dot1.filename().string(), tables.hst.filename().string()));
    }
    return index;
  };
  const double L = ulen, rho = density, g = gravity;
  WamitDatabase db;
  db.rotational = rotational;
  db.density = density;
  db.gravity = gravity;
  db.ulen = ulen;

  // .1: radiation, grouped by the period as written.
  std::map<double, std::pair<Eigen::MatrixXd, Eigen::MatrixXd>> by_omega;  // finite ω → (A, B)
  std::optional<Eigen::MatrixXd> a_zero, a_inf;
  for (const auto& r : tables.radiation) {
    const int i = check_index(r.i, tables.dot1, r.line), j = check_index(r.j, tables.dot1, r.line);
    const double scale = rho * std::pow(L, exponent(rotational, i, j));
    if (r.period == -1.0 || r.period == 0.0) {
      auto& a = r.period == -1.0 ? a_zero : a_inf;
      if (!a) a = Eigen::MatrixXd::Zero(n, n);
      (*a)(i, j) = r.added_mass * scale;
      continue;
    }
    const double omega = 2.0 * std::numbers::pi / r.period;
    auto [it, fresh] = by_omega.try_emplace(omega);
    if (fresh) it->second = {Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
    it->second.first(i, j) = r.added_mass * scale;
    it->second.second(i, j) = r.damping * scale * omega;
  }
  if (by_omega.empty()) throw InputError(fmt::format("{}: no finite period", tables.dot1.string()));
  if (a_zero) db.radiation.push_back({0.0, std::move(*a_zero), Eigen::MatrixXd::Zero(n, n)});
  if (a_inf) {
    db.radiation.push_back({std::numeric_limits<double>::infinity(), std::move(*a_inf), Eigen::MatrixXd::Zero(n, n)});
  }
  for (auto& [omega, ab] : by_omega) db.radiation.push_back({omega, std::move(ab.first), std::move(ab.second)});

  // .3: excitation, per period and heading.
  std::map<double, std::map<double, Eigen::VectorXcd>> forces;  // ω → heading → X
  std::map<double, int> first_line;
  for (const auto& x : tables.excitation) {
    const double omega = 2.0 * std::numbers::pi / x.period;
    if (!by_omega.contains(omega)) {
      throw InputError(fmt::format("{}:{}: period {} s is not among the periods of {}", tables.dot3.string(), x.line,
                                   x.period, tables.dot1.string()));
    }
    const int i = check_index(x.i, tables.dot3, x.line);
    auto [it, fresh] = forces[omega].try_emplace(x.heading_deg);
    if (fresh) it->second = Eigen::VectorXcd::Zero(n);
    it->second(i) = x.force * rho * g * std::pow(L, 2 + int(rotational[i]));
    first_line.try_emplace(omega, x.line);
  }
  for (const auto& [omega, ab] : by_omega) {
    if (!forces.empty() && !forces.contains(omega)) {
      throw InputError(fmt::format("{}: no exciting force at the period {:.6g} s of {}", tables.dot3.string(),
                                   2.0 * std::numbers::pi / omega, tables.dot1.string()));
    }
  }
  std::vector<double> headings;
  if (!forces.empty()) {
    for (const auto& [heading, x] : forces.begin()->second) headings.push_back(heading);
  }
  for (const auto& [omega, by_heading] : forces) {
    if (by_heading.size() != headings.size()) {
      throw InputError(fmt::format("{}:{}: {} headings at this period, {} at the first", tables.dot3.string(),
                                   first_line[omega], by_heading.size(), headings.size()));
    }
    Eigen::MatrixXcd x(n, Eigen::Index(headings.size()));
    Eigen::Index k = 0;
    for (const auto& [heading, column] : by_heading) {
      if (heading != headings[std::size_t(k)]) {
        throw InputError(fmt::format("{}:{}: heading {} deg is not among the headings of the first period",
                                     tables.dot3.string(), first_line[omega], heading));
      }
      x.col(k++) = column;
    }
    db.excitation.push_back({omega, headings, std::move(x)});
  }

  // .hst: hydrostatics; absent entries are zero.
  db.stiffness = Eigen::MatrixXd::Zero(n, n);
  for (const auto& c : tables.stiffness) {
    const int i = check_index(c.i, tables.hst, c.line), j = check_index(c.j, tables.hst, c.line);
    db.stiffness(i, j) = c.value * rho * g * std::pow(L, exponent(rotational, i, j) - 1);
  }
  return db;
}

}  // namespace bemgen::format
