#include "tdsim/hydro_database.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>

#include "bemgen/format/sidecar.hpp"
#include "bemgen/format/wamit.hpp"
#include "meshes/error.hpp"
#include "meshes/files.hpp"
#include "shapefn/kinematics.hpp"
#include "tdsim/radiation.hpp"

namespace tdsim {

namespace {

using meshes::InputError;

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

/// The sidecar's metadata; its ρ, g (and ULEN, when the model gives one) must be the water's.
void read_sidecar(HydroDatabase& db, const meshes::Water& water, std::optional<double> ulen) {
  const auto sidecar = bemgen::format::read_sidecar(with(db.prefix, ".yaml"));
  auto agree = [&](const std::string& where, double value, double expected, const char* what) {
    if (std::abs(value - expected) > 1e-6 * std::abs(expected)) {
      throw InputError(fmt::format("{}: the database was computed with {} = {} but the water has {} = {}", where, what,
                                   value, what, expected));
    }
  };
  agree(sidecar.where.density, sidecar.density, water.density, "density");
  agree(sidecar.where.gravity, sidecar.gravity, water.gravity, "gravity");
  if (ulen) agree(sidecar.where.ulen, sidecar.ulen, *ulen, "ULEN");
  db.density = sidecar.density;
  db.gravity = sidecar.gravity;
  db.ulen = sidecar.ulen;
  db.depth = sidecar.depth;
  for (const auto& m : sidecar.modes) db.modes.push_back({m.name, m.rotation});
  db.static_buoyancy = sidecar.static_buoyancy;
  for (const auto& c : sidecar.components) db.components.push_back({c.name, c.volume, c.cob});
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
  const auto& names = shapefn::rigid_dof_names;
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

std::optional<std::filesystem::path> wamit_out_beside(const std::filesystem::path& prefix) {
  const auto file = with(prefix, ".out");
  if (!meshes::is_file(file)) return std::nullopt;
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  if (first.find("generated by tdsim") != std::string::npos) return std::nullopt;
  return file;
}

HydroDatabase read_wamit(const std::filesystem::path& prefix, const meshes::Water& water, std::optional<double> ulen) {
  if (ulen && (!(*ulen > 0.0) || !std::isfinite(*ulen)))
    throw InputError(fmt::format("ULEN must be > 0 m, got {}", *ulen));
  HydroDatabase db;
  db.prefix = prefix;
  db.density = water.density;
  db.gravity = water.gravity;
  db.ulen = ulen.value_or(1.0);
  const auto tables = bemgen::format::read_wamit_tables(prefix);
  db.has_sidecar = meshes::is_file(with(prefix, ".yaml"));
  if (db.has_sidecar) read_sidecar(db, water, ulen);
  if (const auto out = wamit_out_beside(prefix)) {
    db.out = bemgen::format::read_wamit_out(*out);
    reconcile_out(db, *db.out, water, ulen);
  }

  const int n = tables.mode_count;
  if (db.has_sidecar && int(db.modes.size()) != n) {
    throw InputError(fmt::format("{}: {} modes in .1 and .hst, but the sidecar '{}' lists {}", tables.dot1.string(), n,
                                 with(prefix, ".yaml").string(), db.modes.size()));
  }
  if (!db.has_sidecar) default_modes(db, n, tables.dot1);
  std::vector<bool> rotational;
  for (const auto& m : db.modes) rotational.push_back(m.rotation);
  auto wamit = bemgen::format::dimensional(tables, rotational, db.density, db.gravity, db.ulen);

  // The limits first, then the finite frequencies ascending (the format's order).
  std::optional<Eigen::MatrixXd> a_inf;
  std::vector<double> omegas;
  for (auto& r : wamit.radiation) {
    if (r.omega == 0.0) {
      db.added_mass_zero = std::move(r.added_mass);
    } else if (std::isinf(r.omega)) {
      a_inf = std::move(r.added_mass);
    } else {
      omegas.push_back(r.omega);
      db.added_mass.push_back(std::move(r.added_mass));
      db.damping.push_back(std::move(r.damping));
    }
  }
  db.omega = Eigen::Map<const Eigen::VectorXd>(omegas.data(), Eigen::Index(omegas.size()));
  if (!wamit.excitation.empty()) {
    const auto& headings = wamit.excitation.front().headings_deg;
    db.headings_deg = Eigen::Map<const Eigen::VectorXd>(headings.data(), Eigen::Index(headings.size()));
  }
  // Without a .3 the database has no exciting forces: still water only (System refuses waves).
  for (auto& x : wamit.excitation) db.excitation.push_back(std::move(x.force));
  db.hydrostatic_stiffness = std::move(wamit.stiffness);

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

void HydroDatabase::append_dry_modes(const std::vector<HydroModeInfo>& dry) {
  const auto n = static_cast<Eigen::Index>(modes.size()), m = n + static_cast<Eigen::Index>(dry.size());
  const auto pad = [&](Eigen::MatrixXd& a) {
    Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(m, m);
    padded.topLeftCorner(n, n) = a;
    a = std::move(padded);
  };
  for (auto& a : added_mass) pad(a);
  for (auto& b : damping) pad(b);
  if (added_mass_zero) pad(*added_mass_zero);
  pad(added_mass_infinite);
  pad(hydrostatic_stiffness);
  for (auto& x : excitation) {
    Eigen::MatrixXcd padded = Eigen::MatrixXcd::Zero(m, x.cols());
    padded.topRows(n) = x;
    x = std::move(padded);
  }
  if (static_buoyancy.size() == n) {
    static_buoyancy.conservativeResize(m);
    static_buoyancy.tail(m - n).setZero();
  }
  modes.insert(modes.end(), dry.begin(), dry.end());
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
