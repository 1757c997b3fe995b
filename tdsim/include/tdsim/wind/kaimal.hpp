// IEC 61400-1 ed. 3 normal turbulence (§6.3.1, annex B): the Kaimal spectra of u, v, w, the
// exponential coherence of u (v and w uncorrelated between points, as TurbSim's IEC model), and a
// full-field generator by Veers' method on a TurbSim grid centred on the hub with a power-law mean
// profile (tdsim/src/wind/README.md, *Kaimal turbulence*). Units: m, s, Hz, m/s.
#pragma once

#include <array>
#include <cstdint>

#include "tdsim/wind/wind_field.hpp"

namespace tdsim {

enum class TurbulenceClass { A, B, C };  ///< I_ref = 0.16, 0.14, 0.12

/// The IEC parameters at hub speed V_hub and height z_hub: σ1 = I_ref (0.75 V_hub + 5.6), σ2 = 0.8 σ1,
/// σ3 = 0.5 σ1; Λ1 = 0.7 min(z_hub, 60 m); L_k = 8.1, 2.7, 0.66 Λ1; coherence scale L_c = 8.1 Λ1.
struct IecTurbulence {
  std::array<double, 3> sigma{}, length{};  ///< m/s, m for u, v, w
  double coherence_length = 0.0;            ///< m
  double hub_speed = 0.0;                   ///< m/s
};
IecTurbulence iec_turbulence(TurbulenceClass turbulence_class, double hub_speed, double hub_height);

/// One-sided Kaimal density of component k (0 = u) at f: 4 σ² L/V / (1 + 6 f L/V)^(5/3), (m/s)²/Hz.
double kaimal_density(const IecTurbulence& iec, int component, double frequency);
/// The u coherence at separation r (m) across the wind: exp(−12 √((f r/V)² + (0.12 r/L_c)²)).
double iec_coherence(const IecTurbulence& iec, double frequency, double separation);

struct KaimalTurbulence {
  TurbulenceClass turbulence_class = TurbulenceClass::B;
  double hub_speed = 11.0;            ///< m/s at the hub
  double hub_height = 90.0;           ///< m above the still water line
  double shear_exponent = 0.2;        ///< α of the mean profile V_hub (z/z_hub)^α
  int ny = 31, nz = 31;               ///< grid points across and up (≥ 2)
  double width = 145.0;               ///< m, centred on the hub
  double height = 145.0;              ///< m, centred on the hub; its bottom must be above the water
  double time_step = 0.05;            ///< s
  double duration = 600.0;            ///< s; the field is periodic, its period ≥ duration
  std::uint64_t seed = 1;             ///< of the random phases (std::mt19937_64)
  double coherence_tolerance = 0.01;  ///< largest departure from the IEC coherence the speed-ups may make
};

/// A periodic field of IEC Kaimal turbulence (Veers' method; the frequency grid 1/period). The hub
/// point, when ny and nz are odd, has exactly the Kaimal spectrum's amplitudes. InputError naming the
/// parameter for a request out of range.
WindGrid generate_kaimal(const KaimalTurbulence& request);

}  // namespace tdsim
