// AeroDyn v15 readers on the NREL 5 MW files of the OpenFAST r-test decks (../shared/data), the
// committed rotor YAML against them (the conversion by scripts/convert_aerodyn.py), and bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

#include "helpers.hpp"
#include "meshes/error.hpp"
#include "tdsim/aero/aerodyn_files.hpp"
#include "tdsim/aero/rotor.hpp"

namespace {

using namespace tdsim::aero;
constexpr double deg = std::numbers::pi / 180.0;

std::filesystem::path nrel5mw() { return test::shared_data() / "nrel5mw"; }

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = test::scratch_dir("aerodyn-" + name) / name;
  std::ofstream(path) << text;
  return path;
}

/// The message of the InputError `read` throws (empty when it throws none).
template <class F>
std::string input_error(F&& read) {
  try {
    read();
  } catch (const meshes::InputError& e) {
    return e.what();
  }
  return {};
}

#define SKIP_WITHOUT_DATA()                                                          \
  if (test::shared_data().empty() || !std::filesystem::exists(nrel5mw())) {          \
    GTEST_SKIP() << "the NREL 5 MW AeroDyn files are not in ../shared/data/nrel5mw"; \
  }

// Jonkman et al. 2009 (NREL/TP-500-38060), table 2-1 and the r-test blade file: 19 nodes from the
// root to 61.5 m (= TipRad 63 − HubRad 1.5; the file's last node is at 61.4999 m).
TEST(AeroDynFiles, NrelBladeFile) {
  SKIP_WITHOUT_DATA();
  const auto nodes = read_aerodyn_blade(nrel5mw() / "NRELOffshrBsline5MW_AeroDyn_blade.dat", 61.5);
  ASSERT_EQ(nodes.size(), 19u);
  EXPECT_EQ(nodes.front().span, 0.0);
  EXPECT_NEAR(nodes.back().span, 61.5, 1e-3);
  EXPECT_DOUBLE_EQ(nodes.front().twist, 13.308 * deg);
  EXPECT_DOUBLE_EQ(nodes.front().chord, 3.542);
  EXPECT_DOUBLE_EQ(nodes[5].span, 14.35);
  EXPECT_DOUBLE_EQ(nodes[5].chord, 4.652);
  EXPECT_DOUBLE_EQ(nodes[5].twist, 11.48 * deg);
  EXPECT_DOUBLE_EQ(nodes[2].sweep_offset, -1.0501421e-01);
  const std::vector<int> ids = {1, 1, 1, 2, 3, 4, 4, 5, 6, 6, 7, 7, 8, 8, 8, 8, 8, 8, 8};
  for (std::size_t k = 0; k < nodes.size(); ++k) EXPECT_EQ(nodes[k].airfoil_id, ids[k]) << k;
}

TEST(AeroDynFiles, Du40PolarFirstRows) {
  SKIP_WITHOUT_DATA();
  const Airfoil du40 = read_aerodyn_airfoil(nrel5mw() / "Airfoils" / "DU40_A17.dat");
  EXPECT_EQ(du40.name, "DU40_A17");
  ASSERT_EQ(du40.tables.size(), 1u);
  const PolarTable& t = du40.tables[0];
  EXPECT_DOUBLE_EQ(t.reynolds, 0.75e6);
  EXPECT_TRUE(t.has_cm);
  ASSERT_EQ(t.alpha.size(), 136u);
  EXPECT_DOUBLE_EQ(t.alpha[0], -180.0 * deg);
  EXPECT_DOUBLE_EQ(t.cd[0], 0.0602);
  EXPECT_DOUBLE_EQ(t.alpha[1], -175.0 * deg);
  EXPECT_DOUBLE_EQ(t.cl[1], 0.218);
  EXPECT_DOUBLE_EQ(t.cd[1], 0.0699);
  EXPECT_DOUBLE_EQ(t.cm[1], 0.0934);
  EXPECT_DOUBLE_EQ(t.alpha.back(), 180.0 * deg);
}

TEST(AeroDynFiles, EveryNrelAirfoil) {
  SKIP_WITHOUT_DATA();
  for (const char* name :
       {"Cylinder1", "Cylinder2", "DU40_A17", "DU35_A17", "DU30_A17", "DU25_A17", "DU21_A17", "NACA64_A17"}) {
    const Airfoil a = read_aerodyn_airfoil(nrel5mw() / "Airfoils" / (std::string(name) + ".dat"));
    ASSERT_EQ(a.tables.size(), 1u) << name;
    EXPECT_NEAR(a.tables[0].alpha.front(), -std::numbers::pi, 1e-12) << name;
    EXPECT_NEAR(a.tables[0].alpha.back(), std::numbers::pi, 1e-12) << name;
  }
  const Airfoil cylinder = read_aerodyn_airfoil(nrel5mw() / "Airfoils" / "Cylinder1.dat");
  EXPECT_EQ(cylinder.tables[0].alpha.size(), 3u);
  EXPECT_DOUBLE_EQ(cylinder.tables[0].cd[1], 0.5);
}

// The committed YAML is what the readers give for the same files (so the conversion is checked),
// and the rotor geometry is the OC3 Hywind ElastoDyn deck's.
TEST(AeroDynFiles, CommittedTurbineYamlMatchesTheAeroDynFiles) {
  SKIP_WITHOUT_DATA();
  const Rotor rotor = read_rotor_file(test::source_dir() / "examples" / "nrel5mw" / "turbine.yaml");
  EXPECT_EQ(rotor.blade_count, 3);
  EXPECT_DOUBLE_EQ(rotor.tip_radius, 63.0);
  EXPECT_DOUBLE_EQ(rotor.hub_radius, 1.5);
  EXPECT_DOUBLE_EQ(rotor.precone, -2.5 * deg);
  EXPECT_DOUBLE_EQ(rotor.shaft_tilt, -5.0 * deg);
  EXPECT_DOUBLE_EQ(rotor.overhang, -5.0191);
  EXPECT_NEAR(rotor.hub_height, 90.0, 1e-3);  // Jonkman 2009, table 1-1
  EXPECT_DOUBLE_EQ(rotor.air_density, 1.225);

  // AFNames order of NRELOffshrBsline5MW_OC3Hywind_AeroDyn.dat.
  const std::vector<std::string> names = {"Cylinder1", "Cylinder2", "DU40_A17", "DU35_A17",
                                          "DU30_A17",  "DU25_A17",  "DU21_A17", "NACA64_A17"};
  ASSERT_EQ(rotor.airfoils.size(), names.size());
  for (std::size_t a = 0; a < names.size(); ++a) {
    const Airfoil file = read_aerodyn_airfoil(nrel5mw() / "Airfoils" / (names[a] + ".dat"));
    const Airfoil& yaml = rotor.airfoils[a];
    EXPECT_EQ(yaml.name, names[a]);
    ASSERT_EQ(yaml.tables.size(), file.tables.size());
    for (std::size_t t = 0; t < file.tables.size(); ++t) {
      EXPECT_EQ(yaml.tables[t].reynolds, file.tables[t].reynolds);
      EXPECT_EQ(yaml.tables[t].alpha, file.tables[t].alpha) << names[a];
      EXPECT_EQ(yaml.tables[t].cl, file.tables[t].cl) << names[a];
      EXPECT_EQ(yaml.tables[t].cd, file.tables[t].cd) << names[a];
      EXPECT_EQ(yaml.tables[t].cm, file.tables[t].cm) << names[a];
    }
  }
  const auto nodes = read_aerodyn_blade(nrel5mw() / "NRELOffshrBsline5MW_AeroDyn_blade.dat", 61.5);
  ASSERT_EQ(rotor.nodes.size(), nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    EXPECT_EQ(rotor.nodes[k].span, nodes[k].span);
    EXPECT_EQ(rotor.nodes[k].chord, nodes[k].chord);
    EXPECT_EQ(rotor.nodes[k].twist, nodes[k].twist);
    EXPECT_EQ(rotor.nodes[k].airfoil, static_cast<std::size_t>(nodes[k].airfoil_id - 1));
  }
}

// --- bad input: one sentence naming the file and the line -----------------------------------------

std::string polar_text() {
  return "! polar\n"
         "\"DEFAULT\" InterpOrd ! linear\n"
         "1 NonDimArea\n"
         "0 NumCoords\n"
         "1 NumTabs\n"
         "0.75 Re\n"
         "0 UserProp\n"
         "False InclUAdata\n"
         "3 NumAlf\n"
         "-180 0.0 0.5 0.0\n"
         "0 0.1 0.01 0.0\n"
         "180 0.0 0.5 0.0\n";
}

TEST(AeroDynFiles, GoodSmallPolarWithoutCm) {
  const std::string rows = "-180 0.0 0.5 0.0\n0 0.1 0.01 0.0\n180 0.0 0.5 0.0\n";
  const Airfoil a = read_aerodyn_airfoil(
      write("no_cm.dat", test::replaced(polar_text(), rows, "-180 0 0.5\n0 0.1 0.01\n180 0 0.5\n")));
  EXPECT_FALSE(a.tables[0].has_cm);
  EXPECT_DOUBLE_EQ(a.tables[0].cl[1], 0.1);
  EXPECT_EQ(a.tables[0].cm, std::vector<double>(3, 0.0));
}

TEST(AeroDynFiles, PolarAlphaNotIncreasing) {
  const auto path = write("alpha.dat", test::replaced(polar_text(), "0 0.1 0.01 0.0", "-190 0.1 0.01 0.0"));
  const std::string message = input_error([&] { read_aerodyn_airfoil(path); });
  EXPECT_NE(message.find("alpha.dat:11:"), std::string::npos) << message;
  EXPECT_NE(message.find("alpha increasing"), std::string::npos) << message;
}

TEST(AeroDynFiles, PolarMissingKey) {
  const auto path = write("key.dat", test::replaced(polar_text(), "1 NumTabs\n", ""));
  const std::string message = input_error([&] { read_aerodyn_airfoil(path); });
  EXPECT_NE(message.find("key.dat:5:"), std::string::npos) << message;
  EXPECT_NE(message.find("NumTabs"), std::string::npos) << message;
}

TEST(AeroDynFiles, PolarTooFewColumns) {
  const auto path = write("columns.dat", test::replaced(polar_text(), "0 0.1 0.01 0.0", "0 0.1"));
  const std::string message = input_error([&] { read_aerodyn_airfoil(path); });
  EXPECT_NE(message.find("columns.dat:11:"), std::string::npos) << message;
  EXPECT_NE(message.find("columns"), std::string::npos) << message;
}

TEST(AeroDynFiles, PolarNumAlfNotMatchingRows) {
  const auto fewer = write("fewer.dat", test::replaced(polar_text(), "3 NumAlf", "4 NumAlf"));
  const std::string too_few = input_error([&] { read_aerodyn_airfoil(fewer); });
  EXPECT_NE(too_few.find("fewer.dat:12:"), std::string::npos) << too_few;
  EXPECT_NE(too_few.find("NumAlf (line 9) says 4 rows"), std::string::npos) << too_few;
  const auto more = write("more.dat", test::replaced(polar_text(), "3 NumAlf", "2 NumAlf"));
  const std::string too_many = input_error([&] { read_aerodyn_airfoil(more); });
  EXPECT_NE(too_many.find("more.dat:12:"), std::string::npos) << too_many;
  EXPECT_NE(too_many.find("more rows follow"), std::string::npos) << too_many;
}

std::string blade_text() {
  return "------- AERODYN v15.00.* BLADE DEFINITION INPUT FILE -------\n"
         "test blade\n"
         "====== Blade Properties ======\n"
         "3 NumBlNds - Number of blade nodes\n"
         "BlSpn BlCrvAC BlSwpAC BlCrvAng BlTwist BlChord BlAFID\n"
         "(m) (m) (m) (deg) (deg) (m) (-)\n"
         "0.0 0 0 0 10.0 3.0 1\n"
         "20.0 0 0 0 5.0 2.0 2\n"
         "40.0 0 0 0 0.0 1.0 2\n";
}

TEST(AeroDynFiles, BladeSpansNotIncreasing) {
  const auto path = write("spans.dat", test::replaced(blade_text(), "40.0 0 0", "15.0 0 0"));
  const std::string message = input_error([&] { read_aerodyn_blade(path); });
  EXPECT_NE(message.find("spans.dat:9:"), std::string::npos) << message;
  EXPECT_NE(message.find("BlSpn increasing"), std::string::npos) << message;
}

TEST(AeroDynFiles, BladeSpanBeyondTheTip) {
  const auto path = write("tip.dat", blade_text());
  EXPECT_EQ(read_aerodyn_blade(path, 40.0).size(), 3u);
  const std::string message = input_error([&] { read_aerodyn_blade(path, 35.0); });
  EXPECT_NE(message.find("tip.dat:9:"), std::string::npos) << message;
  EXPECT_NE(message.find("beyond the tip"), std::string::npos) << message;
}

TEST(AeroDynFiles, BladeTooFewRowsOrColumns) {
  const auto rows = write("rows.dat", test::replaced(blade_text(), "3 NumBlNds", "4 NumBlNds"));
  const std::string few_rows = input_error([&] { read_aerodyn_blade(rows); });
  EXPECT_NE(few_rows.find("rows.dat:9:"), std::string::npos) << few_rows;
  EXPECT_NE(few_rows.find("NumBlNds says 4 nodes"), std::string::npos) << few_rows;
  const auto columns = write("bcolumns.dat", test::replaced(blade_text(), "5.0 2.0 2", "5.0 2.0"));
  const std::string few_columns = input_error([&] { read_aerodyn_blade(columns); });
  EXPECT_NE(few_columns.find("bcolumns.dat:8:"), std::string::npos) << few_columns;
  EXPECT_NE(few_columns.find("expected 7 columns"), std::string::npos) << few_columns;
}

std::string rotor_yaml() {
  return "rotor:\n"
         "  blades: 3\n"
         "  hub_radius: 1.0\n"
         "  tip_radius: 41.0\n"
         "  hub_height: 80.0\n"
         "  air_density: 1.225\n"
         "  kinematic_viscosity: 1.464e-5\n"
         "  nodes:\n"
         "    - {span: 0.0, chord: 3.0, twist_deg: 10.0, airfoil: flat}\n"
         "    - {span: 40.0, chord: 1.0, twist_deg: 0.0, airfoil: flat}\n"
         "  airfoils:\n"
         "    - name: flat\n"
         "      tables:\n"
         "        - reynolds: 1.0e6\n"
         "          polar:\n"
         "            - [-180.0, 0.0, 0.5, 0.0]\n"
         "            - [180.0, 0.0, 0.5, 0.0]\n";
}

TEST(AeroDynFiles, RotorYamlBadInput) {
  EXPECT_EQ(read_rotor_file(write("good.yaml", rotor_yaml())).nodes.size(), 2u);
  const std::string unknown = input_error([&] {
    read_rotor_file(write("unknown.yaml", test::replaced(rotor_yaml(), "airfoil: flat}\n    - {span: 40",
                                                         "airfoil: round}\n    - {span: 40")));
  });
  EXPECT_NE(unknown.find("unknown.yaml:9:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("no airfoil named \"round\""), std::string::npos) << unknown;
  const std::string beyond = input_error(
      [&] { read_rotor_file(write("beyond.yaml", test::replaced(rotor_yaml(), "span: 40.0", "span: 41.0"))); });
  EXPECT_NE(beyond.find("beyond.yaml:10:"), std::string::npos) << beyond;
  EXPECT_NE(beyond.find("within the blade"), std::string::npos) << beyond;
  const std::string alpha = input_error(
      [&] { read_rotor_file(write("alpha.yaml", test::replaced(rotor_yaml(), "[180.0, 0.0", "[-190.0, 0.0"))); });
  EXPECT_NE(alpha.find("alpha.yaml:17:"), std::string::npos) << alpha;
  EXPECT_NE(alpha.find("alpha_deg increasing"), std::string::npos) << alpha;
}

}  // namespace
