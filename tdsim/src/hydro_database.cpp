#include "tdsim/hydro_database.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "meshes/config.hpp"
#include "meshes/error.hpp"
#include "tdsim/radiation.hpp"
#include "tdsim/wamit_out.hpp"

namespace tdsim {

namespace {

using meshes::InputError;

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

/// A WAMIT mode index (1-based) from a parsed field; returns it 0-based.
int mode_index(double field, const std::filesystem::path& path, int line) {
  if (field < 1.0 || field != std::floor(field) || field > 1e6) {
    throw InputError(fmt::format("{}:{}: mode index {} is not a positive integer", path.string(), line, field));
  }
  return static_cast<int>(field) - 1;
}

std::filesystem::path with(const std::filesystem::path& prefix, const char* extension) {
  return prefix.string() + extension;
}

/// Linear interpolation weight of x in the ascending grid: index k and fraction in [0, 1] of [k, k+1].
std::pair<Eigen::Index, double> bracket(const Eigen::VectorXd& grid, double x) {
  const Eigen::Index n = grid.size();
  if (n == 1 || x <= grid(0)) return {0, 0.0};
  if (x >= grid(n - 1)) return {n - 2, 1.0};
  const auto k = static_cast<Eigen::Index>(std::upper_bound(grid.data(), grid.data() + n, x) - grid.data()) - 1;
  return {k, (x - grid(k)) / (grid(k + 1) - grid(k))};
}

void read_sidecar(HydroDatabase& db, const meshes::Water& water, std::optional<double> ulen) {
  const auto node = meshes::ConfigNode::load_file(with(db.prefix, ".yaml"));
  auto agree = [&](const char* key, double expected, const char* what) {
    const double value = node.number(key);
    if (std::abs(value - expected) > 1e-6 * std::abs(expected)) {
      node.child(key).fail(
          fmt::format("the database was computed with {} = {} but the water has {} = {}", what, value, what, expected));
    }
    return value;
  };
  db.density = agree("density", water.density, "density");
  db.gravity = agree("gravity", water.gravity, "gravity");
  db.ulen = node.positive("ulen");
  if (ulen) agree("ulen", *ulen, "ULEN");
  db.depth = node.number_or("depth", std::numeric_limits<double>::infinity());
  const auto modes = node.child("modes");
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const auto m = modes.element(k);
    const std::string type = m.string("type");
    if (type != "translation" && type != "rotation") m.child("type").fail("expected 'translation' or 'rotation'");
    db.modes.push_back({m.string("name"), type == "rotation"});
  }
  if (const auto f0 = node.optional_child("static_buoyancy")) {
    const auto values = f0->as_numbers();
    if (values.size() != db.modes.size()) {
      f0->fail(fmt::format("expected {} numbers, one per mode, got {}", db.modes.size(), values.size()));
    }
    db.static_buoyancy = Eigen::Map<const Eigen::VectorXd>(values.data(), Eigen::Index(values.size()));
  }
  if (const auto components = node.optional_child("components")) {
    for (std::size_t k = 0; k < components->size(); ++k) {
      const auto c = components->element(k);
      db.components.push_back({c.string("name"), c.number("volume"), c.vector3("cob")});
    }
  }
}

/// What the .out says against what the model and water say: the model's value wins (ULEN only when
/// the model gives one; else the sidecar's, else the .out's), and a disagreement is a note.
void reconcile_out(HydroDatabase& db, const WamitOut& out, const meshes::Water& water, std::optional<double> ulen) {
  const auto differ = [](double a, double b) { return std::abs(a - b) > 1e-6 * std::max(std::abs(a), std::abs(b)); };
  const auto where = [&](int line) { return fmt::format("{}:{}", out.path.string(), line); };
  if (out.ulen) {
    if (ulen && differ(*ulen, *out.ulen)) {
      db.notes.push_back(
          fmt::format("{}: ULEN {:g} m, but hydro.ulen = {:g} m is used", where(out.line_of_ulen), *out.ulen, *ulen));
    } else if (!ulen && !db.has_sidecar) {
      db.ulen = *out.ulen;
    }
  }
  if (out.gravity && differ(*out.gravity, water.gravity)) {
    db.notes.push_back(fmt::format("{}: gravity {:g} m/s², but the water's {:g} m/s² is used",
                                   where(out.line_of_gravity), *out.gravity, water.gravity));
  }
  if (out.density && differ(*out.density, water.density)) {
    db.notes.push_back(fmt::format("{}: water density {:g} kg/m³, but the water's {:g} kg/m³ is used",
                                   where(out.line_of_density), *out.density, water.density));
  }
  if (out.depth && (std::isinf(*out.depth) != std::isinf(water.depth) ||
                    (std::isfinite(water.depth) && differ(*out.depth, water.depth)))) {
    db.notes.push_back(fmt::format("{}: water depth {:g} m, but the substructure's water is {:g} m deep",
                                   where(out.line_of_depth), *out.depth, water.depth));
  }
}

/// Modes when there is no sidecar (real WAMIT output): surge .. yaw, then provisional names for the
/// rest — more bodies (surge2 …) or generalized modes (mode7 …); the System names them from the
/// model's hydro.bodies or hydro.modes.
void default_modes(HydroDatabase& db, int n, const std::filesystem::path& file) {
  if (n < 6) {
    throw InputError(fmt::format("{}: {} modes without a sidecar '{}'; real WAMIT output has 6 rigid modes per body",
                                 file.string(), n, with(db.prefix, ".yaml").string()));
  }
  static const char* names[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int k = 0; k < n; ++k) {
    const int body = k / 6 + 1;
    if (n % 6 != 0 && k >= 6) {
      db.modes.push_back({fmt::format("mode{}", k + 1), false});
    } else {
      db.modes.push_back({body == 1 ? names[k % 6] : fmt::format("{}{}", names[k % 6], body), k % 6 >= 3});
    }
  }
}

}  // namespace

HydroDatabase read_wamit(const std::filesystem::path& prefix, const meshes::Water& water, std::optional<double> ulen) {
  if (ulen && (!(*ulen > 0.0) || !std::isfinite(*ulen)))
    throw InputError(fmt::format("ULEN must be > 0 m, got {}", *ulen));
  HydroDatabase db;
  db.prefix = prefix;
  db.density = water.density;
  db.gravity = water.gravity;
  db.ulen = ulen.value_or(1.0);
  const auto path1 = with(prefix, ".1"), path3 = with(prefix, ".3"), path_hst = with(prefix, ".hst");
  for (const auto& p : {path1, path_hst}) {
    if (!std::filesystem::is_regular_file(p)) {
      throw meshes::IoError(fmt::format("the WAMIT file '{}' does not exist", p.string()));
    }
  }
  db.has_sidecar = std::filesystem::is_regular_file(with(prefix, ".yaml"));
  if (db.has_sidecar) read_sidecar(db, water, ulen);
  if (std::filesystem::is_regular_file(with(prefix, ".out"))) {
    db.out = read_wamit_out(with(prefix, ".out"));
    reconcile_out(db, *db.out, water, ulen);
  }

  const auto lines1 = read_numbers(path1, "PER I J A [B]", {4, 5});
  // Without a .3 the database has no exciting forces: still water only (System refuses waves).
  const auto lines3 = std::filesystem::is_regular_file(path3) ? read_numbers(path3, "PER BETA I |X| phase Re Im", {7})
                                                              : std::vector<Line>{};
  const auto lines_hst = read_numbers(path_hst, "I J C", {3});

  // The mode count: the highest index of .1 and .hst (WAMIT leaves vanishing entries out of .1 but
  // writes every pair into .hst); .3 may not go beyond it.
  int n = 0;
  for (const auto& l : lines1) {
    n = std::max({n, mode_index(l.values[1], path1, l.number) + 1, mode_index(l.values[2], path1, l.number) + 1});
  }
  if (n == 0) throw InputError(fmt::format("{}: no added-mass entries", path1.string()));
  for (const auto& l : lines_hst) {
    n = std::max({n, mode_index(l.values[0], path_hst, l.number) + 1, mode_index(l.values[1], path_hst, l.number) + 1});
  }
  auto check_index = [&](double field, const std::filesystem::path& path, int line) {
    const int index = mode_index(field, path, line);
    if (index >= n) {
      throw InputError(fmt::format("{}:{}: mode index {} beyond the {} modes of {} and {}", path.string(), line,
                                   index + 1, n, path1.filename().string(), path_hst.filename().string()));
    }
    return index;
  };
  if (db.has_sidecar && int(db.modes.size()) != n) {
    throw InputError(fmt::format("{}: {} modes in .1 and .hst, but the sidecar '{}' lists {}", path1.string(), n,
                                 with(prefix, ".yaml").string(), db.modes.size()));
  }
  if (!db.has_sidecar) default_modes(db, n, path1);

  const double L = db.ulen, rho = db.density, g = db.gravity;
  auto k_exponent = [&](int i, int j) { return 3 + int(db.modes[i].rotation) + int(db.modes[j].rotation); };

  // .1: radiation, grouped by the period as written.
  std::map<double, std::pair<Eigen::MatrixXd, Eigen::MatrixXd>> by_omega;  // finite ω → (A, B)
  std::optional<Eigen::MatrixXd> a_zero, a_inf;
  for (const auto& l : lines1) {
    const double period = l.values[0];
    const int i = check_index(l.values[1], path1, l.number), j = check_index(l.values[2], path1, l.number);
    const double scale = rho * std::pow(L, k_exponent(i, j));
    if (period == -1.0 || period == 0.0) {
      auto& a = period == -1.0 ? a_zero : a_inf;
      if (!a) a = Eigen::MatrixXd::Zero(n, n);
      (*a)(i, j) = l.values[3] * scale;
      continue;
    }
    if (period < 0.0) {
      throw InputError(fmt::format("{}:{}: period {} s (expected > 0, or −1 for ω = 0, 0 for ω = ∞)", path1.string(),
                                   l.number, period));
    }
    if (l.values.size() != 5) {
      throw InputError(fmt::format("{}:{}: expected 'PER I J A B' at a finite period", path1.string(), l.number));
    }
    const double omega = 2.0 * std::numbers::pi / period;
    auto [it, fresh] = by_omega.try_emplace(omega);
    if (fresh) it->second = {Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
    it->second.first(i, j) = l.values[3] * scale;
    it->second.second(i, j) = l.values[4] * scale * omega;
  }
  if (by_omega.empty()) throw InputError(fmt::format("{}: no finite period", path1.string()));
  db.omega.resize(Eigen::Index(by_omega.size()));
  Eigen::Index k = 0;
  for (auto& [omega, ab] : by_omega) {
    db.omega(k++) = omega;
    db.added_mass.push_back(std::move(ab.first));
    db.damping.push_back(std::move(ab.second));
  }
  db.added_mass_zero = a_zero;

  // .3: excitation, per period and heading.
  std::map<double, std::map<double, Eigen::VectorXcd>> forces;  // ω → heading → X
  std::map<double, int> first_line;
  for (const auto& l : lines3) {
    const double period = l.values[0];
    if (period <= 0.0) continue;  // ω = 0 and ω = ∞ are no wave frequencies
    const double omega = 2.0 * std::numbers::pi / period;
    if (!by_omega.contains(omega)) {
      throw InputError(fmt::format("{}:{}: period {} s is not among the periods of {}", path3.string(), l.number,
                                   period, path1.string()));
    }
    const int i = check_index(l.values[2], path3, l.number);
    auto [it, fresh] = forces[omega].try_emplace(l.values[1]);
    if (fresh) it->second = Eigen::VectorXcd::Zero(n);
    it->second(i) =
        std::complex<double>(l.values[5], l.values[6]) * rho * g * std::pow(L, 2 + int(db.modes[i].rotation));
    first_line.try_emplace(omega, l.number);
  }
  for (const auto& [omega, ab] : by_omega) {
    if (!forces.empty() && !forces.contains(omega)) {
      throw InputError(fmt::format("{}: no exciting force at the period {:.6g} s of {}", path3.string(),
                                   2.0 * std::numbers::pi / omega, path1.string()));
    }
  }
  const auto& first = forces.empty() ? std::map<double, Eigen::VectorXcd>{} : forces.begin()->second;
  db.headings_deg.resize(Eigen::Index(first.size()));
  k = 0;
  for (const auto& [heading, x] : first) db.headings_deg(k++) = heading;
  for (const auto& [omega, by_heading] : forces) {
    Eigen::MatrixXcd x(n, db.headings_deg.size());
    if (by_heading.size() != first.size()) {
      throw InputError(fmt::format("{}:{}: {} headings at this period, {} at the first", path3.string(),
                                   first_line[omega], by_heading.size(), first.size()));
    }
    k = 0;
    for (const auto& [heading, column] : by_heading) {
      if (heading != db.headings_deg(k)) {
        throw InputError(fmt::format("{}:{}: heading {} deg is not among the headings of the first period",
                                     path3.string(), first_line[omega], heading));
      }
      x.col(k++) = column;
    }
    db.excitation.push_back(std::move(x));
  }

  // .hst: hydrostatics; absent entries are zero.
  db.hydrostatic_stiffness = Eigen::MatrixXd::Zero(n, n);
  for (const auto& l : lines_hst) {
    const int i = check_index(l.values[0], path_hst, l.number), j = check_index(l.values[1], path_hst, l.number);
    db.hydrostatic_stiffness(i, j) = l.values[2] * rho * g * std::pow(L, k_exponent(i, j) - 1);
  }

  if (a_inf) {
    db.added_mass_infinite = *a_inf;
  } else {
    db.added_mass_infinite = infinite_frequency_added_mass(db, retardation_functions(db, RetardationOptions{}));
    db.added_mass_infinite_extrapolated = true;
  }
  return db;
}

void HydroDatabase::reorder_coefficients(const Eigen::VectorXi& order) {
  const auto permute = [&](const Eigen::MatrixXd& m) -> Eigen::MatrixXd { return m(order, order); };
  for (auto& a : added_mass) a = permute(a);
  for (auto& b : damping) b = permute(b);
  if (added_mass_zero) added_mass_zero = permute(*added_mass_zero);
  added_mass_infinite = permute(added_mass_infinite);
  hydrostatic_stiffness = permute(hydrostatic_stiffness);
  for (auto& x : excitation) x = x(order, Eigen::indexing::all).eval();
}

Eigen::MatrixXd HydroDatabase::added_mass_at(double w) const {
  const Eigen::Index last = omega.size() - 1;
  if (w < omega(0)) {
    if (!added_mass_zero) return added_mass[0];
    return *added_mass_zero + (added_mass[0] - *added_mass_zero) * (w / omega(0));
  }
  if (w > omega(last))
    return added_mass_infinite + (added_mass[last] - added_mass_infinite) * std::pow(omega(last) / w, 2);
  if (last == 0) return added_mass[0];
  const auto [k, f] = bracket(omega, w);
  return (1.0 - f) * added_mass[k] + f * added_mass[k + 1];
}

Eigen::MatrixXd HydroDatabase::damping_at(double w) const {
  const Eigen::Index last = omega.size() - 1;
  if (w <= 0.0) return Eigen::MatrixXd::Zero(mode_count(), mode_count());
  if (w < omega(0)) return damping[0] * (w / omega(0));
  if (w > omega(last)) {
    return damping[last].cwiseProduct(
        damping_tail_exponents().unaryExpr([&](double p) { return std::pow(omega(last) / w, p); }));
  }
  if (omega.size() == 1) return damping[0];
  const auto [k, f] = bracket(omega, w);
  return (1.0 - f) * damping[k] + f * damping[k + 1];
}

Eigen::VectorXcd HydroDatabase::excitation_at(double w, double heading) const {
  if (!has_excitation()) {
    throw InputError(fmt::format("the database '{}' has no exciting forces (no {}.3 file): waves and rao need them",
                                 prefix.string(), prefix.string()));
  }
  const Eigen::Index nh = headings_deg.size();
  const double span = headings_deg(nh - 1) - headings_deg(0);
  if (span >= 360.0 - 1e-9) {
    heading = headings_deg(0) + std::fmod(std::fmod(heading - headings_deg(0), 360.0) + 360.0, 360.0);
  } else if (heading < headings_deg(0) - 1e-9 || heading > headings_deg(nh - 1) + 1e-9) {
    throw InputError(fmt::format("wave heading {:g} deg is outside the headings {:g} .. {:g} deg of the database '{}'",
                                 heading, headings_deg(0), headings_deg(nh - 1), prefix.string()));
  }
  auto at_heading = [&](const Eigen::MatrixXcd& x) -> Eigen::VectorXcd {
    if (nh == 1) return x.col(0);
    const auto [h, f] = bracket(headings_deg, heading);
    return (1.0 - f) * x.col(h) + f * x.col(h + 1);
  };
  const Eigen::Index last = omega.size() - 1;
  if (w > omega(last)) return Eigen::VectorXcd::Zero(mode_count());
  if (w <= omega(0) || omega.size() == 1) return at_heading(excitation[0]);
  const auto [k, f] = bracket(omega, w);
  return (1.0 - f) * at_heading(excitation[k]) + f * at_heading(excitation[k + 1]);
}

Eigen::MatrixXd HydroDatabase::damping_tail_exponents() const {
  const Eigen::Index last = omega.size() - 1;
  Eigen::Index inner = 0;  // the frequency nearest 0.8 ω_max
  for (Eigen::Index k = 0; k < last; ++k) {
    if (std::abs(omega(k) - 0.8 * omega(last)) < std::abs(omega(inner) - 0.8 * omega(last))) inner = k;
  }
  Eigen::MatrixXd p = Eigen::MatrixXd::Constant(mode_count(), mode_count(), 3.0);
  if (inner == last) return p;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    const double outer_b = damping[last](i, i), inner_b = damping[inner](i, i);
    if (outer_b * inner_b > 0.0) {
      p(i, i) = std::clamp(std::log(inner_b / outer_b) / std::log(omega(last) / omega(inner)), 2.0, 8.0);
    }
  }
  // Off-diagonals decay at the diagonals' mean rate: the tail is then P B(ω_max) P with
  // P = diag((ω_max/ω)^{p_i/2}), positive semidefinite whenever B(ω_max) is.
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    for (Eigen::Index j = 0; j < p.cols(); ++j) p(i, j) = 0.5 * (p(i, i) + p(j, j));
  }
  return p;
}

HydroDatabase::DampingDefiniteness HydroDatabase::damping_definiteness() const {
  Eigen::VectorXd peak = Eigen::VectorXd::Zero(mode_count());
  for (const auto& b : damping) peak = peak.cwiseMax(b.diagonal());
  const double largest = peak.size() > 0 ? peak.maxCoeff() : 0.0;
  const Eigen::VectorXd scale = peak.unaryExpr([&](double p) { return p > 1e-9 * largest ? 1.0 / std::sqrt(p) : 0.0; });
  DampingDefiniteness worst;
  for (std::size_t k = 0; k < damping.size(); ++k) {
    const Eigen::MatrixXd scaled =
        scale.asDiagonal() * (0.5 * (damping[k] + damping[k].transpose())) * scale.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scaled);
    if (eigen.eigenvalues()(0) < worst.lowest) {
      worst = {eigen.eigenvalues()(0), omega(Eigen::Index(k)), 0};
      eigen.eigenvectors().col(0).cwiseAbs().maxCoeff(&worst.dof);
    }
  }
  return worst;
}

}  // namespace tdsim
