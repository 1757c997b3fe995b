// The linear terms on their own: f − K q − B q̇, with the OC3 linear mooring's stiffness (Jonkman
// (2010), NREL/TP-500-47535, and the HydroDyn deck in ../shared/data/oc3: surge 41,180 N/m,
// surge–pitch −2.821e6 N/rad, pitch 3.111e8 N m/rad, the pretension 1.607e6 N down) given by DOF
// names, and the additional damping.
#include <gtest/gtest.h>

#include "../meshes/helpers.hpp"
#include "component_harness.hpp"
#include "meshes/error.hpp"
#include "tdsim/components.hpp"
#include "tdsim/linear_terms.hpp"

TEST(LinearTerms, Oc3MooringStiffnessByNameIsSymmetricAndLinear) {
  const tdsim::Structure structure(meshes::load_substructure(test::source_dir() / "examples/oc3/substructure.yaml"),
                                   {});
  tdsim::NamedMatrix named;
  named.entries = {
      {"surge", "surge", 41180.0, "test"}, {"pitch", "pitch", 3.111e8, "test"}, {"surge", "pitch", -2.821e6, "test"}};
  const Eigen::MatrixXd k = tdsim::resolve_matrix(structure, named);
  EXPECT_EQ(k(0, 4), -2.821e6);
  EXPECT_EQ(k(4, 0), -2.821e6);
  Eigen::VectorXd pretension = Eigen::VectorXd::Zero(6);
  pretension[2] = -1.607e6;
  const tdsim::LinearTerms mooring("linear mooring", pretension, k, Eigen::MatrixXd::Zero(6, 6));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6), v = Eigen::VectorXd::Zero(6);
  q[0] = 10.0;  // m
  q[4] = 0.05;  // rad
  v[0] = 1.0;   // no damping in the mooring
  Eigen::VectorXd expected(6);
  expected << -41180.0 * 10.0 + 2.821e6 * 0.05, 0, -1.607e6, 0, 2.821e6 * 10.0 - 3.111e8 * 0.05, 0;
  EXPECT_LT((test::evaluate(mooring, structure, q, v).force - expected).norm(), 1e-12 * expected.norm());
  tdsim::LinearModel m{Eigen::MatrixXd::Zero(6, 6),
                       Eigen::MatrixXd::Zero(6, 6),
                       Eigen::MatrixXd::Zero(6, 6),
                       {},
                       Eigen::VectorXd::Zero(6)};
  mooring.add_linear(0.5, m);
  EXPECT_EQ(m.stiffness, k);
  EXPECT_EQ(m.damping.norm(), 0.0);

  const Eigen::MatrixXd b = Eigen::VectorXd::Constant(6, 1.0e5).asDiagonal();
  const tdsim::LinearTerms damping("additional linear terms", Eigen::VectorXd::Zero(6), Eigen::MatrixXd::Zero(6, 6), b);
  EXPECT_EQ(test::evaluate(damping, structure, q, v).force[0], -1.0e5);
  EXPECT_EQ(test::evaluate(damping, structure, q, v).force[4], 0.0);
}

// A pair given twice, or a DOF that is not one, is refused with its key.
TEST(LinearTerms, NamedMatrixRefusesARepeatedPairAndAnUnknownDof) {
  const tdsim::Structure structure(meshes::load_substructure(test::source_dir() / "examples/oc3/substructure.yaml"),
                                   {});
  tdsim::NamedMatrix twice;
  twice.entries = {{"surge", "pitch", 1.0, "m.yaml:3"}, {"pitch", "surge", 2.0, "m.yaml:4"}};
  EXPECT_THROW(tdsim::resolve_matrix(structure, twice), meshes::InputError);
  tdsim::NamedMatrix unknown;
  unknown.entries = {{"wec_ry", "wec_ry", 1.0, "m.yaml:5"}};
  try {
    tdsim::resolve_matrix(structure, unknown);
    ADD_FAILURE();
  } catch (const meshes::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml:5: unknown DOF 'wec_ry'"), std::string::npos) << e.what();
  }
}
