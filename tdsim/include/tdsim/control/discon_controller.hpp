// An external turbine controller behind the Controller interface: a shared library with the
// Bladed-style DISCON entry point (Bladed User Manual, Appendices A and B; the legacy avrSWAP
// interface of OpenFAST's ServoDyn, modules/servodyn/src/BladedInterface.f90), such as ROSCO or the
// NREL 5 MW DISCON. The library is loaded from a private copy, so that two controllers on one
// library do not share its globals (tdsim/src/control/README.md). Units: s, rad, rad/s, N m, W, m/s.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "tdsim/control/controller.hpp"

namespace tdsim {

/// How to load and feed a DISCON library. The records named in the comments are avrSWAP's
/// (1-based), filled as ServoDyn's Fill_avrSWAP fills them; the defaults are those of the NREL 5 MW
/// ServoDyn files.
struct DisconSettings {
  std::string library;      ///< path of the shared library (.so)
  std::string input_file;   ///< accINFILE, the library's own parameter file (DISCON.IN); may be empty
  std::string output_name;  ///< avcOUTNAME, the simulation's root name (ROSCO names its .dbg files after it)
  std::string name = "discon";
  /// s, ServoDyn's DLL_DT: the library is called once every sample_time (held in between) and
  /// record 3 says so; 0 calls it at every accepted step, record 3 then being the step. The
  /// library keeps its own sampling on top of this (DISCON.f90's VS_DT, PC_DT).
  double sample_time = 0.0;
  bool individual_pitch = false;  ///< record 28: 1 reads blade pitch demands from 42–44, 0 reads 45 for all
  int blades = 3;                 ///< record 61
  /// Load a private copy of the library (copied into the temporary directory, removed at
  /// destruction), so that its globals (Fortran SAVE) are this controller's own. Off, every
  /// controller on the same path in the process shares one loaded library.
  bool private_copy = true;
  double pitch_set_point = 0.0;               ///< rad, record 5 (Ptch_SetPnt)
  double min_pitch = 0.0;                     ///< rad, record 6 (Ptch_Min)
  double max_pitch = std::numbers::pi / 2.0;  ///< rad, record 7 (Ptch_Max)
  double min_pitch_rate = -0.1396263;         ///< rad/s, record 8 (PtchRate_Min, −8°/s)
  double max_pitch_rate = 0.1396263;          ///< rad/s, record 9 (PtchRate_Max, 8°/s)
  double demanded_power = 0.0;                ///< W, record 13 (GenPwr_Dem)
  double optimal_mode_gain = 0.0;             ///< N m/(rad/s)², record 16 (Gain_OM)
  double min_optimal_mode_speed = 0.0;        ///< rad/s, record 17 (GenSpd_MinOM)
  double max_optimal_mode_speed = 0.0;        ///< rad/s, record 18 (GenSpd_MaxOM)
  double demanded_speed = 0.0;                ///< rad/s, record 19 (GenSpd_Dem)
  double demanded_torque = 0.0;               ///< N m, record 22 (GenTrq_Dem)
  double air_density = 1.225;                 ///< kg/m³, record 95 (ServoDyn's AirDens)
  double mean_wind_speed = 0.0;               ///< m/s, record 96 (ServoDyn's AvgWindSpeed)
  /// Told every message the library returns with aviFAIL > 0 (a warning or a note); they are also
  /// kept in messages().
  std::function<void(const std::string&)> on_message;
};

/// The DISCON controller. The library keeps its state itself (Fortran SAVE variables, C statics):
/// what the caller's `state` holds is only the bookkeeping (calls made, the last call's time, the
/// demands held between calls). So a DISCON controller can neither be rewound nor copied: a state
/// that has not seen every call made so far is refused. It can be checkpointed when the library
/// makes OpenFAST's pack and unpack calls (record 1 = −8 and −9, with the file in accINFILE). One
/// instance is one controller for one turbine and one run; the first call initialises the library
/// (record 1 = 0), finish() or the destructor makes the final call (record 1 = −1).
class DisconController final : public Controller {
 public:
  /// The caller's part of the state.
  struct State {
    std::uint64_t calls = 0;      ///< library calls made with this state
    double last_call_time = 0.0;  ///< s
    ControllerDemand demand;      ///< held until the next call
  };

  /// Loads the library (its private copy) and finds DISCON (or discon, discon_): an InputError
  /// naming the path and dlerror() when the file is missing, cannot be loaded, or has no DISCON.
  explicit DisconController(DisconSettings settings);
  /// The final call when the library was called and finish() was not; errors are swallowed here.
  ~DisconController() override;
  DisconController(const DisconController&) = delete;
  DisconController& operator=(const DisconController&) = delete;

  std::string name() const override { return settings_.name; }
  /// DisconSettings::sample_time (0: at every accepted step). The library's own period is its own.
  double sample_time() const override { return settings_.sample_time; }
  std::any initial_state() const override { return State{}; }
  /// Calls the library when a call is due (every step, or every sample_time), else holds the last
  /// demands. InputError (library, time, message) when the library returns aviFAIL < 0, asks for a
  /// pitch or torque override, a contactor other than 0 or 1, or too many logging channels; Error
  /// when `state` is not the one of the last call (a rewind) or after finish().
  ControllerDemand step(const ControllerInputs& in, std::any& state) const override;
  /// The bookkeeping, avrSWAP as the last call left it, and the library's own state: called with
  /// record 1 = −8 and accINFILE a temporary file (record 50 its length), it writes its state there,
  /// as in OpenFAST's FAST_CreateCheckpoint_T; the array and accINFILE are restored afterwards. An
  /// InputError when the library writes nothing (it does not support checkpoints), or fails; an
  /// Error for a state that is not the library's current one.
  void save_state(const std::any& state, CheckpointWriter& out) const override;
  /// The inverse: record 1 = −9 with the state's file in accINFILE (FAST_RestoreFromCheckpoint_T),
  /// which replaces whatever state the library had (its first call's, from the System's initial
  /// state); the array saved is restored afterwards, so the next call sees what it would have seen
  /// in the uninterrupted run.
  void load_state(CheckpointReader& in, std::any& state) const override;
  /// The final call (record 1 = −1), once; nothing when the library was never called. InputError as
  /// step's when it fails.
  void finish();

  /// Every message the library returned with aviFAIL > 0, in order.
  const std::vector<std::string>& messages() const;
  /// avrSWAP after the last call (record n at index n − 1).
  const std::vector<float>& swap() const;
  /// The file actually loaded: the private copy, or the library itself.
  const std::string& loaded_path() const;

  /// Size of avrSWAP (ServoDyn allocates a few hundred records, more with its extended interface;
  /// ROSCO reads up to ~2000).
  static constexpr int swap_size = 3000;
  /// ServoDyn's MaxLoggingChannels (record 62) and where the logging output starts (record 63).
  static constexpr int max_logging_channels = 300;
  static constexpr int logging_start_record = 85;
  /// Characters of avcMSG, NUL included (record 49; ServoDyn passes its ErrMsgLen + 1).
  static constexpr int message_length = 1025;
  /// Characters of avcOUTNAME, NUL included (record 64: the logging channels' names and units).
  static constexpr int output_name_length = max_logging_channels * (2 + 20) + 1;

 private:
  struct Library;
  void call_library(double time) const;
  /// The call of record 1 = `status` with `file` as accINFILE; the array and accINFILE as they were after.
  void call_with_file(int status, const std::string& file) const;

  DisconSettings settings_;
  std::unique_ptr<Library> library_;
};

}  // namespace tdsim
