// The Bladed-style DISCON interface (tdsim/src/control/README.md, "DISCON"): avrSWAP filled and read
// as OpenFAST's ServoDyn does it (BladedInterface.f90: Fill_avrSWAP, Retrieve_avrSWAP,
// CheckDLLReturnValues, BladedInterface_End), the library loaded from a private copy.
#include "tdsim/control/discon_controller.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>
#include <utility>

#include "meshes/error.hpp"
#include "tdsim/checkpoint.hpp"

namespace tdsim {

namespace {

/// The Bladed signature: avrSWAP, aviFAIL, accINFILE, avcOUTNAME, avcMSG.
using DisconFunction = void (*)(float*, int*, const char*, char*, char*);

/// The record r (1-based) of avrSWAP.
float& record(std::vector<float>& swap, int r) { return swap[static_cast<std::size_t>(r - 1)]; }

/// A C string of at most `size` characters from `buffer`, without trailing blanks (Fortran pads).
std::string c_string(const std::vector<char>& buffer) {
  std::string s(buffer.data(), strnlen(buffer.data(), buffer.size()));
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

/// dlerror()'s text, or `fallback` when it has none.
std::string last_dl_error(const char* fallback) {
  const char* e = dlerror();
  return e != nullptr ? std::string(e) : std::string(fallback);
}

/// A new empty file in the temporary directory named tdsim-discon-XXXXXX`suffix` (mkstemps: a name
/// that exists nowhere else); IoError saying `what` it was for when it cannot be made.
std::string new_temporary_file(const std::string& suffix, const std::string& library, const std::string& what) {
  std::string name = (std::filesystem::temp_directory_path() / ("tdsim-discon-XXXXXX" + suffix)).string();
  const int fd = mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd < 0)
    throw meshes::IoError(
        fmt::format("DISCON library '{}': cannot create {} '{}': {}", library, what, name, std::strerror(errno)));
  ::close(fd);
  return name;
}

/// A new_temporary_file, removed with this.
struct ScratchFile {
  ScratchFile(const std::string& suffix, const std::string& library, const std::string& what)
      : path(new_temporary_file(suffix, library, what)) {}
  ~ScratchFile() {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::string path;
};

/// A copy of `source` in the temporary directory, of the same extension (a new name, so dlopen can
/// never take it for a library already loaded).
std::string private_copy_of(const std::string& source) {
  const std::string name =
      new_temporary_file(std::filesystem::path(source).extension().string(), source, "its private copy");
  std::error_code error;
  std::filesystem::copy_file(source, name, std::filesystem::copy_options::overwrite_existing, error);
  if (error) {
    std::filesystem::remove(name);
    throw meshes::IoError(
        fmt::format("DISCON library '{}': cannot copy it to '{}': {}", source, name, error.message()));
  }
  return name;
}

}  // namespace

/// The loaded library and the arrays passed to it; mutated by calls (the library's state is in it).
struct DisconController::Library {
  void* handle = nullptr;
  DisconFunction discon = nullptr;
  std::string loaded_path;
  std::string copy_path;  ///< the private copy to remove, or empty
  std::vector<float> swap = std::vector<float>(swap_size, 0.0f);
  std::vector<char> input_file;   ///< accINFILE, NUL-terminated, zero-padded
  std::vector<char> output_name;  ///< avcOUTNAME, NUL-terminated, output_name_length long
  std::vector<char> message = std::vector<char>(message_length, '\0');
  std::vector<std::string> messages;
  std::uint64_t calls = 0;
  bool finished = false;
  // What ServoDyn keeps from one call to the next and sends back (Fill_CONTROL_vars' initial values).
  float generator_contactor = 1.0f;  ///< record 35
  float brake_status = 0.0f;         ///< record 36
  float last_pitch_demand = 0.0f;    ///< record 11: blade 1's last demand

  ~Library() {
    if (handle != nullptr) dlclose(handle);
    if (!copy_path.empty()) {
      std::error_code ignored;
      std::filesystem::remove(copy_path, ignored);
    }
  }
};

DisconController::DisconController(DisconSettings settings)
    : settings_(std::move(settings)), library_(std::make_unique<Library>()) {
  const std::string& path = settings_.library;
  if (path.empty()) throw meshes::InputError(fmt::format("DISCON controller '{}': no library given", settings_.name));
  std::error_code error;
  if (!std::filesystem::exists(path, error))
    throw meshes::InputError(fmt::format("DISCON library '{}': no such file", path));
  if (!std::filesystem::is_regular_file(path, error))
    throw meshes::InputError(fmt::format("DISCON library '{}': not a regular file", path));
  if (!(settings_.sample_time >= 0.0) || !std::isfinite(settings_.sample_time))
    throw meshes::InputError(
        fmt::format("DISCON library '{}': sample_time must be 0 or positive, got {}", path, settings_.sample_time));
  if (settings_.blades < 1 || settings_.blades > 3)
    throw meshes::InputError(
        fmt::format("DISCON library '{}': blades must be 1, 2 or 3, got {}", path, settings_.blades));

  Library& lib = *library_;
  if (settings_.private_copy) {
    lib.copy_path = private_copy_of(path);
    lib.loaded_path = lib.copy_path;
  } else {
    lib.loaded_path = path;
  }
  dlerror();
  lib.handle = dlopen(lib.loaded_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (lib.handle == nullptr)
    throw meshes::InputError(
        fmt::format("DISCON library '{}': cannot be loaded: {}", path, last_dl_error("dlopen failed")));
  std::string first_error;
  for (const char* symbol : {"DISCON", "discon", "discon_"}) {
    dlerror();
    void* found = dlsym(lib.handle, symbol);
    if (found != nullptr) {
      lib.discon = reinterpret_cast<DisconFunction>(found);
      break;
    }
    if (first_error.empty()) first_error = last_dl_error("not found");
  }
  if (lib.discon == nullptr)
    throw meshes::InputError(
        fmt::format("DISCON library '{}' has no symbol DISCON (nor discon, discon_): {}", path, first_error));

  // NUL-terminated, with room beyond: the Bladed manual's example DLL writes a NUL at
  // accINFILE[avrSWAP(50)], one past the string's NUL.
  lib.input_file.assign(settings_.input_file.begin(), settings_.input_file.end());
  lib.input_file.resize(lib.input_file.size() + 64, '\0');
  lib.output_name.assign(output_name_length, '\0');
  std::copy_n(settings_.output_name.begin(),
              std::min<std::size_t>(settings_.output_name.size(), output_name_length - 1), lib.output_name.begin());
}

DisconController::~DisconController() {
  try {
    finish();
  } catch (...) {
    // A destructor must not throw; finish() reports the final call's errors to who calls it.
  }
}

const std::vector<std::string>& DisconController::messages() const { return library_->messages; }
const std::vector<float>& DisconController::swap() const { return library_->swap; }
const std::string& DisconController::loaded_path() const { return library_->loaded_path; }

void DisconController::call_library(double time) const {
  Library& lib = *library_;
  int fail = 0;
  std::fill(lib.message.begin(), lib.message.end(), '\0');
  // The output name is the caller's buffer that the library may fill (logging channels); restore it.
  std::fill(lib.output_name.begin(), lib.output_name.end(), '\0');
  std::copy_n(settings_.output_name.begin(),
              std::min<std::size_t>(settings_.output_name.size(), output_name_length - 1), lib.output_name.begin());
  lib.discon(lib.swap.data(), &fail, lib.input_file.data(), lib.output_name.data(), lib.message.data());
  lib.message.back() = '\0';
  const std::string message = c_string(lib.message);
  if (fail < 0)
    throw meshes::InputError(fmt::format("DISCON library '{}' failed at t = {:g} s (aviFAIL = {}): {}",
                                         settings_.library, time, fail, message.empty() ? "no message" : message));
  if (fail > 0 && !message.empty()) {
    lib.messages.push_back(message);
    if (settings_.on_message) settings_.on_message(message);
  }
}

void DisconController::call_with_file(int status, const std::string& file) const {
  Library& lib = *library_;
  const std::vector<float> swap = lib.swap;
  const std::vector<char> input_file = lib.input_file;
  const auto restore = [&] {
    lib.swap = swap;
    lib.input_file = input_file;
  };
  lib.input_file.assign(file.begin(), file.end());
  lib.input_file.resize(lib.input_file.size() + 64, '\0');
  record(lib.swap, 1) = static_cast<float>(status);
  record(lib.swap, 50) = static_cast<float>(file.size() + 1);
  try {
    call_library(static_cast<double>(record(lib.swap, 2)));
  } catch (...) {
    restore();
    throw;
  }
  restore();
}

void DisconController::save_state(const std::any& state, CheckpointWriter& out) const {
  const auto& s = std::any_cast<const State&>(state);
  Library& lib = *library_;
  if (s.calls != lib.calls || lib.finished)
    throw meshes::Error(
        fmt::format("DISCON controller '{}': only its current state can be checkpointed (the state "
                    "given has seen {} calls, the library {})",
                    settings_.name, s.calls, lib.calls));
  out(s, lib.swap, lib.generator_contactor, lib.brake_status, lib.last_pitch_demand);
  std::string packed;  // the library's own state; none before its first call
  if (lib.calls > 0) {
    const ScratchFile file(".dll.chkp", settings_.library, "its checkpoint file");
    call_with_file(-8, file.path);
    std::ifstream in(file.path, std::ios::binary);
    packed.assign(std::istreambuf_iterator<char>(in), {});
    if (packed.empty())
      throw meshes::InputError(fmt::format(
          "DISCON library '{}' wrote nothing when asked for its state at t = {:g} s (avrSWAP(1) = -8, the file in "
          "accINFILE, as OpenFAST's checkpoints ask): it does not support checkpoints; run without "
          "--checkpoint-every",
          settings_.library, s.last_call_time));
  }
  out(packed);
}

void DisconController::load_state(CheckpointReader& in, std::any& state) const {
  auto& s = std::any_cast<State&>(state);
  Library& lib = *library_;
  if (lib.finished)
    throw meshes::Error(
        fmt::format("DISCON controller '{}': a checkpoint cannot be loaded after the final call", settings_.name));
  std::string packed;
  in(s, lib.swap, lib.generator_contactor, lib.brake_status, lib.last_pitch_demand, packed);
  if (lib.swap.size() != static_cast<std::size_t>(swap_size) || (s.calls > 0) == packed.empty()) in.corrupt();
  if (s.calls == 0) {  // written before the first call: the library must not have had one either
    if (lib.calls > 0) in.corrupt();
    return;
  }
  const ScratchFile file(".dll.chkp", settings_.library, "its checkpoint file");
  std::ofstream(file.path, std::ios::binary) << packed;
  call_with_file(-9, file.path);
  lib.calls = s.calls;
}

ControllerDemand DisconController::step(const ControllerInputs& in, std::any& state) const {
  Library& lib = *library_;
  auto& s = std::any_cast<State&>(state);
  if (lib.finished)
    throw meshes::Error(
        fmt::format("DISCON controller '{}': called at t = {:g} s after its final call", settings_.name, in.time));
  if (s.calls != lib.calls)
    throw meshes::Error(fmt::format(
        "DISCON controller '{}' cannot be rewound or copied: the state given at t = {:g} s has seen {} calls, the "
        "library {} (its state is inside the library)",
        settings_.name, in.time, s.calls, lib.calls));
  if (s.calls > 0) {
    if (in.time < s.last_call_time)
      throw meshes::Error(fmt::format("DISCON controller '{}': time went back from {:g} s to {:g} s", settings_.name,
                                      s.last_call_time, in.time));
    // ServoDyn's DLL_DT: a step equal to it must not miss a call to rounding in t.
    if (settings_.sample_time > 0.0 && in.time - s.last_call_time < settings_.sample_time * (1.0 - 1e-6))
      return s.demand;
  }

  // Fill_avrSWAP: the records ServoDyn sends (what tdsim does not measure is 0, as ServoDyn's
  // zero-initialised array leaves the records it does not fill).
  std::vector<float>& w = lib.swap;
  const auto set = [&w](int r, double value) { record(w, r) = static_cast<float>(value); };
  const int status = lib.calls == 0 ? 0 : 1;
  set(1, status);
  set(2, in.time);
  set(3, settings_.sample_time > 0.0 ? settings_.sample_time : in.step);
  set(4, in.blade_pitch[0]);
  set(5, settings_.pitch_set_point);
  set(6, settings_.min_pitch);
  set(7, settings_.max_pitch);
  set(8, settings_.min_pitch_rate);
  set(9, settings_.max_pitch_rate);
  set(10, 0.0);  // pitch position actuator
  // Record 11: the last demand of blade 1; before the first, its initial pitch (ServoDyn's BlPitchInit).
  if (lib.calls == 0) lib.last_pitch_demand = static_cast<float>(in.blade_pitch[0]);
  record(w, 11) = lib.last_pitch_demand;
  set(12, 0.0);
  set(13, settings_.demanded_power);
  set(14, in.generator_torque * in.generator_speed);  // shaft power: the generator's (see src/control/README.md)
  set(15, in.electrical_power);
  set(16, settings_.optimal_mode_gain);
  set(17, settings_.min_optimal_mode_speed);
  set(18, settings_.max_optimal_mode_speed);
  set(19, settings_.demanded_speed);
  set(20, in.generator_speed);
  set(21, in.rotor_speed);
  set(22, settings_.demanded_torque);
  set(23, in.generator_torque);
  set(24, 0.0);  // yaw error: not measured
  set(25, 0.0);  // no torque-speed table
  set(26, 0.0);
  set(27, in.hub_wind_speed);
  set(28, settings_.individual_pitch ? 1.0 : 0.0);
  set(29, 0.0);  // yaw rate control
  set(30, 0.0);  // blade root out-of-plane moments: not measured
  set(31, 0.0);
  set(32, 0.0);
  if (settings_.blades > 1) set(33, in.blade_pitch[1]);
  if (settings_.blades > 2) set(34, in.blade_pitch[2]);
  record(w, 35) = lib.generator_contactor;
  record(w, 36) = lib.brake_status;
  set(37, in.nacelle_yaw);
  set(49, message_length);
  set(50, static_cast<double>(settings_.input_file.size() + 1));
  set(51, static_cast<double>(std::min<std::size_t>(settings_.output_name.size(), output_name_length - 1) + 1));
  set(53, 0.0);  // tower-top accelerations: not measured
  set(54, 0.0);
  set(60, in.azimuth);
  set(61, settings_.blades);
  set(62, max_logging_channels);
  set(63, logging_start_record);
  set(64, output_name_length);
  set(66, 1001);  // where ServoDyn's extended interface puts the platform motions (not filled here)
  set(95, settings_.air_density);
  set(96, settings_.mean_wind_speed);
  set(98, 0.0);
  set(117, 0.0);
  set(129, swap_size);

  call_library(in.time);

  // Retrieve_avrSWAP and CheckDLLReturnValues.
  const auto refuse = [&](const std::string& what) {
    throw meshes::InputError(fmt::format("DISCON library '{}' at t = {:g} s: {}", settings_.library, in.time, what));
  };
  const long contactor = std::lround(record(w, 35));
  if (contactor != 0 && contactor != 1)
    refuse(
        fmt::format("generator contactor avrSWAP(35) = {:g}; only 0 (off) and 1 (main) are supported", record(w, 35)));
  if (std::lround(record(w, 55)) != 0)
    refuse(fmt::format("pitch override avrSWAP(55) = {:g} is not supported; set it to 0", record(w, 55)));
  if (std::lround(record(w, 56)) != 0)
    refuse(fmt::format("torque override avrSWAP(56) = {:g} is not supported; set it to 0", record(w, 56)));
  if (std::lround(record(w, 65)) > max_logging_channels)
    refuse(
        fmt::format("avrSWAP(65) asks for {:g} logging channels, more than {}", record(w, 65), max_logging_channels));
  lib.generator_contactor = static_cast<float>(contactor);
  lib.brake_status = record(w, 36);

  ControllerDemand demand;
  for (int k = 0; k < 3; ++k) {
    const float pitch = settings_.individual_pitch && k < settings_.blades ? record(w, 42 + k) : record(w, 45);
    demand.blade_pitch[static_cast<std::size_t>(k)] = static_cast<double>(pitch);
  }
  // Generator off: no torque (ServoDyn's GenState = 0).
  demand.generator_torque = contactor == 1 ? static_cast<double>(record(w, 47)) : 0.0;
  lib.last_pitch_demand = static_cast<float>(demand.blade_pitch[0]);

  ++lib.calls;
  s.calls = lib.calls;
  s.last_call_time = in.time;
  s.demand = demand;
  return demand;
}

void DisconController::finish() {
  Library& lib = *library_;
  if (lib.finished || lib.calls == 0) {
    lib.finished = true;
    return;
  }
  lib.finished = true;
  // BladedInterface_End: only the status changes; the rest is the last call's array.
  record(lib.swap, 1) = -1.0f;
  call_library(static_cast<double>(record(lib.swap, 2)));
}

}  // namespace tdsim
