// The turbine as the platform's superstructure (tdsim/structure/turbine_structure.hpp): the NREL 5 MW
// land turbine's full-system frequencies on a fixed base — tower, drivetrain, blades — against FAST's
// (Jonkman et al. 2009, table 9-1), the tower's and a spinning blade's modal mass and stiffness
// against the beam's assumed-modes integrals (an independent route), the chain's velocities and
// accelerations against finite differences of its positions, and the conservation of energy with a
// spinning, pitched, flexible rotor on the swaying tower. SI units.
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

/// The tower's, yaw's and shaft's DOFs, and with the blades' all of them.
const std::vector<std::string> tower_and_shaft(tdsim::kTurbineDofs.begin(), tdsim::kTurbineDofs.begin() + 7);
const std::vector<std::string> every_dof(tdsim::kTurbineDofs.begin(), tdsim::kTurbineDofs.end());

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

/// Pitch angles of the three blades (rad) to hold the blade roots at.
const Eigen::VectorXd pitch = Eigen::Vector3d(0.12, -0.05, 0.3);

/// A state of the platform and every turbine DOF (22), its positions (rates = 0) or its rates (1).
Eigen::VectorXd state_with_every_dof_moving(double rates) {
  Eigen::VectorXd x(22);
  if (rates == 0.0) {
    x << 0.4, -0.3, 0.2, 0.05, -0.08, 0.1, 0.6, -0.4, 0.05, 0.03, 0.02, 1.3, 0.01, 0.9, -0.1, 0.2, -0.7, 0.05, -0.3,
        0.5, 0.08, 0.1;
  } else {
    x << 0.2, 0.1, -0.3, 0.02, 0.03, -0.01, 0.5, 0.3, -0.2, 0.1, 0.05, 1.2, 0.02, 0.6, 0.2, -0.4, 0.3, -0.1, 0.2, -0.5,
        0.3, 0.1;
  }
  return x;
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

// The whole land turbine parked with its generator locked (GenDOF off), blades at 0° pitch, blade 1
// up, on a fixed base under gravity: its 14 DOFs (tower 4, drivetrain, 3 per blade) against FAST's
// full-system frequencies in Jonkman, Butterfield, Musial, Scott (2009), NREL/TP-500-38060, table 9-1
// (p. 30; FAST / ADAMS, Hz): tower fore-aft 0.3240 / 0.3195, side-side 0.3120 / 0.3164; drivetrain
// torsion 0.6205 / 0.6094; 1st blade asymmetric flapwise yaw 0.6664 / 0.6296 and pitch 0.6675 /
// 0.6686, collective flap 0.6993 / 0.7019; 1st blade asymmetric edgewise pitch 1.0793 / 1.0740 and yaw
// 1.0898 / 1.0877; 2nd blade asymmetric flapwise yaw 1.9337 / 1.6507 and pitch 1.9223 / 1.8558,
// collective 2.0205 / 1.9601; 2nd tower fore-aft 2.9003 / 2.8590, side-side 2.9361 / 2.9408. Each mode
// is named by the DOFs that hold most of its kinetic energy, a blade mode collective when the three
// blades move alike; the asymmetric pairs (nearly equal) are compared in ascending order.
//
// On ElastoDyn's polynomials (FAST's own shapes) every mode is within 3 % but the upper 2nd
// asymmetric flap mode (1.998 Hz, 3.3 %; ElastoDyn puts the flapwise stiffness on the chord-normal
// curvature, tdsim on the principal axes'). On tdsim's own beam modes the blades and the drivetrain
// are within 3 %; the tower's shapes, made with the rigid rotor's inertia on top, give its first
// modes within 3.5 % and its second ones (3.03, 3.20 Hz) above FAST's. On ElastoDyn's tower shapes
// with the blades' beam modes every mode is within 3 % (2.2 % the largest).
TEST(TurbineStructure, LandTurbineFrequenciesMatchFast) {
  std::vector<std::string> dofs = {"TwFADOF1", "TwSSDOF1", "TwFADOF2", "TwSSDOF2", "DrTrDOF"};
  dofs.insert(dofs.end(), every_dof.begin() + 7, every_dof.end());
  const auto group = [](const std::string& dof) {
    if (dof.starts_with("Tw") || dof == "DrTrDOF") return dof;
    return dof.substr(0, dof.find('_'));  // FlapDOF1, FlapDOF2, EdgeDOF
  };
  const std::map<std::string, std::vector<double>> fast = {{"TwFADOF1", {0.3240}},
                                                           {"TwSSDOF1", {0.3120}},
                                                           {"DrTrDOF", {0.6205}},
                                                           {"FlapDOF1 asymmetric", {0.6664, 0.6675}},
                                                           {"FlapDOF1 collective", {0.6993}},
                                                           {"EdgeDOF asymmetric", {1.0793, 1.0898}},
                                                           {"FlapDOF2 asymmetric", {1.9223, 1.9337}},
                                                           {"FlapDOF2 collective", {2.0205}},
                                                           {"TwFADOF2", {2.9003}},
                                                           {"TwSSDOF2", {2.9361}}};
  // The shapes: ElastoDyn's everywhere, tdsim's beam modes everywhere, and ElastoDyn's tower with the
  // beam's blades (`tower_mode_shapes: elastodyn`, `blade_mode_shapes: beam`).
  struct Shapes {
    const char* label;
    bool tower, blades;  // ElastoDyn's
  };
  for (const auto& [label, elastodyn_tower, elastodyn_blades] :
       {Shapes{"elastodyn", true, true}, Shapes{"beam", false, false},
        Shapes{"elastodyn tower, beam blades", true, false}}) {
    const bool elastodyn = elastodyn_tower && elastodyn_blades;
    auto config = land_turbine(dofs);
    config.elastodyn_tower_shapes = elastodyn_tower;
    config.elastodyn_blade_shapes = elastodyn_blades;
    const tdsim::Superstructure carried = tdsim::turbine_superstructure(config, 9.80665);
    const tdsim::Structure s(platform(), {}, {}, 9.80665, carried);
    const FixedBase f = fixed_base(s);
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (f.stiffness + f.stiffness.transpose()),
                                                                        f.mass);
    std::map<std::string, std::vector<double>> found;  // by name, ascending
    for (Eigen::Index k = 0; k < eig.eigenvalues().size(); ++k) {
      const Eigen::VectorXd phi = eig.eigenvectors().col(k);
      const Eigen::VectorXd energy = phi.cwiseProduct(f.mass * phi).cwiseAbs();
      std::map<std::string, double> by_group;
      for (std::size_t d = 0; d < carried.dofs.size(); ++d) by_group[group(carried.dofs[d])] += energy[Eigen::Index(d)];
      std::string name = std::max_element(by_group.begin(), by_group.end(), [](auto& a, auto& b) {
                           return a.second < b.second;
                         })->first;
      if (name.starts_with("Flap") || name.starts_with("Edge")) {
        double sum = 0.0, magnitude = 0.0;  // over the three blades' components of the group
        for (std::size_t d = 0; d < carried.dofs.size(); ++d) {
          if (group(carried.dofs[d]) != name) continue;
          sum += phi[Eigen::Index(d)];
          magnitude += std::abs(phi[Eigen::Index(d)]);
        }
        name += std::abs(sum) > 0.9 * magnitude ? " collective" : " asymmetric";
      }
      found[name].push_back(std::sqrt(eig.eigenvalues()[k]) * hz);
    }
    for (const auto& [name, values] : fast) {
      ASSERT_TRUE(found.contains(name)) << name;
      ASSERT_GE(found[name].size(), values.size()) << name;
      for (std::size_t i = 0; i < values.size(); ++i) {
        const double ours = found[name][i], error = ours / values[i] - 1.0;
        std::cout << label << " " << name << " " << i << ": " << ours << " Hz against " << values[i] << " ("
                  << 100.0 * error << " %)\n";
        RecordProperty(std::string(label) + " " + name + " " + std::to_string(i), std::to_string(ours));
        const bool tower = name.starts_with("Tw");
        if (elastodyn_tower && !elastodyn_blades) {
          EXPECT_LT(std::abs(error), 0.03) << label << " " << name << " " << i;
        } else if (elastodyn) {
          EXPECT_LT(std::abs(error), name == "FlapDOF2 asymmetric" && i == 1 ? 0.035 : 0.03) << name << " " << i;
        } else if (!tower) {
          EXPECT_LT(std::abs(error), 0.03) << name << " " << i;
        } else if (name.ends_with("1")) {
          EXPECT_LT(std::abs(error), 0.035) << name;
        }
      }
    }
  }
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

// A blade spinning at 12.1 rpm (the rated speed) in the tree, no gravity, untwisted and without
// precone so that it bends in the planes of the beam model: its block of the mass matrix and of the
// stiffness −∂Q/∂q at that speed — the bending stiffness plus what the tree's rotation does to the
// foreshortened, deflected points — against the beam's assumed-modes integrals on the same shapes
// with the centrifugal tension ∫ μ Ω² r (flapwise) and, in the plane of rotation, the lateral
// softening −Ω² ∫ μ φ_i φ_j (edgewise): two independent routes to the centrifugal stiffening. The
// tree's blade is a point per station interval at its centre of mass (the beam's integrals are
// exact): the modal mass within 0.3 %.
TEST(TurbineStructure, SpinningBladeBlockEqualsTheBeamIntegrals) {
  auto config = land_turbine({"GenDOF", "FlapDOF1_1", "FlapDOF2_1", "EdgeDOF_1"});
  tdsim::TurbineDefinition definition = *config.definition;
  definition.rotor.precone = 0.0;
  for (double& twist : definition.blade_structure->structural_twist) twist = 0.0;
  config.definition = std::make_shared<const tdsim::TurbineDefinition>(definition);
  const tdsim::Structure s(platform(), {}, {}, 0.0, tdsim::turbine_superstructure(config, 0.0));
  const double speed = 12.1 * 2.0 * std::numbers::pi / 60.0;
  const int n = s.dof_count(), generator = s.find_dof("GenDOF"), flap = s.find_dof("FlapDOF1_1");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n);
  v[generator] = speed;
  const auto force = [&](const Eigen::VectorXd& at) {
    Eigen::MatrixXd m;
    Eigen::VectorXd f;
    s.dynamics(at, v, m, f);
    return f;
  };
  Eigen::Matrix3d stiffness;
  const double h = 1e-5;
  for (int j = 0; j < 3; ++j) {
    Eigen::VectorXd ahead = q, behind = q;
    ahead[flap + j] += h;
    behind[flap + j] -= h;
    stiffness.col(j) = -(force(ahead) - force(behind)).segment(flap, 3) / (2.0 * h);
  }
  const Eigen::Matrix3d mass = s.mass_matrix(q).block(flap, flap, 3, 3);
  for (const bool flapwise : {true, false}) {
    const tdsim::Beam beam = definition.blade_beam(flapwise, speed);
    const auto modes = tdsim::beam_modes(definition.blade_beam(flapwise, 0.0), flapwise ? 2 : 1);
    std::vector<tdsim::ModeShape> shapes;
    for (int m = 0; m < (flapwise ? 2 : 1); ++m)
      shapes.push_back(tdsim::ModeShape::finite_element(modes, m, beam.length));
    const tdsim::AssumedModes expected = tdsim::assumed_modes(beam, shapes);
    const int first = flapwise ? 0 : 2, count = flapwise ? 2 : 1;
    const Eigen::MatrixXd k = stiffness.block(first, first, count, count), m = mass.block(first, first, count, count);
    EXPECT_LT((0.5 * (k + k.transpose()) - expected.stiffness).norm(), 2e-3 * expected.stiffness.norm())
        << flapwise << "\n"
        << k << "\n"
        << expected.stiffness;
    EXPECT_LT((m - expected.mass).norm(), 4e-3 * expected.mass.norm()) << flapwise << "\n"
                                                                       << m << "\n"
                                                                       << expected.mass;
  }
  // Flap and edge do not couple without twist (beyond round-off of the differences).
  EXPECT_LT(std::abs(stiffness(0, 2)) + std::abs(stiffness(1, 2)), 1e-6 * stiffness.norm());
}

// Every DOF at once, the platform moving too: the rotor apex's velocity and the rotor's angular
// velocity are J v, and J̇ v is the rate of J v along the motion (central differences).
TEST(TurbineStructure, ChainVelocitiesAndBiasesMatchFiniteDifferences) {
  const tdsim::Structure s(platform(), {}, {}, 9.80665,
                           tdsim::turbine_superstructure(land_turbine(every_dof), 9.80665));
  const int n = s.dof_count();
  ASSERT_EQ(n, 22);
  ASSERT_EQ(s.prescribed_count(), 3);
  const Eigen::VectorXd q = state_with_every_dof_moving(0.0), v = state_with_every_dof_moving(1.0);
  const double h = 1e-6;
  // The tower top (its deflection, slopes and foreshortening), the nacelle, the rotor and a pitched
  // blade's root.
  for (const int frame :
       {s.superstructure().frame_index(tdsim::kTowerTopFrame), s.superstructure().frame_index(tdsim::kNacelleFrame),
        s.superstructure().frame_index(tdsim::kRotorFrame),
        s.superstructure().frame_index(tdsim::blade_root_frame(2))}) {
    const tdsim::FrameMotion m = s.carried_motion(frame, q, v, pitch);
    const tdsim::FrameMotion ahead = s.carried_motion(frame, q + h * v, v, pitch);
    const tdsim::FrameMotion behind = s.carried_motion(frame, q - h * v, v, pitch);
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

/// RK4 on the DOFs in `free` (the others held at 0) without damping, the blades at `pitch`: the
/// largest change of the total energy over `duration`, relative to the energy of the motion
/// (kinetic plus the springs').
double energy_drift(const tdsim::Structure& s, const std::vector<int>& free, Eigen::VectorXd q, Eigen::VectorXd v,
                    double duration, double dt) {
  const auto n = static_cast<Eigen::Index>(free.size());
  tdsim::Jacobian buffer;
  const auto acceleration = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
    Eigen::MatrixXd m;
    Eigen::VectorXd f;
    s.dynamics(qq, vv, m, f, buffer, pitch);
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
    return s.kinetic_energy(qq, vv, pitch) + s.potential_energy(qq, pitch);
  };
  const double e0 = energy(q, v);
  const double scale = s.kinetic_energy(q, v, pitch) + 0.5 * q.dot(s.modal_stiffness() * q);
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

// No damping: released from a tower-top offset and bent blades with the rotor spinning and the
// blades pitched, the turbine's energy stays (the velocity terms do no work, gravity and the springs
// are conservative, the held pitch does no work) — on a fixed base under gravity, and on a platform
// floating free in space, every DOF coupled; over 10 s, as RK4 converges.
TEST(TurbineStructure, EnergyIsConservedWithTheRotorSpinningOnTheSwayingTower) {
  for (const double g : {9.80665, 0.0}) {
    tdsim::Superstructure carried = tdsim::turbine_superstructure(land_turbine(every_dof), 9.80665);
    carried.damping.setZero();
    const tdsim::Structure s(platform(), {}, {}, g, carried);
    const int n = s.dof_count(), first = s.hydro_dof_count();
    std::vector<int> free;
    for (int k = g > 0.0 ? first : 0; k < n; ++k) free.push_back(k);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n);
    q[first] = 0.5;        // TwFADOF1, m
    q[first + 1] = 0.3;    // TwSSDOF1
    q[first + 2] = 0.02;   // TwFADOF2
    q[first + 4] = 0.01;   // YawDOF, rad
    v[first + 5] = 1.2;    // GenDOF, rad/s
    q[first + 7] = 0.8;    // FlapDOF1_1, m
    q[first + 9] = 0.3;    // EdgeDOF_1
    q[first + 13] = -0.5;  // FlapDOF1_3
    if (g == 0.0) v.head<6>() << 0.1, -0.05, 0.02, 0.01, 0.02, -0.01;
    // What drift there is, is RK4's: it falls as dt⁴ or faster.
    const double coarse = energy_drift(s, free, q, v, 10.0, 0.005), fine = energy_drift(s, free, q, v, 10.0, 0.0025);
    EXPECT_LT(coarse, 5e-5) << "g = " << g;
    EXPECT_GT(coarse / fine, 16.0) << "g = " << g << ": " << coarse << " " << fine;
  }
}

// The carried bodies' and members' weight and inertia (what loads the tower base and the blade roots)
// against momentum: the turbine on the OC3 spar free in space, no gravity, every DOF moving and the
// blades pitched, accelerating by M q̈ = Q alone — then the carried parts' inertial wrench is the
// platform's own with the opposite sign (the total momentum and angular momentum stay), the platform's
// from its cog's Jacobian and J̇ q̇ (another route through the structure).
TEST(TurbineStructure, CarriedInertiaBalancesThePlatformsInSpace) {
  tdsim::Superstructure carried = tdsim::turbine_superstructure(land_turbine(every_dof), 9.80665);
  carried.stiffness.setZero();
  carried.damping.setZero();
  const tdsim::Structure s(platform(), {}, {}, 0.0, carried);
  const Eigen::VectorXd q = state_with_every_dof_moving(0.0), v = state_with_every_dof_moving(1.0);
  Eigen::MatrixXd m;
  Eigen::VectorXd f;
  tdsim::Jacobian buffer;
  s.dynamics(q, v, m, f, buffer, pitch);
  const Eigen::VectorXd a = m.llt().solve(f);
  const Eigen::Vector3d point(3.0, -2.0, 40.0);
  const Eigen::Matrix<double, 6, 1> turbine = s.carried_weight_and_inertia(q, v, a, pitch, point);
  const meshes::MassProperties body = *s.substructure().components.front().mass;
  const tdsim::Jacobian j = s.jacobian(0, q, body.cog);
  const Eigen::Matrix<double, 6, 1> bias = s.bias_acceleration(0, q, v, body.cog);
  const Eigen::Vector3d cog = s.position(0, q, body.cog), omega = j.bottomRows<3>() * v;
  const Eigen::Vector3d acceleration = j.topRows<3>() * a + bias.head<3>(),
                        alpha = j.bottomRows<3>() * a + bias.tail<3>();
  const Eigen::Matrix3d r = tdsim::rotation_matrix(q.segment<3>(3));
  const Eigen::Matrix3d inertia = r * body.inertia * r.transpose();
  Eigen::Matrix<double, 6, 1> spar;
  spar.head<3>() = -body.mass * acceleration;
  spar.tail<3>() = (cog - point).cross(spar.head<3>()) - inertia * alpha - omega.cross(inertia * omega);
  EXPECT_LT((turbine.head<3>() + spar.head<3>()).norm(), 1e-9 * spar.head<3>().norm()) << turbine << "\n" << spar;
  EXPECT_LT((turbine.tail<3>() + spar.tail<3>()).norm(), 1e-9 * spar.tail<3>().norm()) << turbine << "\n" << spar;
}

// The tower as a flexible member (its inertia invariants summed once per evaluation) against the
// same points as point-mass bodies, each on a frame of its own composed from the tower base: the
// mass matrix, the velocity and gravity terms, gravity's force and the potential energy at a state
// with every DOF moving agree to round-off.
TEST(TurbineStructure, FlexibleMemberEqualsItsPointsOnFramesOfTheirOwn) {
  const tdsim::Superstructure member = tdsim::turbine_superstructure(land_turbine(every_dof), 9.80665);
  ASSERT_EQ(member.members.size(), 4u);  // the tower and three blades
  tdsim::Superstructure points = member;
  points.members.clear();
  const auto nc = static_cast<Eigen::Index>(member.dofs.size());
  for (const auto& tower : member.members) {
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
  }
  const tdsim::Structure a(platform(), {}, {}, 9.80665, member), b(platform(), {}, {}, 9.80665, points);
  const Eigen::VectorXd q = state_with_every_dof_moving(0.0), v = state_with_every_dof_moving(1.0);
  Eigen::MatrixXd ma, mb;
  Eigen::VectorXd fa, fb;
  tdsim::Jacobian buffer;
  a.dynamics(q, v, ma, fa, buffer, pitch);
  b.dynamics(q, v, mb, fb, buffer, pitch);
  EXPECT_LT((ma - mb).norm(), 1e-12 * mb.norm());
  EXPECT_LT((fa - fb).norm(), 1e-12 * fb.norm());
  EXPECT_LT((a.gravity_force(q, pitch) - b.gravity_force(q, pitch)).norm(), 1e-12 * b.gravity_force(q, pitch).norm());
  EXPECT_NEAR(a.potential_energy(q, pitch), b.potential_energy(q, pitch),
              1e-12 * std::abs(b.potential_energy(q, pitch)));
  EXPECT_DOUBLE_EQ(a.total_mass(), b.total_mass());
}
