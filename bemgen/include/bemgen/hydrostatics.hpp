// Hydrostatics of any set of modes (DESIGN §4.2). Units: SI (N/m, N, N m/rad).
//
// Newman (1994), with n into the body: C_ij = ρg ∬ (U_j·n)(w_i + z ∇·U_i) dS, w_i = U_i·e_z.
// For modes that are rigid motions (∇·U = 0, every mode here) it reduces, for the 6 rigid modes,
// exactly to the classic matrix (waterplane area and moments, V z_B; C46 = −ρgV x_B,
// C56 = −ρgV y_B, C64 = C65 = 0, as WAMIT writes it, buoyancy only). Static buoyancy generalized
// force (n out of the body): F0_j = ρg ∬ z (U_j·n) dS, +ρgV for heave.
#pragma once

#include <Eigen/Core>

#include "bemgen/solver.hpp"
#include "meshes/hydrostatics.hpp"

namespace bemgen {

Eigen::MatrixXd newman_hydrostatics(const BemBody& body, double density, double gravity);

/// The classic rigid-body matrix about `reference` (moments about the reference point moving with
/// the body, as WAMIT writes it; buoyancy only) from the mesh's exact hydrostatics.
Eigen::Matrix<double, 6, 6> rigid_hydrostatics(const meshes::Hydrostatics& h, const Eigen::Vector3d& reference,
                                               double density, double gravity);

/// The database's C: the classic matrix on the rigid blocks of every body (modes whose component is
/// "all", or the 6 rigid modes of one component), Newman's formula wherever a generalized mode is
/// involved (WAMIT's convention for generalized modes), zero between distinct bodies.
/// `newman` is newman_hydrostatics(body, ...), computed once by the caller.
Eigen::MatrixXd database_hydrostatics(const BemBody& body, const meshes::PanelMesh& whole,
                                      const meshes::Substructure& substructure, const Eigen::MatrixXd& newman);
Eigen::VectorXd static_buoyancy(const BemBody& body, double density, double gravity);

}  // namespace bemgen
