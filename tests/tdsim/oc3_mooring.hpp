// The OC3-Hywind mooring lines as a MooringSystem, for the tests and the mooring benchmark: three
// 902.2 m chains (0.09 m, 77.7066 kg/m, EA 384.243e6 N) from anchors at 853.87 m radius on the
// 320 m seabed to fairleads at 5.2 m radius, 70 m down, at 0°, 120°, 240° (OpenFAST r-test's
// NRELOffshrBsline5MW_OC3Hywind_MAP.dat; Jonkman (2010), NREL/TP-500-47535), with the lumped-mass
// coefficients of its MoorDyn deck (Cd 1.6, Ca 1.0, CdAx 0.1, CaAx 0, BA −0.8) and 20 segments.
// The MAP++ deck's seabed friction is 0.001; `seabed_friction` chooses it. SI units.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

#include "tdsim/mooring/mooring_system.hpp"

namespace test {

inline tdsim::MooringSystem oc3_mooring_lines(const std::string& source, double seabed_friction) {
  tdsim::MooringSystem m;
  m.source = source;
  tdsim::MooringLineType chain;
  chain.name = "chain";
  chain.diameter = 0.09;
  chain.mass_per_length = 77.7066;
  chain.ea = 384.243e6;
  chain.seabed_friction = seabed_friction;
  chain.cdn = 1.6;
  chain.cdt = 0.1;
  chain.can = 1.0;
  chain.cat = 0.0;
  chain.internal_damping = -0.8;
  m.types.push_back(chain);
  for (int k = 0; k < 3; ++k) {
    const double a = k * 2.0 * std::numbers::pi / 3.0;
    tdsim::MooringPoint anchor, fairlead;
    anchor.kind = tdsim::MooringPoint::Kind::Fixed;
    anchor.name = fmt::format("anchor {}", k + 1);
    anchor.position = {853.87 * std::cos(a), 853.87 * std::sin(a), -320.0};
    fairlead.kind = tdsim::MooringPoint::Kind::Vessel;
    fairlead.name = fmt::format("fairlead {}", k + 1);
    fairlead.position = {5.2 * std::cos(a), 5.2 * std::sin(a), -70.0};
    m.points.push_back(anchor);
    m.points.push_back(fairlead);
    tdsim::MooringLine line;
    line.name = fmt::format("line {}", k + 1);
    line.from = 2 * k;
    line.to = 2 * k + 1;
    line.length = 902.2;
    line.segments = 20;
    m.lines.push_back(line);
  }
  return m;
}

}  // namespace test
