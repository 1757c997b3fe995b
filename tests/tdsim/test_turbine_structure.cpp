// The turbine as the platform's superstructure (tdsim/structure/turbine_structure.hpp): the NREL 5 MW
// land tower's full-system frequencies on a fixed base against FAST's (Jonkman et al. 2009, table
// 9-1), its modal mass and stiffness against the beam's assumed-modes integrals (an independent
// route), the chain's velocities and accelerations against finite differences of its positions, and
// the conservation of energy with a spinning rotor on the swaying tower. SI units.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <numbers>

#include "../meshes/helpers.hpp"
#include "meshes/substructure.hpp"
#include "tdsim/structure/turbine_structure.hpp"

namespace {

constexpr double hz = 0.5 / std::numbers::pi;

tdsim::TurbineConfig land_turbine(std::vector<std::string> dofs) {
  const auto dir = test::source_dir() / "examples" / "nrel5mw";
  tdsim::TurbineConfig t;
  t.definition = std::make_shared<const tdsim::TurbineDefinition>(
      tdsim::read_turbine_file(dir / "turbine.yaml", dir / "tower-land.yaml"));
  t.dofs = std::move(dofs);
  t.where = "test";
  return t;
}

/// A platform to carry the turbine (the OC3 spar); a fixed base holds its DOFs at 0.
meshes::Substructure platform() {
  return meshes::load_substructure(test::source_dir() / "examples/oc3/substructure.yaml");
}

/// The carried DOFs' block of the mass and of the stiffness (springs plus gravity) at q = 0: the
/// turbine on a fixed base.
struct FixedBase {
  Eigen::MatrixXd mass, stiffness;
};
FixedBase fixed_base(const tdsim::Structure& s) {
  const int n = s.dof_count(), first = s.hydro_dof_count(), c = n - first;
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(n);
  const Eigen::MatrixXd k = s.modal_stiffness() + s.gravity_stiffness(rest);
  return {s.mass_matrix(rest).bottomRightCorner(c, c), k.bottomRightCorner(c, c)};
}

}  // namespace

// Jonkman, Butterfield, Musial, Scott (2009), NREL/TP-500-38060, table 9-1, FAST (locked generator,
// parked rotor): 1st tower fore-aft 0.3240 Hz, side-side 0.3120 Hz; 2nd fore-aft 2.9003 Hz,
// side-side 2.9361 Hz. Here the blades are rigid (their flexibility is not in the tree yet), which
// the first modes barely feel; FAST's 2nd tower modes couple with the blades' flap and edge.
TEST(TurbineStructure, LandTowerFrequenciesMatchFast) {
  const tdsim::Superstructure carried =
      tdsim::turbine_superstructure(land_turbine({"TwFADOF1", "TwSSDOF1", "TwFADOF2", "TwSSDOF2"}), 9.80665);
  const tdsim::Structure s(platform(), {}, {}, 9.80665, carried);
  const FixedBase f = fixed_base(s);
  // Identify each mode by its dominant DOF.
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (f.stiffness + f.stiffness.transpose()),
                                                                      f.mass);
  std::map<std::string, double> by_dof;
  for (int k = 0; k < 4; ++k) {
    Eigen::Index dof;
    eig.eigenvectors().col(k).cwiseAbs().maxCoeff(&dof);
    by_dof[carried.dofs[std::size_t(dof)]] = std::sqrt(eig.eigenvalues()[k]) * hz;
  }
  EXPECT_NEAR(by_dof["TwFADOF1"], 0.3240, 0.03 * 0.3240);
  EXPECT_NEAR(by_dof["TwSSDOF1"], 0.3120, 0.03 * 0.3120);
  RecordProperty("second_fore_aft_hz", std::to_string(by_dof["TwFADOF2"]));
  RecordProperty("second_side_side_hz", std::to_string(by_dof["TwSSDOF2"]));
  std::cout << "tower modes (Hz): FA1 " << by_dof["TwFADOF1"] << " SS1 " << by_dof["TwSSDOF1"] << " FA2 "
            << by_dof["TwFADOF2"] << " SS2 " << by_dof["TwSSDOF2"] << "\n";
}

// The chain's tower block against the beam's own integrals on the same shapes: the modal mass
// ∫ μ φ_i φ_j + the tip body's, and the stiffness ∫ EI φ_i'' φ_j'' plus the axial load's, which the
// chain gets from its stations' foreshortening under gravity (tdsim/src/structure/README.md).
TEST(TurbineStructure, TowerBlockEqualsTheBeamIntegrals) {
  for (const bool polynomial : {false, true}) {
    auto config = land_turbine({"TwFADOF1", "TwFADOF2"});
    config.elastodyn_tower_shapes = polynomial;
    const double g = 9.80665;
    const tdsim::Structure s(platform(), {}, {}, g, tdsim::turbine_superstructure(config, g));
    const FixedBase f = fixed_base(s);
    const tdsim::Beam beam = config.definition->tower_beam(true, g);
    std::vector<tdsim::ModeShape> shapes;
    if (polynomial) {
      shapes = config.definition->tower_structure->fore_aft.mode_shapes;
    } else {
      const auto modes = tdsim::beam_modes(beam, 2);
      shapes = {tdsim::ModeShape::finite_element(modes, 0, beam.length),
                tdsim::ModeShape::finite_element(modes, 1, beam.length)};
    }
    const tdsim::AssumedModes expected = tdsim::assumed_modes(beam, shapes);
    EXPECT_LT((f.mass - expected.mass).norm(), 2e-3 * expected.mass.norm()) << polynomial << "\n"
                                                                            << f.mass << "\n"
                                                                            << expected.mass;
    EXPECT_LT((f.stiffness - expected.stiffness).norm(), 2e-3 * expected.stiffness.norm()) << polynomial << "\n"
                                                                                           << f.stiffness << "\n"
                                                                                           << expected.stiffness;
  }
}

// Every DOF at once, the platform moving too: the rotor apex's velocity and the rotor's angular
// velocity are J v, and J̇ v is the rate of J v along the motion (central differences).
TEST(TurbineStructure, ChainVelocitiesAndBiasesMatchFiniteDifferences) {
  const std::vector<std::string> all(tdsim::kTurbineDofs.begin(), tdsim::kTurbineDofs.end());
  const tdsim::Structure s(platform(), {}, {}, 9.80665, tdsim::turbine_superstructure(land_turbine(all), 9.80665));
  const int n = s.dof_count();
  ASSERT_EQ(n, 13);
  Eigen::VectorXd q(n), v(n);
  q << 0.4, -0.3, 0.2, 0.05, -0.08, 0.1, 0.6, -0.4, 0.05, 0.03, 0.02, 1.3, 0.01;
  v << 0.2, 0.1, -0.3, 0.02, 0.03, -0.01, 0.5, 0.3, -0.2, 0.1, 0.05, 1.2, 0.02;
  const double h = 1e-6;
  // The tower top (its deflection, slopes and foreshortening), the nacelle and the rotor.
  for (const int frame :
       {s.superstructure().frame_index(tdsim::kTowerTopFrame), s.superstructure().frame_index(tdsim::kNacelleFrame),
        s.superstructure().frame_index(tdsim::kRotorFrame)}) {
    const tdsim::FrameMotion m = s.carried_motion(frame, q, v);
    const tdsim::FrameMotion ahead = s.carried_motion(frame, q + h * v, v);
    const tdsim::FrameMotion behind = s.carried_motion(frame, q - h * v, v);
    const Eigen::Vector3d velocity = (ahead.origin - behind.origin) / (2 * h);
    const Eigen::Matrix3d turn = (ahead.rotation * behind.rotation.transpose() - Eigen::Matrix3d::Identity()) / (2 * h);
    const Eigen::Matrix3d skew = 0.5 * (turn - turn.transpose());
    const Eigen::Vector3d omega(skew(2, 1), skew(0, 2), skew(1, 0));
    EXPECT_LT((m.jacobian * v - m.velocity).norm(), 1e-12 * m.velocity.norm()) << frame;
    EXPECT_LT((m.jacobian.topRows<3>() * v - velocity).norm(), 1e-6 * velocity.norm()) << frame;
    EXPECT_LT((m.jacobian.bottomRows<3>() * v - omega).norm(), 1e-6 * omega.norm()) << frame;
    const Eigen::Matrix<double, 6, 1> bias = (ahead.jacobian * v - behind.jacobian * v) / (2 * h);
    EXPECT_LT((m.bias - bias).norm(), 1e-5 * bias.norm()) << frame << "\n" << m.bias << "\n" << bias;
  }
}

namespace {

/// RK4 on the DOFs in `free` (the others held at 0) without damping: the largest change of the
/// total energy over `duration`, relative to the energy of the motion (kinetic plus the springs').
double energy_drift(const tdsim::Structure& s, const std::vector<int>& free, Eigen::VectorXd q, Eigen::VectorXd v,
                    double duration, double dt) {
  const auto n = static_cast<Eigen::Index>(free.size());
  const auto acceleration = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
    Eigen::MatrixXd m;
    Eigen::VectorXd f;
    s.dynamics(qq, vv, m, f);
    Eigen::MatrixXd mf(n, n);
    Eigen::VectorXd ff(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      ff[i] = f[free[std::size_t(i)]];
      for (Eigen::Index j = 0; j < n; ++j) mf(i, j) = m(free[std::size_t(i)], free[std::size_t(j)]);
    }
    const Eigen::VectorXd af = mf.llt().solve(ff);
    Eigen::VectorXd a = Eigen::VectorXd::Zero(qq.size());
    for (Eigen::Index i = 0; i < n; ++i) a[free[std::size_t(i)]] = af[i];
    return a;
  };
  const auto energy = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
    return s.kinetic_energy(qq, vv) + s.potential_energy(qq);
  };
  const double e0 = energy(q, v);
  const double scale = s.kinetic_energy(q, v) + 0.5 * q.dot(s.modal_stiffness() * q);
  double worst = 0.0;
  for (double t = 0.0; t < duration; t += dt) {
    const Eigen::VectorXd a1 = acceleration(q, v);
    const Eigen::VectorXd q2 = q + 0.5 * dt * v, v2 = v + 0.5 * dt * a1;
    const Eigen::VectorXd a2 = acceleration(q2, v2);
    const Eigen::VectorXd q3 = q + 0.5 * dt * v2, v3 = v + 0.5 * dt * a2;
    const Eigen::VectorXd a3 = acceleration(q3, v3);
    const Eigen::VectorXd q4 = q + dt * v3, v4 = v + dt * a3;
    const Eigen::VectorXd a4 = acceleration(q4, v4);
    q += dt / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
    v += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    worst = std::max(worst, std::abs(energy(q, v) - e0));
  }
  return worst / scale;
}

}  // namespace

// No damping: released from a tower-top offset with the rotor spinning, the turbine's energy stays
// (the velocity terms do no work, gravity and the springs are conservative) — on a fixed base under
// gravity, and on a platform floating free in space, every DOF coupled; over 10 s, as RK4 converges.
TEST(TurbineStructure, EnergyIsConservedWithTheRotorSpinningOnTheSwayingTower) {
  const std::vector<std::string> all(tdsim::kTurbineDofs.begin(), tdsim::kTurbineDofs.end());
  for (const double g : {9.80665, 0.0}) {
    tdsim::Superstructure carried = tdsim::turbine_superstructure(land_turbine(all), 9.80665);
    carried.damping.setZero();
    const tdsim::Structure s(platform(), {}, {}, g, carried);
    const int n = s.dof_count(), first = s.hydro_dof_count();
    std::vector<int> free;
    for (int k = g > 0.0 ? first : 0; k < n; ++k) free.push_back(k);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n);
    q[first] = 0.5;       // TwFADOF1, m
    q[first + 1] = 0.3;   // TwSSDOF1
    q[first + 2] = 0.02;  // TwFADOF2
    q[first + 4] = 0.01;  // YawDOF, rad
    v[first + 5] = 1.2;   // GenDOF, rad/s
    if (g == 0.0) v.head<6>() << 0.1, -0.05, 0.02, 0.01, 0.02, -0.01;
    // What drift there is, is RK4's: it falls as dt⁴ or faster.
    const double coarse = energy_drift(s, free, q, v, 10.0, 0.005), fine = energy_drift(s, free, q, v, 10.0, 0.0025);
    EXPECT_LT(coarse, 1e-5) << "g = " << g;
    EXPECT_GT(coarse / fine, 16.0) << "g = " << g << ": " << coarse << " " << fine;
  }
}

// The tower as a flexible member (its inertia invariants summed once per evaluation) against the
// same points as point-mass bodies, each on a frame of its own composed from the tower base: the
// mass matrix, the velocity and gravity terms, gravity's force and the potential energy at a state
// with every DOF moving agree to round-off.
TEST(TurbineStructure, FlexibleMemberEqualsItsPointsOnFramesOfTheirOwn) {
  const std::vector<std::string> all(tdsim::kTurbineDofs.begin(), tdsim::kTurbineDofs.end());
  const tdsim::Superstructure member = tdsim::turbine_superstructure(land_turbine(all), 9.80665);
  ASSERT_EQ(member.members.size(), 1u);
  tdsim::Superstructure points = member;
  points.members.clear();
  const auto& tower = member.members.front();
  const auto nc = static_cast<Eigen::Index>(member.dofs.size());
  const Eigen::Index k = tower.deflection.front().cols();
  Eigen::Vector3d base_origin = Eigen::Vector3d::Zero();
  for (int f = tower.frame; f >= 0; f = member.frames[std::size_t(f)].parent) {
    base_origin += member.frames[std::size_t(f)].offset;
  }
  for (std::size_t p = 0; p < tower.masses.size(); ++p) {
    tdsim::CarriedFrame station;
    station.name = "point";
    station.parent = tower.frame;
    station.offset = tower.rest[p];
    station.translation = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nc);
    station.translation.middleCols(tower.first_dof, k) = tower.deflection[p];
    station.rotation = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nc);
    station.shortening_axis = tower.shortening_axis;
    station.shortening = Eigen::MatrixXd::Zero(nc, nc);
    station.shortening.block(tower.first_dof, tower.first_dof, k, k) = tower.shortening[p];
    points.frames.push_back(station);
    meshes::MassProperties mass;
    mass.mass = tower.masses[p];
    mass.cog = base_origin + tower.rest[p];
    mass.inertia.setZero();
    points.bodies.push_back({"point", static_cast<int>(points.frames.size()) - 1, mass});
  }
  const tdsim::Structure a(platform(), {}, {}, 9.80665, member), b(platform(), {}, {}, 9.80665, points);
  const int n = a.dof_count();
  Eigen::VectorXd q(n), v(n);
  q << 0.4, -0.3, 0.2, 0.05, -0.08, 0.1, 0.6, -0.4, 0.05, 0.03, 0.02, 1.3, 0.01;
  v << 0.2, 0.1, -0.3, 0.02, 0.03, -0.01, 0.5, 0.3, -0.2, 0.1, 0.05, 1.2, 0.02;
  Eigen::MatrixXd ma, mb;
  Eigen::VectorXd fa, fb;
  a.dynamics(q, v, ma, fa);
  b.dynamics(q, v, mb, fb);
  EXPECT_LT((ma - mb).norm(), 1e-12 * mb.norm());
  EXPECT_LT((fa - fb).norm(), 1e-12 * fb.norm());
  EXPECT_LT((a.gravity_force(q) - b.gravity_force(q)).norm(), 1e-12 * b.gravity_force(q).norm());
  EXPECT_NEAR(a.potential_energy(q), b.potential_energy(q), 1e-12 * std::abs(b.potential_energy(q)));
  EXPECT_DOUBLE_EQ(a.total_mass(), b.total_mass());
}
