#!/usr/bin/env bash
# tdsim benchmark (Release build): WindWEC pitching, hydro only (6 + 1 DOFs, tower and RNA as
# attachments, PTO, drag, linear mooring), JONSWAP Hs 3.6 m / Tp 10.2 s, 3,600 s at dt = 0.0125 s
# (288,000 rk4 steps), with state-space and then convolution radiation, on one core. The database is
# a coarse deep-water bemgen run (~500 panels; speed, not accuracy, is measured here).
# Usage: scripts/bench_tdsim.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
sed -e "0,/panel_size: 1.5/s//panel_size: 4.0/" -e "s/panel_size: 0.6/panel_size: 1.2/" -e "s/depth: 320.0/depth: inf/" \
    examples/windwec/substructure-pitching.yaml >"$work/substructure-pitching.yaml"
build/bin/meshes build "$work/substructure-pitching.yaml" -o "$work/m.gdf" >/dev/null
build/bin/shapefn "$work/substructure-pitching.yaml" --mesh "$work/m.gdf" -o "$work/m.modes" >/dev/null
cat >"$work/case.yaml" <<YAML
substructure: substructure-pitching.yaml
mesh: m.gdf
modes: m.modes
frequencies: {omega: {start: 0.1, stop: 3.0, step: 0.1}}
include_limits: true
headings_deg: [0]
output: pitching
YAML
OMP_NUM_THREADS=2 build/bin/bemgen "$work/case.yaml" --quiet
sed -e "s|database: ../../out/windwec/pitching|database: $work/pitching|" -e "s|substructure: substructure-pitching.yaml|substructure: $work/substructure-pitching.yaml|" \
    -e "s|file: ../../out/windwec/hydro-pitching.out|file: $work/pitching.out|" examples/windwec/hydro-pitching.yaml |
  awk '/^mooring:/ {skip = 1} /^waves:/ {skip = 0} !skip' >"$work/model.yaml"
# The linear OC3 mooring (the catenary needs a seabed, and scripts/bench_tdsim_mooring.sh measures it).
cat >>"$work/model.yaml" <<'YAML'
mooring:
  type: linear
  stiffness: {surge: 41180, sway: 41180, heave: 11940, roll: 3.111e8, pitch: 3.111e8,
              yaw: 1.156e7, surge-pitch: -2.821e6, sway-roll: 2.821e6}
  force: {heave: -1.607e6}
YAML
printf '%-12s %10s %12s %14s %12s\n' radiation steps "wall (s)" "steps/s" "× real time"
for radiation in state-space convolution; do
  json=$(OMP_NUM_THREADS=1 taskset -c 0 build/bin/tdsim run "$work/model.yaml" --set hydro.radiation=$radiation --json --quiet)
  /usr/bin/env python3 - "$radiation" "$json" <<'PY'
import json, sys
r = json.loads(sys.argv[2])
print(f"{sys.argv[1]:<12} {r['steps']:>10} {r['wall_seconds']:>12.2f} {r['steps_per_second']:>14.0f} {r['real_time_factor']:>12.0f}")
PY
done
