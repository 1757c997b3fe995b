// tdsim's WAMIT reader: dimensionalisation (bemgen/README.md, "Outputs": Ā = A/(ρL^k), B̄ = B/(ρωL^k),
// C̄ = C/(ρgL^(k−1)), X̄ = X/(ρgL^m), k = 3 + rotations among i, j, m = 2 + rotation of i), the limits
// PER = −1 / 0, interpolation, errors; and the real WAMIT output of the OC3 spar (../shared/data/oc3).
// SI units throughout.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "helpers.hpp"
#include "meshes/error.hpp"
#include "tdsim/hydro_database.hpp"

namespace {

using std::numbers::pi;

void write(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

// Two modes, heave (translation) and a hinge (rotation), ULEN = 2, two periods, two headings.
constexpr double kRho = 1000.0, kG = 9.81, kL = 2.0;
const std::string kSidecar =
    "ulen: 2\ndensity: 1000\ngravity: 9.81\ndepth: inf\n"
    "modes:\n  - {name: heave, type: translation}\n  - {name: wec_ry, type: rotation}\n"
    "components:\n  - {name: float, volume: 183.0, cob: [20.0, 0.0, -1.18]}\n"
    "static_buoyancy: [1.8e6, -3.6e7]\n";
const std::string kDotOne =
    " -1.0 1 1  3.0\n -1.0 2 2  5.0\n -1.0 1 2  0.5\n -1.0 2 1  0.5\n"
    "  0.0 1 1  2.0\n  0.0 2 2  4.0\n  0.0 1 2  0.25\n  0.0 2 1  0.25\n"
    " 10.0 1 1  2.8 0.1\n 10.0 2 2  4.8 0.2\n 10.0 1 2  0.4 0.05\n 10.0 2 1  0.4 0.05\n"
    "  5.0 1 1  2.4 0.3\n  5.0 2 2  4.4 0.6\n  5.0 1 2  0.3 0.15\n  5.0 2 1  0.3 0.15\n";
const std::string kDotThree =
    " 10.0  0.0 1 1.0 0.0 1.0 0.0\n 10.0  0.0 2 2.0 90.0 0.0 2.0\n"
    " 10.0 90.0 1 3.0 0.0 3.0 0.0\n 10.0 90.0 2 4.0 90.0 0.0 4.0\n"
    "  5.0  0.0 1 5.0 0.0 5.0 0.0\n  5.0  0.0 2 6.0 90.0 0.0 6.0\n"
    "  5.0 90.0 1 7.0 0.0 7.0 0.0\n  5.0 90.0 2 8.0 90.0 0.0 8.0\n";
const std::string kDotHst = "1 1 10.0\n1 2 1.0\n2 1 1.0\n2 2 20.0\n";

std::filesystem::path synthetic(const std::string& name, const std::string& one = kDotOne,
                                const std::string& three = kDotThree, const std::string& hst = kDotHst,
                                const std::string& sidecar = kSidecar) {
  const auto dir = test::scratch_dir("tdsim-" + name);
  write(dir / "db.1", one);
  write(dir / "db.3", three);
  write(dir / "db.hst", hst);
  if (!sidecar.empty()) write(dir / "db.yaml", sidecar);
  return dir / "db";
}

const meshes::Water kWater{std::numeric_limits<double>::infinity(), kRho, kG};

TEST(HydroDatabase, DimensionalisesTranslationsAndRotationsWithUlen) {
  const auto db = tdsim::read_wamit(synthetic("units"), kWater);
  ASSERT_EQ(db.mode_count(), 2);
  EXPECT_TRUE(db.has_sidecar);
  EXPECT_EQ(db.modes[1].name, "wec_ry");
  EXPECT_TRUE(db.modes[1].rotation);
  EXPECT_DOUBLE_EQ(db.ulen, 2.0);
  // ascending ω: PER 10 s first
  ASSERT_EQ(db.omega.size(), 2);
  const double w = 2 * pi / 10.0;
  EXPECT_DOUBLE_EQ(db.omega(0), w);
  EXPECT_DOUBLE_EQ(db.omega(1), 2 * pi / 5.0);
  // k = 3, 4, 5 for heave-heave, heave-hinge, hinge-hinge
  EXPECT_NEAR(db.added_mass[0](0, 0), 2.8 * kRho * std::pow(kL, 3), 1e-9);
  EXPECT_NEAR(db.added_mass[0](0, 1), 0.4 * kRho * std::pow(kL, 4), 1e-9);
  EXPECT_NEAR(db.added_mass[0](1, 1), 4.8 * kRho * std::pow(kL, 5), 1e-9);
  EXPECT_NEAR(db.damping[0](1, 1), 0.2 * kRho * w * std::pow(kL, 5), 1e-9);
  EXPECT_NEAR(db.damping[0](1, 0), 0.05 * kRho * w * std::pow(kL, 4), 1e-9);
  // C: L^(k−1)
  EXPECT_NEAR(db.hydrostatic_stiffness(0, 0), 10.0 * kRho * kG * std::pow(kL, 2), 1e-9);
  EXPECT_NEAR(db.hydrostatic_stiffness(0, 1), 1.0 * kRho * kG * std::pow(kL, 3), 1e-9);
  EXPECT_NEAR(db.hydrostatic_stiffness(1, 1), 20.0 * kRho * kG * std::pow(kL, 4), 1e-9);
  // X: L^2 for a translation, L^3 for a rotation; Re and Im columns
  ASSERT_EQ(db.headings_deg.size(), 2);
  EXPECT_NEAR(db.excitation[0](0, 1).real(), 3.0 * kRho * kG * kL * kL, 1e-9);
  EXPECT_NEAR(db.excitation[0](1, 0).imag(), 2.0 * kRho * kG * std::pow(kL, 3), 1e-9);
  EXPECT_EQ(db.static_buoyancy.size(), 2);
  EXPECT_DOUBLE_EQ(db.static_buoyancy(1), -3.6e7);
  ASSERT_EQ(db.components.size(), 1u);
  EXPECT_DOUBLE_EQ(db.components[0].cob.z(), -1.18);
}

TEST(HydroDatabase, ReadsBothLimits) {
  const auto db = tdsim::read_wamit(synthetic("limits"), kWater);
  ASSERT_TRUE(db.added_mass_zero.has_value());
  EXPECT_NEAR((*db.added_mass_zero)(1, 1), 5.0 * kRho * std::pow(kL, 5), 1e-9);
  EXPECT_FALSE(db.added_mass_infinite_extrapolated);
  EXPECT_NEAR(db.added_mass_infinite(0, 1), 0.25 * kRho * std::pow(kL, 4), 1e-9);
}

TEST(HydroDatabase, InterpolatesInFrequencyAndHeading) {
  const auto db = tdsim::read_wamit(synthetic("interpolation"), kWater);
  const double w0 = db.omega(0), w1 = db.omega(1), mid = 0.75 * w0 + 0.25 * w1;
  EXPECT_NEAR(db.added_mass_at(mid)(0, 0), (0.75 * 2.8 + 0.25 * 2.4) * kRho * 8.0, 1e-9);
  EXPECT_NEAR(db.damping_at(mid)(0, 0), 0.75 * db.damping[0](0, 0) + 0.25 * db.damping[1](0, 0), 1e-9);
  // below the range: from A(0) and from B(0) = 0
  EXPECT_NEAR(db.added_mass_at(0.5 * w0)(0, 0), 0.5 * (3.0 + 2.8) * kRho * 8.0, 1e-9);
  EXPECT_NEAR(db.damping_at(0.5 * w0)(0, 0), 0.5 * db.damping[0](0, 0), 1e-9);
  // above: towards A∞ as (ω_max/ω)²
  EXPECT_NEAR(db.added_mass_at(2 * w1)(0, 0), (2.0 + 0.25 * (2.4 - 2.0)) * kRho * 8.0, 1e-9);
  // heading 30° of [0, 90], halfway in ω: bilinear in (Re, Im)
  const Eigen::VectorXcd x = db.excitation_at(0.5 * (w0 + w1), 30.0);
  EXPECT_NEAR(x(0).real(), 0.5 * ((2 * 1.0 + 3.0) / 3 + (2 * 5.0 + 7.0) / 3) * kRho * kG * 4.0, 1e-6);
  EXPECT_NEAR(x(1).imag(), 0.5 * ((2 * 2.0 + 4.0) / 3 + (2 * 6.0 + 8.0) / 3) * kRho * kG * 8.0, 1e-6);
  EXPECT_THROW(db.excitation_at(w0, 120.0), meshes::InputError);  // [0, 90] does not wrap
}

TEST(HydroDatabase, DampingTailStaysPositiveSemidefinite) {
  // Two coupled modes whose diagonals fall as ω^−3.1 between the last two frequencies while their
  // coupling falls as ω^−1 (a per-entry power law would give it the floor exponent 2): beyond ω_max
  // the coupling would outgrow the diagonals, √(B11 B22) < |B12|, an indefinite B. The tail keeps
  // each diagonal's own slope and gives the coupling the mean of the two.
  tdsim::HydroDatabase db;
  db.modes = {{"surge", false}, {"pitch", true}};
  db.omega = Eigen::Vector2d(0.8, 1.0);
  Eigen::Matrix2d inner, outer;
  inner << 2.0, 1.2, 1.2, 2.0;
  outer << 1.0, 0.95, 0.95, 1.0;  // positive definite: eigenvalues 0.05 and 1.95
  db.damping = {inner, outer};
  const double p = std::log(2.0) / std::log(1.25);
  for (double w : {1.0, 1.5, 3.0, 10.0, 100.0}) {
    const Eigen::MatrixXd b = db.damping_at(w);
    EXPECT_NEAR(b(0, 0), std::pow(1.0 / w, p), 1e-12) << w;
    EXPECT_NEAR(b(0, 1), 0.95 * std::pow(1.0 / w, p), 1e-12) << w;
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(b).eigenvalues()(0), 0.0) << w;
  }
}

TEST(HydroDatabase, HeadingsSpanning360DegreesArePeriodic) {
  const std::string three =
      " 10.0 -180.0 1 1.0 0.0 1.0 0.0\n 10.0 0.0 1 3.0 0.0 3.0 0.0\n 10.0 180.0 1 1.0 0.0 1.0 0.0\n"
      "  5.0 -180.0 1 1.0 0.0 1.0 0.0\n  5.0 0.0 1 3.0 0.0 3.0 0.0\n  5.0 180.0 1 1.0 0.0 1.0 0.0\n";
  const auto db = tdsim::read_wamit(synthetic("periodic", kDotOne, three), kWater);
  const double w = db.omega(0);
  EXPECT_NEAR(std::abs(db.excitation_at(w, 270.0)(0) - db.excitation_at(w, -90.0)(0)), 0.0, 1e-9);
  EXPECT_NEAR(db.excitation_at(w, 450.0)(0).real(), 2.0 * kRho * kG * 4.0, 1e-9);
}

TEST(HydroDatabase, UlenArgumentWithoutSidecarAndAgainstOne) {
  // Six rigid modes (WAMIT's own layout, no sidecar): surge-pitch is k = 4, pitch-pitch k = 5.
  const auto prefix = synthetic("ulen-argument", " 0.0 1 5 2.0\n 0.0 5 5 3.0\n 10.0 1 5 1.5 0.5\n 10.0 5 5 2.5 0.7\n",
                                " 10.0 0.0 5 1.0 0.0 1.0 0.0\n", "5 5 4.0\n6 6 0.0\n", "");
  const auto db = tdsim::read_wamit(prefix, kWater, 3.0);
  ASSERT_EQ(db.mode_count(), 6);
  EXPECT_EQ(db.modes[4].name, "pitch");
  EXPECT_NEAR(db.added_mass_infinite(0, 4), 2.0 * kRho * std::pow(3.0, 4), 1e-9);
  EXPECT_NEAR(db.damping[0](4, 4), 0.7 * kRho * db.omega(0) * std::pow(3.0, 5), 1e-9);
  EXPECT_NEAR(db.hydrostatic_stiffness(4, 4), 4.0 * kRho * kG * std::pow(3.0, 4), 1e-9);
  EXPECT_NEAR(db.excitation[0](4, 0).real(), 1.0 * kRho * kG * std::pow(3.0, 3), 1e-9);
  // With a sidecar, its ULEN (2) is the database's; another argument contradicts it.
  EXPECT_THROW(tdsim::read_wamit(synthetic("ulen-conflict"), kWater, 3.0), meshes::InputError);
  EXPECT_DOUBLE_EQ(tdsim::read_wamit(synthetic("ulen-agree"), kWater, 2.0).ulen, 2.0);
}

std::string error_of(const std::filesystem::path& prefix, const meshes::Water& water = kWater) {
  try {
    tdsim::read_wamit(prefix, water);
  } catch (const meshes::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(HydroDatabase, BadFilesAreOneSentenceNamingFileAndLine) {
  std::string one = kDotOne;
  one.replace(one.find(" 10.0 2 2  4.8 0.2"), 18, " 10.0 2 2  NaN 0.2");
  EXPECT_NE(error_of(synthetic("nan", one)).find("db.1:10: non-finite number 'NaN'"), std::string::npos)
      << error_of(synthetic("nan", one));
  EXPECT_NE(error_of(synthetic("garbled", kDotOne + " 5.0 1 x 2.0 1.0\n")).find("db.1:17: expected 'PER I J A [B]'"),
            std::string::npos);
  EXPECT_NE(error_of(synthetic("beyond", kDotOne, kDotThree + " 5.0 0.0 3 1.0 0.0 1.0 0.0\n"))
                .find("db.3:9: mode index 3 beyond the 2 modes"),
            std::string::npos);
  EXPECT_NE(error_of(synthetic("periods", kDotOne, kDotThree + " 7.0 0.0 1 1.0 0.0 1.0 0.0\n"))
                .find("db.3:9: period 7 s is not among the periods"),
            std::string::npos);
  EXPECT_NE(error_of(synthetic("missing", kDotOne, kDotThree.substr(0, kDotThree.size() / 2)))
                .find("no exciting force at the period 5 s"),
            std::string::npos);
  EXPECT_NE(error_of(synthetic("density"), {std::numeric_limits<double>::infinity(), 1025.0, kG})
                .find("computed with density = 1000 but the water has density = 1025"),
            std::string::npos);
  const auto no_hst = synthetic("no-hst");
  std::filesystem::remove(no_hst.string() + ".hst");
  EXPECT_THROW(tdsim::read_wamit(no_hst, kWater), meshes::IoError);
  EXPECT_NE(error_of(synthetic("no-sidecar", kDotOne, kDotThree, kDotHst, "")).find("6 rigid modes per body"),
            std::string::npos);
}

// WAMIT files as other tools deliver them: NUMHDR = 1 header lines (every WEC-Sim example) are
// skipped; without a .3 the database serves still water and says what needs the forces.
TEST(HydroDatabase, HeaderLinesAreSkippedAndTheDot3IsOptional) {
  const std::string header = " WAMIT Numeric Output -- Filename  db.1  15-Dec-2026\n";
  const auto plain = tdsim::read_wamit(synthetic("no-header"), kWater);
  const auto headed = tdsim::read_wamit(synthetic("header", header + kDotOne, header + kDotThree), kWater);
  EXPECT_EQ(headed.added_mass[1], plain.added_mass[1]);
  EXPECT_EQ(headed.excitation[1], plain.excitation[1]);
  // A text line among the numbers is still an error, naming its line.
  EXPECT_NE(error_of(synthetic("text", kDotOne + " WAMIT\n")).find("db.1:17: expected 'PER I J A [B]'"),
            std::string::npos);
  const auto no_three = synthetic("no-dot-3");
  std::filesystem::remove(no_three.string() + ".3");
  const auto still = tdsim::read_wamit(no_three, kWater);
  EXPECT_FALSE(still.has_excitation());
  EXPECT_EQ(still.added_mass[0], plain.added_mass[0]);
  try {
    still.excitation_at(1.0, 0.0);
    ADD_FAILURE() << "exciting forces from a database without a .3";
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no exciting forces (no"), std::string::npos) << e.what();
  }
  // A heading beyond a span under 360° is named without float noise.
  try {
    plain.excitation_at(1.0, 120.0);
    ADD_FAILURE() << "a heading outside the database";
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wave heading 120 deg is outside the headings 0 .. 90 deg"), std::string::npos)
        << e.what();
  }
}

// A WAMIT .out beside the numeric files (its layout: tests/bemgen/test_wamit_out.cpp) gives ULEN when
// neither the model nor a sidecar does; the model's ULEN, gravity and depth win over it, with a note.
TEST(HydroDatabase, DotOutGivesUlenAndItsDisagreementsAreNoted) {
  const auto prefix = synthetic("dot-out", " 0.0 1 5 2.0\n 0.0 5 5 3.0\n 10.0 1 5 1.5 0.5\n 10.0 5 5 2.5 0.7\n",
                                " 10.0 0.0 5 1.0 0.0 1.0 0.0\n", "5 5 4.0\n6 6 0.0\n", "");
  write(prefix.string() + ".out",
        " WAMIT  Release 7.4\n\n Low-order panel method  (ILOWHI=0)\n\n"
        " Gravity:     9.00000                Length scale:       10.00000\n"
        " Water depth:       150.00000\n\n Total panels:  1200    Waterline panels:   40\n"
        " XBODY =    0.0000 YBODY =    0.0000 ZBODY =    0.0000 PHIBODY =   0.0\n"
        " Volumes (VOLX,VOLY,VOLZ):           800.000      800.000      800.000\n"
        " Center of Buoyancy (Xb,Yb,Zb):      0.000000     0.000000    -4.000000\n");
  const auto from_out = tdsim::read_wamit(prefix, kWater);
  EXPECT_DOUBLE_EQ(from_out.ulen, 10.0);
  EXPECT_NEAR(from_out.hydrostatic_stiffness(4, 4), 4.0 * kRho * kG * 1e4, 1e-6);
  ASSERT_TRUE(from_out.out.has_value());
  ASSERT_EQ(from_out.out->bodies.size(), 1u);
  EXPECT_DOUBLE_EQ(*from_out.out->bodies[0].volume, 800.0);
  const auto mentions = [](const tdsim::HydroDatabase& db, const std::string& words) {
    return std::ranges::any_of(db.notes, [&](const std::string& n) { return n.find(words) != std::string::npos; });
  };
  EXPECT_TRUE(mentions(from_out, "db.out:5: gravity 9 m/s², but the water's 9.81 m/s² is used"));
  EXPECT_TRUE(mentions(from_out, "db.out:6: water depth 150 m, but the substructure's water is inf m deep"));
  const auto given = tdsim::read_wamit(prefix, kWater, 1.0);
  EXPECT_DOUBLE_EQ(given.ulen, 1.0);
  EXPECT_TRUE(mentions(given, "db.out:5: ULEN 10 m, but hydro.ulen = 1 m is used"));
}

// Without PER = 0, A∞ comes from Ogilvie's relation; an irregular-frequency spike in A(ω) at 3 of the
// 60 frequencies — in the upper half, where a mean over it would have moved A∞ by 3/30 of the spike
// — leaves the median at the exact value. B = b ω²/(1+ω²)² and A − A∞ its transform pair (as
// test_radiation's ClosedFormTransformPair: Gradshteyn & Ryzhik 3.723.2, 3.729.1).
TEST(HydroDatabase, InfiniteFrequencyAddedMassWithoutPerZeroIgnoresASpike) {
  const double b = 1000.0, a_inf = 2000.0;
  std::string one;
  for (int k = 60; k >= 1; --k) {
    const double w = 0.1 * k, per = 2 * pi / w;
    double a = a_inf + 0.5 * b * (1 - w * w) / std::pow(1 + w * w, 2);
    if (k >= 50 && k <= 52) a += 0.5 * a_inf;  // the spike, at 5.0–5.2 rad/s
    const double damping = b * w * w / std::pow(1 + w * w, 2);
    one += fmt::format("{:.8E} 3 3 {:.8E} {:.8E}\n", per, a / kRho, damping / (kRho * w));
  }
  const auto db = tdsim::read_wamit(synthetic("spike", one, "", "3 3 1.0\n6 6 0.0\n", ""), kWater);
  EXPECT_TRUE(db.added_mass_infinite_extrapolated);
  EXPECT_NEAR(db.added_mass_infinite(2, 2), a_inf, 2e-3 * a_inf);
}

// Real WAMIT output of the OC3 spar (../shared/data/oc3; ULEN = 1), with OC3's water (ρ = 1025,
// g = 9.80665: HydroDyn/SeaState decks in ../shared/data/oc3/openfast-inputs).
const meshes::Water kSea{320.0, 1025.0, 9.80665};

std::filesystem::path spar() { return test::shared_data() / "oc3" / "Spar"; }

TEST(HydroDatabaseOc3, ReadsTheRealWamitFiles) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data absent";
  const auto db = tdsim::read_wamit(spar(), kSea);
  ASSERT_EQ(db.mode_count(), 6);
  EXPECT_FALSE(db.has_sidecar);
  EXPECT_EQ(db.modes[4].name, "pitch");
  EXPECT_TRUE(db.modes[4].rotation);
  EXPECT_FALSE(db.modes[2].rotation);
  ASSERT_EQ(db.omega.size(), 100);
  EXPECT_EQ(db.headings_deg.size(), 37);
  EXPECT_TRUE(std::isinf(db.depth));
  const double rho = 1025.0, rho_g = 1025.0 * 9.80665;
  // WAMIT output, ../shared/data/oc3: Spar.1 "0.125664E+03 1 1 7.788917E+03 8.205935E-02", "0.628319E+01 1 5
  // -4.710506E+05 -3.165253E+03", "0.000000E+00 5 5 3.701091E+07"; Spar.hst "3 3 3.312247E+01";
  // Spar.3 "0.628319E+01 0.000000E+00 1 ... 1.079915E+01 9.970038E+01".
  const double w0 = 2 * pi / 125.664, w1 = 2 * pi / 6.28319;
  EXPECT_NEAR(db.omega(0), w0, 1e-5);
  EXPECT_NEAR(db.added_mass[0](0, 0), 7.788917e3 * rho, 1e-6);
  EXPECT_NEAR(db.damping[0](0, 0), 8.205935e-2 * rho * db.omega(0), 1e-9);
  const auto k1 = Eigen::Index(std::lround(w1 / 0.05)) - 1;
  EXPECT_NEAR(db.omega(k1), w1, 1e-5);
  EXPECT_NEAR(db.added_mass[k1](0, 4), -4.710506e5 * rho, 1e-3);
  EXPECT_NEAR(db.damping[k1](0, 4), -3.165253e3 * rho * db.omega(k1), 1e-3);
  EXPECT_NEAR(db.added_mass_infinite(4, 4), 3.701091e7 * rho, 1.0);
  EXPECT_FALSE(db.added_mass_infinite_extrapolated);
  EXPECT_NEAR(db.hydrostatic_stiffness(2, 2), 3.312247e1 * rho_g, 1e-6);
  const Eigen::Index heading0 = 18;
  EXPECT_DOUBLE_EQ(db.headings_deg(heading0), 0.0);
  EXPECT_NEAR(db.excitation[k1](0, heading0).real(), 1.079915e1 * rho_g, 1e-6);
  EXPECT_NEAR(db.excitation[k1](0, heading0).imag(), 9.970038e1 * rho_g, 1e-6);
  // A and B symmetric, relative to √(M_ii M_jj) (the scale of entry ij; WAMIT's own asymmetry grows
  // at high frequency: 5 % in B15 at 5 rad/s, so the check covers ω ≤ 3 rad/s)
  for (std::size_t k = 0; k < db.added_mass.size(); ++k) {
    if (db.omega(Eigen::Index(k)) > 3.0) continue;
    for (const auto* m : {&db.added_mass[k], &db.damping[k]}) {
      for (Eigen::Index i = 0; i < 5; ++i) {
        for (Eigen::Index j = 0; j < 5; ++j) {
          EXPECT_LE(std::abs((*m)(i, j) - (*m)(j, i)), 2e-3 * std::sqrt(std::abs((*m)(i, i) * (*m)(j, j))))
              << "ω = " << db.omega(Eigen::Index(k)) << ", " << i + 1 << "," << j + 1;
        }
      }
    }
  }
  // WAMIT's B is positive semidefinite to its printed digits (yaw, B66 ~ 1e-17 of the rest, left out).
  const auto definiteness = db.damping_definiteness();
  EXPECT_GT(definiteness.lowest, -1e-4) << "ω = " << definiteness.omega;
  RecordProperty("damping_scaled_lambda_min", fmt::format("{:.3g}", definiteness.lowest));
}

TEST(HydroDatabaseOc3, ExtrapolatedInfiniteFrequencyAddedMassMatchesPerZero) {
  if (test::shared_data().empty()) GTEST_SKIP() << "../shared/data absent";
  // Spar.1 without its PER = 0 lines: A∞ from Ogilvie's relation must give what WAMIT computed directly.
  const auto dir = test::scratch_dir("tdsim-spar-no-inf");
  std::ifstream in(spar().string() + ".1");
  std::ofstream out(dir / "Spar.1");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  0.000000E+00", 0) != 0) out << line << "\n";
  }
  out.close();
  std::filesystem::copy_file(spar().string() + ".3", dir / "Spar.3");
  std::filesystem::copy_file(spar().string() + ".hst", dir / "Spar.hst");
  const auto extrapolated = tdsim::read_wamit(dir / "Spar", kSea);
  const auto direct = tdsim::read_wamit(spar(), kSea);
  EXPECT_TRUE(extrapolated.added_mass_infinite_extrapolated);
  for (auto [i, j] : {std::pair{0, 0}, {2, 2}, {4, 4}, {0, 4}}) {
    EXPECT_LE(test::relative_error(extrapolated.added_mass_infinite(i, j), direct.added_mass_infinite(i, j)), 5e-4)
        << i + 1 << "," << j + 1 << ": " << extrapolated.added_mass_infinite(i, j) << " vs "
        << direct.added_mass_infinite(i, j);
    RecordProperty(fmt::format("A{}{}_inf_error", i + 1, j + 1),
                   fmt::format("{:.2e}", test::relative_error(extrapolated.added_mass_infinite(i, j),
                                                              direct.added_mass_infinite(i, j))));
  }
}

}  // namespace
