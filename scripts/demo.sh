#!/usr/bin/env bash
# The README's main command: installs dependencies, builds, and runs the main job: the combined
# mission (approach p1, escort her to the kitchen, she starts cooking, return home) on the bundled
# house, printing its metrics; outputs (plan, events, metrics, trajectory, mission picture) and a
# render of the house costmap with people in five activities (zones through walls, as the
# reference draws them, and ended at the walls: line_of_sight) go to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
BIN=${BUILD_DIR:-build}/proxnav
OUT=${OUT:-out/demo}
mkdir -p "$OUT"
"$BIN" render scenarios/render/house_activities.yaml --out "$OUT/house_activities.png"
"$BIN" render scenarios/render/house_line_of_sight.yaml --out "$OUT/house_line_of_sight.png"
exec "$BIN" run scenarios/missions/combined.yaml --out "$OUT"
