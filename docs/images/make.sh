#!/usr/bin/env bash
# Remakes the pictures of docs/simulator.md and docs/falsify.md from the examples, with the code itself.
# Run from the project root: docs/images/make.sh (STARL may name another launcher).
set -euo pipefail
cd "$(dirname "$0")/../.."
starl=${STARL:-bin/starl}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
$starl sim examples/wall-tour.json --trace "$out/wall-tour.jsonl" --plot docs/images/wall-tour >/dev/null
$starl replay "$out/wall-tour.jsonl" --screenshot docs/images/view-wall-tour.png --at 30
$starl sim examples/wall-tour-drone.json --until 40 --trace "$out/drone.jsonl" >/dev/null
$starl replay "$out/drone.jsonl" --screenshot docs/images/view-wall-tour-drone.png --at 21
$starl sim examples/formation.json --until 30 --trace "$out/formation.jsonl" >/dev/null
$starl replay "$out/formation.jsonl" --screenshot docs/images/view-formation.png --at 30
$starl sim examples/waypoint-race.json --until 12 --trace "$out/race.jsonl" >/dev/null
$starl replay "$out/race.jsonl" --screenshot docs/images/view-race-contact.png --at 9.3
# docs/falsify.md: the worked example's search, its progress and its counterexample.
$starl falsify examples/falsify/no-fly-wind.json --search examples/falsify/no-fly-wind.search.json -o "$out/no-fly" >/dev/null || [ $? -eq 1 ]
mkdir -p docs/images/falsify
cp "$out/no-fly/progress.png" docs/images/falsify/no-fly-progress.png
cp "$out/no-fly/figures/trajectories.png" docs/images/falsify/no-fly-trajectories.png
