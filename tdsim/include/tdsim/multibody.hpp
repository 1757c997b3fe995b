// `hydro.approach: multibody` (tdsim/README.md, *Multi-body approach*; paper §3.2): the multi-body
// approach with the joint constraints eliminated by their kinematic map. bemgen's per-component-rigid database holds 6
// rigid modes per component about its own reference point (platform: `reference_point`, a WEC: its
// `position`), all hydrodynamic interactions included. The joints make those 6 N_c rigid DOFs the
// linear functions p = T q of the 6 + N_gen DOFs, T = [T_0; T_1; …] (shapefn's kinematic maps), so
//   A, B, A(0), A∞ → Tᵀ (·) T,   X → Tᵀ X,   F0 → Tᵀ F0,
// exact in the linear range. Hydrostatics do not map as Tᵀ C T alone: the static buoyancy of a
// component acting through its joint's lever arm adds the second-order terms of the exact
// kinematics. The consistent C is the Hessian of the buoyancy potential under shapefn's
// moved_point (the convention of bemgen's exact generalized hydrostatics):
//   C = Σ_c T_cᵀ W_c T_c − K_g(weights ρV_c at the centres of buoyancy) + ½ e_i·(M_p × e_j),
// W_c the waterplane part of component c's classic matrix (its classic C_c minus the ρgV_c terms),
// K_g shapefn's gravity stiffness, and the last term WAMIT's rotation convention for two rotations
// i, j about one point p of one body (the platform's roll/pitch/yaw, a ball or free joint), M_p the
// static buoyancy moment about p of what they move. For rigid motions of the whole body C is the
// classic matrix of the whole body. Units: SI, as hydro_database.hpp.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "meshes/substructure.hpp"
#include "shapefn/kinematics.hpp"
#include "tdsim/hydro_database.hpp"

namespace tdsim {

/// Real WAMIT multi-body output (no sidecar; NBODY bodies of 6 rigid modes, each about its own
/// origin XBODY) as a per-component-rigid database: `bodies` names the substructure component of each
/// WAMIT body in WAMIT's order; the blocks are put in the substructure's order and named, and each
/// component's volume and centre of buoyancy come from the .out when it gives them, else from the
/// substructure's geometry (its static buoyancy ρgV at that centre). InputError when the counts
/// differ, a name is unknown or repeated, or a .out body's origin is not its component's reference
/// point (the platform's reference_point, a WEC's position) with the global axes.
HydroDatabase label_wamit_bodies(const HydroDatabase& wamit, const meshes::Substructure& substructure,
                                 const std::vector<std::string>& bodies);

/// T = [T_0; T_1; …], (6 N_c) × (6 + N_gen).
Eigen::MatrixXd stacked_kinematic_map(const meshes::Substructure& substructure,
                                      const std::vector<shapefn::GeneralizedMode>& modes);

/// The consistent generalized hydrostatic stiffness (above) from a per-component-rigid database.
Eigen::MatrixXd multibody_hydrostatics(const HydroDatabase& multibody, const meshes::Substructure& substructure,
                                       const std::vector<shapefn::GeneralizedMode>& modes);

/// The per-component-rigid database `multibody` on the 6 + N_gen DOFs. InputError when it has no
/// sidecar, when its mode count is not 6 · N_components, or when its modes or components are not
/// the substructure's (names from the sidecar).
HydroDatabase reduce_multibody(const HydroDatabase& multibody, const meshes::Substructure& substructure,
                               const std::vector<shapefn::GeneralizedMode>& modes);

}  // namespace tdsim
