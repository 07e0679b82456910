#!/usr/bin/env bash
# The main job: the paper's three rocks (disc, annulus, square) at the paper's resolution, then
# fragment analysis of each and the per-shape comparison report. Everything lands in results/paper.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
SPHFRAC=${BUILD_DIR:-build}/cli/sphfrac
OUT=${OUT:-results/paper}
mkdir -p "$OUT"
# The three runs are independent: run them side by side, one thread each (three runs already
# keep both cores busy; the result does not depend on the thread count).
pids=()
for shape in disc annulus square; do
  "$SPHFRAC" run "cases/paper/$shape.toml" -o "$OUT" --threads 1 > "$OUT/$shape.log" 2>&1 &
  pids+=($!)
done
status=0
for k in 0 1 2; do wait "${pids[$k]}" || status=$?; done
for shape in disc annulus square; do tail -n 5 "$OUT/$shape.log"; done
if ((status)); then echo "main job: a paper run failed (see $OUT/*.log)" >&2; exit "$status"; fi
for shape in disc annulus square; do
  "$SPHFRAC" snapshots "$OUT/$shape.h5" --times 0,1.1e-4,1.7e-4,2.1e-4,8.6e-4 -o "$OUT/$shape-snapshots"
  "$SPHFRAC" analyze "$OUT/$shape.h5" -o "$OUT/$shape-analysis"
done
REPORT=${REPORT:-docs/paper-reproduction.md}
"$SPHFRAC" compare "$OUT/disc.h5" "$OUT/annulus.h5" "$OUT/square.h5" -o "$OUT/comparison" --reproduction "$REPORT"
echo "main job done: see $OUT/ (runs, pictures, analysis, comparison) and $REPORT"
