// MAP++ and MoorDyn (v1, v2) mooring files: the OC3-Hywind decks (../shared/data/oc3/openfast-inputs)
// give the lines of the model file's YAML form, and their catenaries the OC3 pretension 1.607e6 N
// (Jonkman (2010), NREL/TP-500-47535); synthetic files with connect points (crowfoot, clump weight,
// bridle) map every column, and the catenary balances the bridle's connect nodes; every bad input is
// one sentence naming the file and the line. SI units.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>

#include "../meshes/helpers.hpp"
#include "meshes/error.hpp"
#include "tdsim/model_config.hpp"
#include "tdsim/mooring/catenary_mooring.hpp"
#include "tdsim/mooring/mooring_file.hpp"

namespace {

using Kind = tdsim::MooringPoint::Kind;

const std::string oc3_map = "oc3/openfast-inputs/NRELOffshrBsline5MW_OC3Hywind_MAP.dat";
const std::string oc3_moordyn = "oc3/openfast-inputs/NRELOffshrBsline5MW_OC3Hywind_MoorDyn.dat";

// The YAML form of test_catenary_mooring.cpp.
const std::string oc3_catenary =
    "mooring={type: catenary, line_types: {chain: {diameter: 0.09, mass_per_length: 77.7066, ea: 384.243e6, "
    "seabed_friction: 0.001}}, points: [{name: anchor, type: fixed, position: [853.87, 0, -320]}, {name: fair, "
    "type: vessel, position: [5.2, 0, -70]}], lines: [{type: chain, from: anchor, to: fair, length: 902.2}], "
    "repeat: {count: 3, angle_deg: 120}}";

tdsim::ModelConfig oc3_model(const std::string& mooring) {
  const auto model = test::source_dir() / "examples/oc3/regular.yaml";
  return tdsim::load_model_config(model, {"hydro.database=" + (test::shared_data() / "oc3/Spar").string(), mooring});
}

std::filesystem::path written(const std::string& name, const std::string& text) {
  const auto path = test::scratch_dir("mooring-file-" + name) / (name + ".dat");
  std::ofstream(path) << text;
  return path;
}

/// Reading `text` fails with a message that starts with the file and `line` and holds `phrase`.
void expect_refused(const std::string& name, const std::string& text, int line, const std::string& phrase,
                    double depth = 320.0) {
  const auto path = written(name, text);
  try {
    tdsim::read_mooring_file(path, depth);
    ADD_FAILURE() << name << ": no error";
  } catch (const meshes::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(fmt::format("{}:{}: ", path.string(), line), 0), 0u) << name << ": " << message;
    EXPECT_NE(message.find(phrase), std::string::npos) << name << ": " << message;
  }
}

/// The two systems have the same lines: type numbers, end kinds and positions (to 0.01 m), lengths.
void expect_same_lines(const tdsim::MooringSystem& a, const tdsim::MooringSystem& b) {
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    const auto &la = a.lines[i], &lb = b.lines[i];
    EXPECT_DOUBLE_EQ(la.length, lb.length) << i;
    const auto &ta = a.types[static_cast<std::size_t>(la.type)], &tb = b.types[static_cast<std::size_t>(lb.type)];
    EXPECT_DOUBLE_EQ(ta.diameter, tb.diameter) << i;
    EXPECT_DOUBLE_EQ(ta.mass_per_length, tb.mass_per_length) << i;
    EXPECT_DOUBLE_EQ(ta.ea, tb.ea) << i;
    for (const auto& [pa, pb] : {std::pair{la.from, lb.from}, std::pair{la.to, lb.to}}) {
      const auto &ea = a.points[static_cast<std::size_t>(pa)], &eb = b.points[static_cast<std::size_t>(pb)];
      EXPECT_EQ(ea.kind, eb.kind) << i;
      EXPECT_LT((ea.position - eb.position).norm(), 0.01)
          << i << ": " << ea.position.transpose() << " vs " << eb.position.transpose();
    }
  }
}

const std::string v2_crowfoot = R"(--------------------- MoorDyn Input File ------------------------------------
A crowfoot: one chain from the anchor to a free apex, two ropes on to the platform
----------------------- LINE TYPES ------------------------------------------
Name     Diam      MassDen       EA    BA/-zeta    EI    Cd      Ca     CdAx   CaAx
(-)       (m)      (kg/m)        (N)    (N-s/-)    (-)   (-)     (-)    (-)    (-)
chain    0.09      77.7066   384.243E6  -0.8       0.0   1.6     1.0    0.1    0.0
rope     0.05      5.0       1.0E7      2.0E5      0.0   1.2     0.8    0.05   0.1
---------------------- POINTS --------------------------------
ID     Attachment  X        Y         Z      M      V    CdA   CA
(-)     (-)      (m)      (m)      (m)     (kg)  (m^3) (m^2)  (-)
1      Fixed    600.0     0.0    -200.0    0     0      0     0
2      Free     50.0      0.0     -40.0    2000  0.5    1.5   0.8   # the apex
3      Vessel   5.0       3.0     -20.0    0     0      0     0
4      Coupled  5.0      -3.0     -20.0    0     0      0     0
---------------------- LINES --------------------------------------
ID      LineType   AttachA   AttachB  UnstrLen  NumSegs   Outputs
(-)       (-)        (-)       (-)       (m)       (-)      (-)
1         chain      1         2        600.0      30        -
2         rope       2         3        50.0       5         p
3         rope       2         4        50.0       5         -
---------------------- OPTIONS ---------------------------------------
0.002    dtM       - time step
2.0e6    kBot      - bottom stiffness
1.0e5    cBot
1        WaveKin   ! not read by tdsim
2.0      dtIC
30.0     TmaxIC
3.0      CdScaleIC
0.01     threshIC
----------------------- OUTPUTS -----------------------------------------
FAIRTEN2
END
------------------------- need this line --------------------------------------
)";

const std::string v1_clump = R"(--------------------- MoorDyn Input File ------------------------------------
A clump weight between two lengths of chain (MoorDyn-F v1, with its count lines)
FALSE    Echo      - echo the input file data (flag)
----------------------- LINE TYPES ------------------------------------------
1    NTypes    - number of LineTypes
Name     Diam      MassDen       EA    BA/-zeta     Can     Cat    Cdn     Cdt
(-)       (m)      (kg/m)        (N)    (N-s/-)     (-)     (-)    (-)     (-)
main     0.0766    113.35     7.536E8   -0.8       0.8      0.25    2.0    0.4
---------------------- CONNECTION PROPERTIES --------------------------------
3    NConnects - number of connections including anchors and fairleads
Node    Type      X        Y         Z        M        V        FX       FY      FZ     CdA   CA
(-)     (-)      (m)      (m)       (m)      (kg)     (m^3)    (kN)     (kN)    (kN)   (m^2)  (-)
1       Fixed    418.8    725.383   -200.0   0        0        0        0       0      0      0
2       Connect  200.0    346.41    -150.0   5000     1.0      0        0       0      2.0    0.5
3       Vessel   20.434   35.393    -14.0    0        0        0        0       0      0      0
---------------------- LINE PROPERTIES -------------------------------------
2    NLines    - number of line objects
Line     LineType  UnstrLen  NumSegs     NodeAnch  NodeFair  Flags/Outputs
(-)      (-)       (m)       (-)         (-)       (-)       (-)
1        main      450.0     15          1         2         -
2        main      550.0     25          2         3         tp
---------------------- SOLVER OPTIONS ---------------------------------------
0.0005   dtM       - time step to use in mooring integration (s)
3.0e6    kb        - bottom stiffness (Pa/m)
3.0e5    cb        - bottom damping (Pa-s/m)
200      WtrDpth   - water depth (m)
5.0      CdScaleIC - factor by which to scale drag coefficients during dynamic relaxation (-)
------------------------ OUTPUTS --------------------------------------------
FairTen1
END
--------------------- need this line ------------------
)";

const std::string map_bridle = R"(--------------------- LINE DICTIONARY ---------------------------------------
LineType  Diam      MassDenInAir   EA            CB   CIntDamp  Ca   Cdn    Cdt
(-)       (m)       (kg/m)        (N)           (-)   (Pa-s)    (-)  (-)    (-)
steel     0.25      320.0         9800000000   1.0    1.0E8     0.6  1.2    0.05
nylon     0.30      85.0          1.2E8        1.0    -1.0      -1.0 -1.0   -1.0
--------------------- NODE PROPERTIES ---------------------------------------
Node Type       X       Y       Z      M     B     FX    FY    FZ
(-)  (-)       (m)     (m)     (m)    (kg)  (m^3) (N)   (N)   (N)
1    FIX       400     0       depth  0     0      #     #     #
2    CONNECT   #90     #0      #-80   1000  2.0    0     0     0
3    VESSEL    20      20      -10    0     0      #     #     #
4    VESSEL    20      -20     -10    0     0      #     #     #
--------------------- LINE PROPERTIES ---------------------------------------
Line    LineType  UnstrLen    NodeAnch  NodeFair  Flags
(-)      (-)       (m)         (-)       (-)       (-)
1       steel      450        1         2         plot
2       nylon      90         2         3         plot
3       nylon      90         2         4         plot
--------------------- SOLVER OPTIONS ----------------------------------------
Option
(-)
help
 repeat 60
outer_tol 1e-5
repeat 120 240
)";

}  // namespace

TEST(MooringFile, Oc3MapAndMoorDynFilesGiveTheYamlLines) {
  const auto data = test::shared_data();
  if (data.empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto yaml = oc3_model(oc3_catenary).mooring.system;
  const auto map = tdsim::read_mooring_file(data / oc3_map, 320.0);
  const auto moordyn = tdsim::read_mooring_file(data / oc3_moordyn, 320.0);
  expect_same_lines(map, yaml);
  expect_same_lines(moordyn, yaml);

  // Names as the YAML repeat gives them; MAP's C_B; MAP has no segments, MoorDyn 20.
  EXPECT_EQ(map.lines[1].name, "line 1/2");
  EXPECT_EQ(map.points[map.lines[2].from].name, "node 1/3");
  EXPECT_DOUBLE_EQ(map.types[0].seabed_friction, 0.001);
  EXPECT_NEAR(map.types[0].internal_damping, 1e8 * std::numbers::pi * 0.09 * 0.09 / 4.0, 1e-6);
  EXPECT_DOUBLE_EQ(map.types[0].cdn, 0.0);  // MAP's −1: none
  EXPECT_DOUBLE_EQ(map.types[0].cdt, 0.05);
  EXPECT_DOUBLE_EQ(map.types[0].can, 0.6);
  EXPECT_DOUBLE_EQ(map.points[0].position.z(), -320.0);

  // MoorDyn v2: Cd, Ca, CdAx, CaAx and BA/-zeta; its solver options.
  const auto& main = moordyn.types[0];
  EXPECT_EQ(main.name, "main");
  EXPECT_DOUBLE_EQ(main.seabed_friction, 0.0);
  EXPECT_DOUBLE_EQ(main.internal_damping, -0.8);
  EXPECT_DOUBLE_EQ(main.cdn, 1.6);
  EXPECT_DOUBLE_EQ(main.can, 1.0);
  EXPECT_DOUBLE_EQ(main.cdt, 0.1);
  EXPECT_DOUBLE_EQ(main.cat, 0.0);
  for (const auto& l : moordyn.lines) EXPECT_EQ(l.segments, 20);
  EXPECT_DOUBLE_EQ(moordyn.lumped.dt, 0.001);
  EXPECT_DOUBLE_EQ(moordyn.lumped.seabed_stiffness, 3e6);
  EXPECT_DOUBLE_EQ(moordyn.lumped.seabed_damping, 3e5);
  EXPECT_DOUBLE_EQ(moordyn.lumped.settle_check, 1.0);
  EXPECT_DOUBLE_EQ(moordyn.lumped.settle_duration, 60.0);
  EXPECT_DOUBLE_EQ(moordyn.lumped.settle_drag_scale, 4.0);
  EXPECT_DOUBLE_EQ(moordyn.lumped.settle_threshold, 0.001);
}

TEST(MooringFile, Oc3FilesGiveThePretension) {
  const auto data = test::shared_data();
  if (data.empty()) GTEST_SKIP() << "../shared/data is absent";
  const tdsim::Structure structure(meshes::load_substructure(test::source_dir() / "examples/oc3/substructure.yaml"),
                                   {});
  const meshes::Water water{320.0, 1025.0, 9.80665};
  for (const auto& file : {oc3_map, oc3_moordyn}) {
    const tdsim::CatenaryMooring mooring(structure, tdsim::read_mooring_file(data / file, water.depth), water);
    const Eigen::VectorXd f = mooring.force_at(Eigen::VectorXd::Zero(6));
    EXPECT_NEAR(f[2], -1.607e6, 0.002 * 1.607e6) << file;
    EXPECT_LT(std::hypot(f[0], f[1]), 1e-3 * 1.607e6) << file;  // MoorDyn's anchors are rounded to 0.01 m
  }
}

TEST(MooringFile, TheModelFileNamesAMooringFile) {
  const auto data = test::shared_data();
  if (data.empty()) GTEST_SKIP() << "../shared/data is absent";
  const auto file = (data / oc3_moordyn).string();
  const auto m = oc3_model(fmt::format("mooring={{type: lumped, file: {}, solver: {{dt: 0.002}}}}", file));
  EXPECT_EQ(m.mooring.type, tdsim::Mooring::Type::Lumped);
  EXPECT_EQ(m.mooring.system.lines.size(), 3u);
  EXPECT_DOUBLE_EQ(m.mooring.system.lumped.dt, 0.002);              // the model's
  EXPECT_DOUBLE_EQ(m.mooring.system.lumped.settle_duration, 60.0);  // the file's
  // A relative path is relative to the model file.
  const auto dir = test::scratch_dir("mooring-file-model");
  std::ifstream example(test::source_dir() / "examples/oc3/regular.yaml");
  const std::string text(std::istreambuf_iterator<char>(example), {});
  std::ofstream(dir / "model.yaml") << test::replaced(
      text, "substructure: substructure.yaml",
      "substructure: " + (test::source_dir() / "examples/oc3/substructure.yaml").string());
  std::ofstream(dir / "clump.dat") << v1_clump;
  const auto beside = tdsim::load_model_config(dir / "model.yaml", {"hydro.database=" + (data / "oc3/Spar").string(),
                                                                    "mooring={type: catenary, file: clump.dat}"});
  EXPECT_EQ(beside.mooring.system.source, (dir / "clump.dat").string());
  EXPECT_EQ(beside.mooring.system.lines.size(), 2u);
  try {
    oc3_model(fmt::format("mooring={{type: catenary, file: {}, points: []}}", file));
    ADD_FAILURE();
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'points' is given by mooring.file already"), std::string::npos) << e.what();
  }
}

TEST(MooringFile, MoorDynV2CrowfootMapsEveryColumn) {
  const auto m = tdsim::read_mooring_file(written("v2-crowfoot", v2_crowfoot), 200.0);
  ASSERT_EQ(m.types.size(), 2u);
  const auto& rope = m.types[1];
  EXPECT_EQ(rope.name, "rope");
  EXPECT_DOUBLE_EQ(rope.diameter, 0.05);
  EXPECT_DOUBLE_EQ(rope.mass_per_length, 5.0);
  EXPECT_DOUBLE_EQ(rope.ea, 1e7);
  EXPECT_DOUBLE_EQ(rope.internal_damping, 2e5);
  EXPECT_DOUBLE_EQ(rope.cdn, 1.2);
  EXPECT_DOUBLE_EQ(rope.can, 0.8);
  EXPECT_DOUBLE_EQ(rope.cdt, 0.05);
  EXPECT_DOUBLE_EQ(rope.cat, 0.1);
  ASSERT_EQ(m.points.size(), 4u);
  const Kind kinds[] = {Kind::Fixed, Kind::Connect, Kind::Vessel, Kind::Vessel};
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(m.points[i].kind, kinds[i]) << i;
  const auto& apex = m.points[1];
  EXPECT_EQ(apex.name, "point 2");
  EXPECT_EQ(apex.position, Eigen::Vector3d(50.0, 0.0, -40.0));
  EXPECT_DOUBLE_EQ(apex.mass, 2000.0);
  EXPECT_DOUBLE_EQ(apex.volume, 0.5);
  EXPECT_DOUBLE_EQ(apex.cd_area, 1.5);
  EXPECT_DOUBLE_EQ(apex.ca_volume, 0.8 * 0.5);
  ASSERT_EQ(m.lines.size(), 3u);
  EXPECT_EQ(m.lines[2].name, "line 3");
  EXPECT_EQ(m.lines[2].type, 1);
  EXPECT_EQ(m.lines[2].from, 1);
  EXPECT_EQ(m.lines[2].to, 3);
  EXPECT_DOUBLE_EQ(m.lines[0].length, 600.0);
  EXPECT_EQ(m.lines[0].segments, 30);
  EXPECT_EQ(m.lines[1].segments, 5);
  EXPECT_DOUBLE_EQ(m.lumped.dt, 0.002);
  EXPECT_DOUBLE_EQ(m.lumped.seabed_stiffness, 2e6);
  EXPECT_DOUBLE_EQ(m.lumped.seabed_damping, 1e5);
  EXPECT_DOUBLE_EQ(m.lumped.settle_check, 2.0);
  EXPECT_DOUBLE_EQ(m.lumped.settle_duration, 30.0);
  EXPECT_DOUBLE_EQ(m.lumped.settle_drag_scale, 3.0);
  EXPECT_DOUBLE_EQ(m.lumped.settle_threshold, 0.01);
  EXPECT_TRUE(m.lumped.wave_kinematics);  // WaveKin is MoorDyn's own
  // Section names in any case.
  const auto lower_case = test::replaced(test::replaced(v2_crowfoot, "LINE TYPES", "Line Types"), "LINES", "lines");
  EXPECT_EQ(tdsim::read_mooring_file(written("v2-lower-case", lower_case), 200.0).lines.size(), 3u);
}

TEST(MooringFile, MoorDynV1ClumpWeightMapsEveryColumn) {
  const auto m = tdsim::read_mooring_file(written("v1-clump", v1_clump), 200.0);
  ASSERT_EQ(m.types.size(), 1u);
  const auto& main = m.types[0];
  EXPECT_DOUBLE_EQ(main.diameter, 0.0766);
  EXPECT_DOUBLE_EQ(main.mass_per_length, 113.35);
  EXPECT_DOUBLE_EQ(main.ea, 7.536e8);
  EXPECT_DOUBLE_EQ(main.internal_damping, -0.8);
  EXPECT_DOUBLE_EQ(main.can, 0.8);
  EXPECT_DOUBLE_EQ(main.cat, 0.25);
  EXPECT_DOUBLE_EQ(main.cdn, 2.0);
  EXPECT_DOUBLE_EQ(main.cdt, 0.4);
  ASSERT_EQ(m.points.size(), 3u);
  EXPECT_EQ(m.points[0].kind, Kind::Fixed);
  EXPECT_EQ(m.points[2].kind, Kind::Vessel);
  const auto& clump = m.points[1];
  EXPECT_EQ(clump.kind, Kind::Connect);
  EXPECT_EQ(clump.position, Eigen::Vector3d(200.0, 346.41, -150.0));
  EXPECT_DOUBLE_EQ(clump.mass, 5000.0);
  EXPECT_DOUBLE_EQ(clump.volume, 1.0);
  EXPECT_DOUBLE_EQ(clump.cd_area, 2.0);
  EXPECT_DOUBLE_EQ(clump.ca_volume, 0.5);
  ASSERT_EQ(m.lines.size(), 2u);
  EXPECT_EQ(m.lines[1].from, 1);
  EXPECT_EQ(m.lines[1].to, 2);
  EXPECT_DOUBLE_EQ(m.lines[1].length, 550.0);
  EXPECT_EQ(m.lines[1].segments, 25);
  EXPECT_DOUBLE_EQ(m.lumped.dt, 0.0005);
  EXPECT_DOUBLE_EQ(m.lumped.settle_drag_scale, 5.0);
  EXPECT_DOUBLE_EQ(m.lumped.settle_duration, tdsim::LumpedOptions{}.settle_duration);  // not given
}

TEST(MooringFile, MapBridleWithAConnectNodeIsRepeatedClockwise) {
  const auto m = tdsim::read_mooring_file(written("map-bridle", map_bridle), 350.0);
  ASSERT_EQ(m.types.size(), 2u);
  EXPECT_DOUBLE_EQ(m.types[0].seabed_friction, 1.0);
  EXPECT_DOUBLE_EQ(m.types[0].internal_damping, 1e8 * std::numbers::pi * 0.25 * 0.25 / 4.0);
  EXPECT_DOUBLE_EQ(m.types[0].cdn, 1.2);
  EXPECT_DOUBLE_EQ(m.types[1].internal_damping, 0.0);
  EXPECT_DOUBLE_EQ(m.types[1].can, 0.0);
  // Four nodes and three lines, turned by 120° and 240° clockwise (" repeat 60" is a comment).
  ASSERT_EQ(m.points.size(), 12u);
  ASSERT_EQ(m.lines.size(), 9u);
  const auto& connect = m.points[1];
  EXPECT_EQ(connect.kind, Kind::Connect);
  EXPECT_EQ(connect.position, Eigen::Vector3d(90.0, 0.0, -80.0));
  EXPECT_DOUBLE_EQ(connect.mass, 1000.0);
  EXPECT_DOUBLE_EQ(connect.volume, 2.0);
  const auto& anchor2 = m.points[4];
  EXPECT_EQ(anchor2.name, "node 1/2");
  EXPECT_LT((anchor2.position - Eigen::Vector3d(-200.0, -400.0 * std::sqrt(3.0) / 2.0, -350.0)).norm(), 1e-9);
  const auto& connect3 = m.points[9];
  EXPECT_EQ(connect3.name, "node 2/3");
  EXPECT_LT((connect3.position - Eigen::Vector3d(-45.0, 90.0 * std::sqrt(3.0) / 2.0, -80.0)).norm(), 1e-9);
  EXPECT_EQ(m.lines[4].name, "line 2/2");
  EXPECT_EQ(m.lines[4].from, 5);
  EXPECT_EQ(m.lines[4].to, 6);
  EXPECT_EQ(m.lines[4].segments, tdsim::MooringLine{}.segments);
}

TEST(MooringFile, BadInputsNameTheFileAndTheLine) {
  // Missing sections: where the file ends.
  expect_refused("no-lines-map", map_bridle.substr(0, map_bridle.find("--------------------- LINE PROPERTIES")), 12,
                 "the file ends without a LINES (MoorDyn v2) or LINE PROPERTIES (v1, MAP++) section");
  expect_refused("no-lines-v2", test::replaced(v2_crowfoot, "- LINES -", "- CABLES -"), 33, "without a LINES");
  expect_refused("no-types", test::replaced(v2_crowfoot, "LINE TYPES", "LINE KINDS"), 33, "without a LINE TYPES");
  // Rows.
  expect_refused("unknown-type", test::replaced(v2_crowfoot, "2         rope", "2         wire"), 19,
                 "unknown line type 'wire'");
  expect_refused("unknown-point", test::replaced(v2_crowfoot, "rope       2         4", "rope       2         7"), 20,
                 "unknown point ID '7'");
  expect_refused("non-numeric", test::replaced(v2_crowfoot, "5.0       1.0E7", "five      1.0E7"), 7,
                 "expected a number for MassDen, got 'five'");
  expect_refused("few-columns", test::replaced(v2_crowfoot, "-20.0    0     0      0     0", "-20.0    0     0      0"),
                 13, "expected 9 columns (ID Attachment X Y Z M V CdA CA), got 8");
  expect_refused("negative-length", test::replaced(v2_crowfoot, "50.0       5         p", "-1.5       5         p"), 19,
                 "expected an unstretched length UnstrLen > 0 m, got -1.5");
  expect_refused("negative-ea", test::replaced(v1_clump, "7.536E8", "-7.536E8"), 8, "expected EA > 0 N, got -");
  expect_refused("zero-segments", test::replaced(v1_clump, "550.0     25", "550.0     0 "), 21,
                 "expected a whole number of segments (NumSegs) from 1 to 1000, got 0");
  expect_refused("unknown-attachment", test::replaced(v2_crowfoot, "Coupled", "Floating"), 14,
                 "unknown attachment type 'Floating' (expected Fixed, Vessel or Connect)");
  expect_refused("body", test::replaced(v2_crowfoot, "Coupled", "Body1  "), 14, "needs MoorDyn's bodies");
  expect_refused("map-node-type", test::replaced(map_bridle, "CONNECT", "FLOAT  "), 10, "unknown node type 'FLOAT'");
  expect_refused("map-force", test::replaced(map_bridle, "2.0    0     0     0", "2.0    0     0     -5e3"), 10,
                 "tdsim applies no external force to a connect point");
  expect_refused("map-depth", map_bridle, 9, "Z = depth needs a seabed", std::numeric_limits<double>::infinity());
  // Sections and options.
  expect_refused("rods", test::replaced(v2_crowfoot, "- POINTS -", "- RODS -"), 8, "tdsim cannot model MoorDyn's RODS");
  expect_refused("v1-row-in-v2", test::replaced(v2_crowfoot, "0.0   1.2", "1.2"), 7,
                 "a v1 row (9 columns) in a file whose POINTS section is v2");
  expect_refused("bad-option", test::replaced(v2_crowfoot, "2.0e6    kBot", "2.0e6x   kBot"), 23,
                 "expected a number >= 0 for kBot, got '2.0e6x'");
  expect_refused("zero-dt", test::replaced(v2_crowfoot, "0.002    dtM", "0        dtM"), 22,
                 "expected a number > 0 for dtM, got '0'");
  expect_refused("bad-repeat", test::replaced(map_bridle, "repeat 120 240", "repeat 120 deg"), 25,
                 "expected a number for the REPEAT angle, got 'deg'");
  // Then the checks of the YAML form, with the file's line.
  expect_refused("anchor-below-seabed", v2_crowfoot, 11, "point 'point 1' is below the seabed", 150.0);
}

TEST(MooringFile, TheCatenaryBalancesAFilesConnectPoints) {
  const tdsim::Structure structure(meshes::load_substructure(test::source_dir() / "examples/oc3/substructure.yaml"),
                                   {});
  const meshes::Water water{350.0, 1025.0, 9.80665};
  const tdsim::CatenaryMooring mooring(structure, tdsim::read_mooring_file(written("map-bridle", map_bridle), 350.0),
                                       water);
  const Eigen::VectorXd f = mooring.force_at(Eigen::VectorXd::Zero(6));
  EXPECT_LT(f.head<2>().norm(), 1e-6 * std::abs(f[2]));  // three bridles at 120°
  EXPECT_LT(f[2], 0.0);
  const auto lines = mooring.report(Eigen::VectorXd::Zero(6));
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_NEAR(lines[1].fairlead_tension, lines[2].fairlead_tension, 1e-6 * lines[1].fairlead_tension);  // ±y legs
  for (std::size_t i = 3; i < 9; ++i)
    EXPECT_NEAR(lines[i].fairlead_tension, lines[i % 3].fairlead_tension, 1e-6 * lines[i % 3].fairlead_tension) << i;
}
