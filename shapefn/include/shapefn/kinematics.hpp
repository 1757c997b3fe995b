// Generalized modes of the WEC joints (DESIGN §4.1, paper §3.1 eqs. 1-4): every relative motion
// of a WEC is one mode; its shape on the WEC's panels is U = e (translation) or U = e × (x − p)
// (rotation about the axis e through p), zero elsewhere. The kinematic map T_c gives the 6 rigid
// DOFs of component c about its reference point as linear functions of the 6 + N_gen DOFs.
// Units: m, rad, kg, kg m².
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "meshes/substructure.hpp"

namespace shapefn {

enum class ModeKind { Translation, Rotation };

struct GeneralizedMode {
  std::string name;  ///< <component>_<dof>, e.g. wec_ry, wec_z
  ModeKind kind = ModeKind::Rotation;
  int component = 1;                                ///< index into Substructure::components
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< joint point, global, m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  ///< unit axis
};

/// The modes of every WEC joint, WEC by WEC, translations before rotations within a joint.
std::vector<GeneralizedMode> joint_modes(const meshes::Substructure& substructure);

/// Reference point of a component's rigid DOFs: the platform's is `reference_point`, a WEC's its `position`.
Eigen::Vector3d component_reference(const meshes::Substructure& substructure, int component);

/// Displacement of the point x of `component` in a unit motion of `mode`.
Eigen::Vector3d mode_shape(const GeneralizedMode& mode, int component, const Eigen::Vector3d& x);

/// T_c, 6 x (6 + N_gen): [translation of the reference point; rotation] of `component`.
Eigen::MatrixXd kinematic_map(const meshes::Substructure& substructure, const std::vector<GeneralizedMode>& modes,
                              int component);

/// Rigid-body mass matrix about `reference` (translation of the reference point, then rotation).
Eigen::Matrix<double, 6, 6> rigid_mass_matrix(const meshes::MassProperties& mass, const Eigen::Vector3d& reference);

/// M_sub = Σ_c T_cᵀ M_c T_c, (6 + N_gen)², about the substructure's reference point; every
/// component needs mass properties.
Eigen::MatrixXd substructure_mass_matrix(const meshes::Substructure& substructure,
                                         const std::vector<GeneralizedMode>& modes);

}  // namespace shapefn
