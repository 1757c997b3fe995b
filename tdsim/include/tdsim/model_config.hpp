// The tdsim model file (YAML, tdsim/README.md, *Command line and files*): typed and validated on load — unknown keys are
// errors, paths are relative to the file, every error names file, line and key. Nothing here knows
// the DOF list yet; names are resolved when the system is built (system.hpp). SI units, angles in
// rad except keys ending in _deg.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "meshes/substructure.hpp"
#include "tdsim/hydro/radiation/state_space.hpp"
#include "tdsim/mooring/mooring_system.hpp"
#include "tdsim/turbine/turbine_definition.hpp"
#include "tdsim/wind/kaimal.hpp"

namespace tdsim {

/// A rigid body fixed to the platform (tower, RNA, … until the turbine lands).
struct Attachment {
  std::string name;
  meshes::MassProperties mass;  ///< inertia about its own cog, global axes at rest
};

/// An entry of a matrix given by DOF names: `{surge: 1e5, surge-pitch: -2.8e6}` (the pair is
/// symmetric: both (i, j) and (j, i) get the value).
struct NamedEntry {
  std::string row, column;
  double value = 0.0;
  std::string where;  ///< file:line: key, for the message when a name is unknown
};
/// Either named entries or a full matrix in DOF order.
struct NamedMatrix {
  std::vector<NamedEntry> entries;
  std::optional<Eigen::MatrixXd> full;
  std::string where;
};
/// Structural deformation modes that are not joints (a WAMIT database's generalized modes of a
/// flexible hull, as WEC-Sim's generalized body modes): DOFs with modal mass, stiffness and damping
/// and no rigid-body kinematics. Units per unit modal amplitude (kg, N/m, N s/m when the amplitude is
/// in m, as WAMIT's mode shapes in length units make it).
struct FlexibleModes {
  std::vector<std::string> names;
  Eigen::MatrixXd mass, stiffness, damping;  ///< symmetric, over the flexible modes in their order
  std::string where;
};

struct NamedVector {
  std::vector<NamedEntry> entries;  ///< column unused
};

struct DragMember {
  Eigen::Vector3d top, bottom;  ///< m, at rest, on the platform
  double diameter = 0.0;        ///< m
  double cd = 0.0;
  int strips = 20;
};

struct Hydro {
  std::filesystem::path database;  ///< WAMIT prefix
  enum class Approach { Generalized, Multibody } approach = Approach::Generalized;
  enum class Radiation { StateSpace, Convolution, Constant } radiation = Radiation::StateSpace;
  bool coupling = true;                 ///< false: drop the rigid ↔ generalized hydrodynamic terms
  double constant_omega = 0.0;          ///< rad/s, for radiation: constant (A, B at this frequency)
  double memory_duration = 60.0;        ///< s, cut-off of K(t)
  double state_space_tolerance = 0.02;  ///< relative RMS error of the fitted K(t)
  NamedMatrix additional_damping, additional_stiffness;
  std::vector<DragMember> drag_members;
  std::optional<double> displaced_volume;  ///< m³ (databases without a sidecar)
  std::optional<Eigen::Vector3d> cob;      ///< m
  std::optional<double> ulen;              ///< m, WAMIT's length scale (default: the sidecar's, else 1)
  bool allow_not_dissipative = false;      ///< run on a state-space fit the correction left not dissipative
  double passivity_seconds = StateSpaceOptions{}.passivity_seconds;  ///< wall-clock bound of the correction
  std::vector<std::string> bodies;  ///< multibody WAMIT output: the component of each WAMIT body, in its order
  std::vector<std::string> modes;   ///< generalized WAMIT output: the DOF of each mode 7…, in its order
  std::string where;
};

struct Pto {
  std::string dof;
  double damping = 0.0;            ///< N s/m or N m s/rad
  double stiffness = 0.0;          ///< N/m or N m/rad
  double quadratic_damping = 0.0;  ///< N s²/m² or N m s²/rad²
  double coulomb = 0.0;            ///< friction force (N or N m)
  double coulomb_velocity = 0.01;  ///< smoothing velocity of the friction, m/s or rad/s
  double force_limit = std::numeric_limits<double>::infinity();
  std::string where;
};

struct Mooring {
  enum class Type { Linear, Catenary, Lumped } type = Type::Linear;
  NamedMatrix stiffness;  ///< linear
  NamedVector force;      ///< linear: at zero offset
  MooringSystem system;   ///< catenary and lumped, `repeat` applied
};

struct Waves {
  enum class Type { Still, Regular, Jonswap, PiersonMoskowitz, Elevation } type = Type::Still;
  double height = 0.0, period = 0.0;  ///< regular: crest-to-trough height (m), period (s)
  double hs = 0.0, tp = 0.0, gamma = 3.3;
  double heading_deg = 0.0;
  unsigned seed = 1;
  double omega_min = 0.0, omega_max = 0.0;  ///< spectrum band, rad/s (0: 0.5 and 5 times ω_p); a record's low-pass
  std::filesystem::path file;               ///< elevation: two columns, time (s) and η (m)
  double memory_limit_mb = 2048.0;          ///< the most the sampled wave responses may hold, MB
};

struct Simulation {
  double duration = 0.0, dt = 0.0;
  std::string integrator = "rk4";
  double ramp = 0.0, discard = 0.0;
  /// `start: equilibrium`: run and decay start at the static equilibrium in still water plus the
  /// initial offsets (or decay's), not at the offsets alone (`start: rest`, the default).
  bool start_at_equilibrium = false;
};

struct Output {
  std::filesystem::path file;
  double dt = 0.0;  ///< 0: every step
  bool velocities = false, accelerations = false;
  /// The mooring lines' node positions as VTK polylines, every `line_shapes_dt` s (a multiple of
  /// `dt`; 0: every output time), beside the .out file: `<name>.lines/lines_<k>.vtk` and `<name>.lines.pvd`.
  bool line_shapes = false;
  double line_shapes_dt = 0.0;
};

/// The undisturbed wind the turbine sees (tdsim/wind/wind_field.hpp).
struct Wind {
  enum class Type { Still, Steady, PowerLaw, TurbSim, Kaimal } type = Type::Still;
  double speed = 0.0;             ///< m/s: steady; power-law at the reference height
  double heading_deg = 0.0;       ///< the direction it blows towards, from x counter-clockwise
  double reference_height = 0.0;  ///< m, power-law (default: the hub height)
  double exponent = 0.2;          ///< power-law
  std::filesystem::path file;     ///< turbsim: the .bts file
  KaimalTurbulence kaimal;        ///< kaimal: the field to generate (hub height and duration default to the model's)
  std::filesystem::path save;     ///< kaimal: where to write the generated field as .bts (empty: nowhere)
  std::string where;
};

/// A wind turbine on the platform (tdsim/turbine/turbine.hpp): its definition and how the model uses it.
/// The turbine's DOFs tdsim has, by ElastoDyn's names: the tower's first and second fore-aft and
/// side-side modes (m at the tower top), the nacelle's yaw, the generator's azimuth and the
/// drivetrain's torsion (rad, on the low-speed shaft), and per blade its first and second flapwise
/// and first edgewise modes (m at the tip), each blade's together (one block of DOFs per blade).
inline constexpr std::array<std::string_view, 16> kTurbineDofs = {
    "TwFADOF1",   "TwSSDOF1",  "TwFADOF2",   "TwSSDOF2",   "YawDOF",    "GenDOF",     "DrTrDOF",    "FlapDOF1_1",
    "FlapDOF2_1", "EdgeDOF_1", "FlapDOF1_2", "FlapDOF2_2", "EdgeDOF_2", "FlapDOF1_3", "FlapDOF2_3", "EdgeDOF_3"};

struct TurbineConfig {
  std::shared_ptr<const TurbineDefinition> definition;  ///< empty: no turbine
  enum class Control { Baseline, Oc3Hywind, Discon } control = Control::Baseline;
  BaselineParameters baseline;  ///< baseline: the turbine file's; oc3: the OC3-Hywind gains
  std::filesystem::path discon, discon_infile;
  double nacelle_yaw = 0.0;                   ///< rad, fixed
  std::optional<double> initial_rotor_speed;  ///< rad/s (default: the steady state at the hub's wind)
  std::optional<double> initial_pitch;        ///< rad (idem)
  bool induction_every_stage = false;         ///< solve the BEM at every stage, not once per step
  /// The turbine's DOFs that move, by ElastoDyn's names (tdsim/turbine/turbine_structure.hpp); the
  /// others are held at 0 (GenDOF off: the generator locked).
  std::vector<std::string> dofs{"GenDOF"};
  /// The tower's and the blades' mode shapes: their own beam modes (false) or the file's ElastoDyn
  /// polynomials.
  bool elastodyn_tower_shapes = false, elastodyn_blade_shapes = false;
  std::string where;
};

/// Where the turbine stands: on the floating substructure (its 6 rigid DOFs, its WECs, the sea),
/// or on the ground (`base: fixed`, a land turbine: no sea; the structure keeps the platform's 6
/// DOFs, held at 0, as ElastoDyn's platform DOFs switched off).
enum class Base { Floating, Fixed };

struct ModelConfig {
  std::string name;
  std::filesystem::path file;
  Base base = Base::Floating;
  /// With a fixed base: the ground, one massless component at the origin (the tower's base at z = 0).
  meshes::Substructure substructure;
  double gravity = 9.80665;  ///< m/s², the environment's: the structure's weight and the water's ρg (one value)
  std::vector<Attachment> attachments;
  FlexibleModes flexible_modes;  ///< the model's `structure.flexible_modes`
  Hydro hydro;
  std::vector<Pto> ptos;
  Mooring mooring;
  Waves waves;
  Wind wind;
  TurbineConfig turbine;
  Simulation simulation;
  NamedVector initial;  ///< DOF offsets at t = 0 (m, rad)
  Output output;
  /// Every file the model reads, the model file first (the provenance of a batch run: a case
  /// reruns when one of them changes).
  std::vector<std::filesystem::path> inputs;
};

ModelConfig load_model_config(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});

}  // namespace tdsim
