#!/usr/bin/env bash
# The performance report: builds, measures sphfrac on this machine and writes docs/performance.md
# (generated: never edit it by hand; the hand-written history, profiles and past measurements are in
# docs/performance-notes.md). Every figure in it is a median over REPS repetitions:
#   1. the Google Benchmark solver bench (bench/solver_bench.cpp): steps of the paper disc at 2,029,
#      20,000 and 80,000 particles on 1 and 2 threads: wall per step, particle-steps and pair
#      interactions per second, counted bytes per particle, the split of a step by part, and the
#      1 -> 2 thread speed-up;
#   2. whole runs of `sphfrac run` (process wall time, peak RSS, start-up, frames against steps):
#      the full 1 ms paper disc, and short physical times at 20,000 and 80,000 particles;
#   3. each term's cost: the paper disc with one term left out at a time;
#   4. the roofline: the machine's memory bandwidth and multiply-add rate (bench/machine_bench.cpp)
#      against each neighbour pass's counted flops and compulsory bytes (bench/pass_model.hpp);
# then compares the medians with the targets of issue 6. The markdown is made by
# scripts/performance.jq from the JSON the bench and `sphfrac run --summary-json` write.
#
# Knobs (environment): REPS (3), QUICK=1 (a smoke run of a minute or two: REPS=1, no 80,000-particle
# bench, shorter runs; the report says it is one), RUN_THREADS (OpenMP threads of the whole runs; default all cores, as a user
# runs), OUT (results/performance), DOC (docs/performance.md), BUILD_DIR (build), NO_BUILD=1 (use
# the existing build). Takes 3-10 minutes on the 2-core project machine, depending on its load
# (QUICK=1: about a minute).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
QUICK=${QUICK:-0}
if [[ $QUICK == 1 ]]; then
  REPS=${REPS:-1}
  BENCH_SIZES=${BENCH_SIZES:-"2029 20000"}
  MID_END=${MID_END:-4e-6}      # physical time of the 20,000-particle whole run
  LARGE_END=${LARGE_END:-6e-7}  # and of the 80,000-particle one (contact at 0.5 us)
  TERMS_END=${TERMS_END:-5e-5}  # of the term table's runs
else
  REPS=${REPS:-3}
  BENCH_SIZES=${BENCH_SIZES:-"2029 20000 80000"}
  MID_END=${MID_END:-1e-5}
  LARGE_END=${LARGE_END:-1e-6}
  TERMS_END=${TERMS_END:-2e-4}
fi
MID_COUNT=20000
LARGE_COUNT=80000
OUT=${OUT:-results/performance}
DOC=${DOC:-docs/performance.md}
BUILD_DIR=${BUILD_DIR:-build}
SPHFRAC=$ROOT/$BUILD_DIR/cli/sphfrac
BENCH=$ROOT/$BUILD_DIR/bench/sphfrac_bench_solver
MACHINE_BENCH=$ROOT/$BUILD_DIR/bench/sphfrac_bench_machine
SCENE=cases/paper/disc.toml
T_START=$(date +%s)

progress() { printf '[performance %4ds] %s\n' "$(($(date +%s) - T_START))" "$*" >&2; }
# The 1-minute load average at the start of each phase, for the report: the machine is shared.
PHASE_LOADS=()
phase_load() { PHASE_LOADS+=("$1 $(cut -d' ' -f1 /proc/loadavg)"); }
micro() { awk -v t="$1" 'BEGIN { printf "%g µs", t * 1e6 }'; }  # 4e-6 -> "4 µs"

# ------------------------------------------------------------------ set-up
# jq turns the JSON into tables; /usr/bin/time (package time) measures the peak RSS
bash scripts/ensure-packages.sh performance jq time >&2
if [[ ${NO_BUILD:-0} != 1 ]]; then
  progress "building sphfrac and the solver bench (scripts/build.sh)"
  BUILD_TARGETS="sphfrac sphfrac_bench_solver sphfrac_bench_machine" bash scripts/build.sh > "$BUILD_DIR.performance-build.log" 2>&1 \
    || { tail -40 "$BUILD_DIR.performance-build.log"; exit 1; }
fi
mkdir -p "$OUT"
rm -rf "$OUT/runs" && rm -f "$OUT"/*.json "$OUT"/*.jsonl "$OUT"/*.log "$OUT"/*.time  # the last report's
mkdir -p "$OUT/runs"
OUT_SHOWN=$OUT  # as the report names it
OUT=$(cd "$OUT" && pwd)
RUNS=$OUT/runs.jsonl   # one record per sphfrac run
BENCH_JSON=$OUT/solver-bench.json
MACHINE_JSON=$OUT/machine-bench.json
: > "$RUNS"

commit=$(git rev-parse --short HEAD)
git diff --quiet HEAD -- sim analysis cli bench scripts cases 2> /dev/null || commit="$commit (with uncommitted changes)"
date_start=$(date -u '+%Y-%m-%d %H:%M UTC')
load_start=$(cut -d' ' -f1-3 /proc/loadavg)

# ------------------------------------------------------------------ 1. the solver bench
run_solver_bench() {
  local filter
  filter="particles:($(tr ' ' '|' <<< "$BENCH_SIZES"))/|BM_SphereStep"  # the 3D sphere: for the roofline
  progress "solver bench: $BENCH_SIZES particles x 1, 2 threads, $REPS repetitions"
  "$BENCH" --benchmark_filter="$filter" --benchmark_repetitions="$REPS" \
    --benchmark_report_aggregates_only=true \
    --benchmark_format=json --benchmark_out_format=json --benchmark_out="$BENCH_JSON" > "$OUT/solver-bench.log" 2>&1 \
    || { cat "$OUT/solver-bench.log"; exit 1; }
}

# The machine's roofs: STREAM triad bandwidth and the multiply-add rate, 1 and 2 threads.
run_machine_bench() {
  progress "machine bench: memory bandwidth and multiply-add rate, $REPS repetitions"
  "$MACHINE_BENCH" --benchmark_repetitions="$REPS" --benchmark_report_aggregates_only=true \
    --benchmark_format=json --benchmark_out_format=json --benchmark_out="$MACHINE_JSON" > "$OUT/machine-bench.log" 2>&1 \
    || { cat "$OUT/machine-bench.log"; exit 1; }
}

# ------------------------------------------------------------------ 2. and 3. sphfrac runs
# One `sphfrac run` of the paper scene: LABEL REP then extra arguments (--set ...). Restart data
# is off (--checkpoint-every -1) so that it does not count; the run file is deleted afterwards.
# Appends the run's --summary-json with its label (run), rep, process wall time and peak RSS to $RUNS.
run_case() {
  local label=$1 rep=$2
  shift 2
  local name="$label-r$rep" wall rss
  if ! OMP_NUM_THREADS=${RUN_THREADS:-$(nproc)} /usr/bin/time -f '%e %M' -o "$OUT/$name.time" \
    "$SPHFRAC" run "$SCENE" -o "$OUT/runs" -q --checkpoint-every -1 --summary-json "$OUT/$name.json" \
    --set "output.name=\"$name\"" "$@" > "$OUT/$name.log" 2>&1; then
    cat "$OUT/$name.log"
    echo "performance: the run $name failed (log: $OUT/$name.log)" >&2
    exit 1
  fi
  read -r wall rss < <(tail -1 "$OUT/$name.time")
  jq -c --arg run "$label" --argjson rep "$rep" --argjson wall "$wall" --argjson rss "$rss" \
    '{run: $run, rep: $rep, process_wall: $wall, rss_kib: $rss} + .' "$OUT/$name.json" >> "$RUNS"
  rm -rf "$OUT/runs/$name.h5" "$OUT/runs/$name.frames" "$OUT/runs/$name.end.h5" "$OUT/runs/$name.xdmf"
}

# The whole runs: the paper disc as a user runs it (1 ms, its own output schedule), then the same
# disc at 20,000 and 80,000 particles for a short physical time (a full 1 ms would take minutes to
# hours) with about ten frames, so that a frame's cost shows beside a step's.
run_whole() {
  local rep mid_every large_every
  mid_every=$(awk -v t="$MID_END" 'BEGIN { print t / 10 }')
  large_every=$(awk -v t="$LARGE_END" 'BEGIN { print t / 5 }')
  for rep in $(seq "$REPS"); do
    progress "whole runs, repetition $rep of $REPS: paper disc 1 ms"
    run_case paper "$rep"
    progress "whole runs, repetition $rep of $REPS: $MID_COUNT particles for $MID_END s"
    run_case "n$MID_COUNT" "$rep" --set "target_count=$MID_COUNT" --set "time.end=$MID_END" \
      --set "output.every=$mid_every"
    progress "whole runs, repetition $rep of $REPS: $LARGE_COUNT particles for $LARGE_END s"
    run_case "n$LARGE_COUNT" "$rep" --set "target_count=$LARGE_COUNT" --set "time.end=$LARGE_END" \
      --set "output.every=$large_every"
  done
}

# Each term's cost: the paper disc for TERMS_END with all of its terms, then one left out at a time.
TERM_SETS=(all no_damage no_artificial_stress no_viscosity elastic_core)
declare -A TERMS=(
  [all]='["continuity", "elasticity", "artificial_viscosity", "artificial_stress", "damage", "plate_contact"]'
  [no_damage]='["continuity", "elasticity", "artificial_viscosity", "artificial_stress", "plate_contact"]'
  [no_artificial_stress]='["continuity", "elasticity", "artificial_viscosity", "damage", "plate_contact"]'
  [no_viscosity]='["continuity", "elasticity", "artificial_stress", "damage", "plate_contact"]'
  [elastic_core]='["continuity", "elasticity", "plate_contact"]'
)
run_terms() {
  local rep name
  for rep in $(seq "$REPS"); do
    progress "term table, repetition $rep of $REPS: ${TERM_SETS[*]} for $TERMS_END s"
    for name in "${TERM_SETS[@]}"; do
      run_case "terms-$name" "$rep" --set "terms=${TERMS[$name]}" --set "time.end=$TERMS_END"
    done
  done
}

phase_load "solver bench"
run_solver_bench
phase_load "machine bench"
run_machine_bench
phase_load "whole runs"
run_whole
phase_load "term table"
run_terms
load_end=$(cut -d' ' -f1-3 /proc/loadavg)
date_end=$(date -u '+%Y-%m-%d %H:%M UTC')

# ------------------------------------------------------------------ the report
# A jq expression of scripts/performance.jq, evaluated on the measurements. It runs inside the
# report's here-document, where a failure would not stop the script: errors go to a file checked
# after the report is made.
REPORT_ERRORS=$OUT/report-errors.log
section() {
  jq -n -r -L "$ROOT/scripts" --slurpfile bench "$BENCH_JSON" --slurpfile runs "$RUNS" \
    --slurpfile machine "$MACHINE_JSON" \
    "include \"performance\"; $1" 2>> "$REPORT_ERRORS" || echo "(jq failed: $1)" >> "$REPORT_ERRORS"
}
WHOLE='["paper", "n'$MID_COUNT'", "n'$LARGE_COUNT'"]'
TERM_LABELS=$(printf '"terms-%s",' "${TERM_SETS[@]}")
TERM_LABELS="[${TERM_LABELS%,}]"

write_report() {
  local cpu mem quick_note="" medians="medians of $REPS repetitions, never means" phases
  phases=$(printf '%s, ' "${PHASE_LOADS[@]}")
  ((REPS == 1)) && medians="single runs (REPS=1), so no medians"
  cpu=$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')
  mem=$(awk '/^MemTotal:/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo)
  [[ $QUICK == 1 ]] && quick_note="
**This is a QUICK=1 smoke run** (one repetition, shorter runs, no 80,000-particle bench): its
numbers show that the command works, not what the code costs. Run \`bash scripts/performance.sh\`
for the real report.
"
  cat << EOF
# Performance: what a step costs and where the time goes

Generated by \`bash scripts/performance.sh\` ($(($(date +%s) - T_START)) s): do not edit by hand. The history
of what was done for speed, profiles and past measurements are hand-written in
[performance-notes.md](performance-notes.md).
$quick_note
- Machine: $(nproc) cores ($cpu), $mem of memory. **Shared**: other builds and runs may
  use the cores during the measurement; load average (1, 5, 15 min) $load_start at the start,
  $load_end at the end; 1-minute load at the start of each phase: ${phases%, }. With the other
  core busy, 2-thread figures lose most (each parallel loop waits for a core that is not free),
  and the numbers scatter more than the medians suggest: compare with care.
- When: $date_start to $date_end; commit $commit.
- Figures: **$medians**. With repetitions the solver bench also gives the spread
  (coefficient of variation) of the wall time.
- Scene: \`$SCENE\` (the paper's sandstone disc, all physics: continuity, elasticity,
  artificial viscosity, artificial stress, damage, plate contact), at other particle counts
  through \`--set target_count=N\`.

## Solver bench (Google Benchmark)

\`$BUILD_DIR/bench/sphfrac_bench_solver --benchmark_repetitions=$REPS\`
(bench/solver_bench.cpp): a fixed window of steps of the paper disc from just after contact (20
steps in; 400 steps at 2,029 particles, 40 at 20,000, 12 at 80,000: the same steps on 1 and 2
threads, since the state evolves), measured on
the wall clock, on the thread count given (pinned, not tuned). Below 1,024 particles every loop
runs on one thread whatever the count.
Pairs per particle is the neighbour count summed over the particles, over the particle count, at
the end of the window (each pair counts for both of its particles; the list stores it once);
bytes per particle counts the particle arrays and the pair list, not the rest of the process.

$(section bench_table)

Time per step by part (the solver's own wall-clock accounting; ms per step and share):

$(section bench_split_table)

Speed-up from 1 to 2 threads (the medians' ratio):

$(section speedup_table)

## Roofline: is a pass bound by memory or by arithmetic?

These machines expose no hardware counters, so the work is counted, not sampled. The roofs come
from \`$BUILD_DIR/bench/sphfrac_bench_machine\` (bench/machine_bench.cpp): the memory bandwidth of a
STREAM triad over three 128 MiB arrays, and the double-precision rate of independent multiply-add
chains compiled as the solver is (the portable x86-64 build: SSE2, no fused multiply-add, so
not the CPU's AVX peak):

$(section machine_table)

Each neighbour pass's floating-point operations are counted by hand from its pair functions and
its bytes are the compulsory traffic (every array it touches streamed once; the neighbours'
particle data then comes from cache): bench/pass_model.hpp says how each is counted (the forces
pass's Pi_ij as if every pair approached: an upper bound, since receding pairs stop after one test). The
3D rows are the solver bench's \`BM_SphereStep\`: 10 steps of the peer bench's sandstone sphere
(bench/peers/sphere.toml, about 20,000 particles, all of the paper's physics) from 20 steps in. A pass's
time is its share of the 1-thread step (the solver's accounting) times the step's **CPU time**,
not its wall time, so that a core taken by another process does not count against the pass.
The attainable rate at a pass's arithmetic intensity I is min(multiply-add rate, I x
bandwidth) (the roofline, 1 thread); the ridge, where the two roofs meet, is at
$(section ridge) flop per byte.

$(section roofline_table)

## Whole runs (\`sphfrac run\`)

\`sphfrac run $SCENE -q --checkpoint-every -1 --summary-json ...\` ($medians), on
up to ${RUN_THREADS:-$(nproc)} OpenMP threads (RUN_THREADS; by default all cores, as a user runs it: each step on
one thread or all of them, whichever \`sphfrac run\` measured faster, see the threads column). Restart
data is off (\`--checkpoint-every -1\`) so that it does not count; a user's run writes it at the
start and every 300 s.

- **paper**: the full paper case, 1 ms of physical time, 2,029 particles, its own output (a frame
  every 20 µs and at the paper's snapshot times).
- **n$MID_COUNT**, **n$LARGE_COUNT**: the same disc at $MID_COUNT and $LARGE_COUNT particles for only
  $(micro "$MID_END") and $(micro "$LARGE_END") of physical time (contact begins at about 0.5 µs; a full
  1 ms would take many minutes at these sizes), with a frame every tenth and fifth of that, so that
  frames can be set against steps.

Wall is the process's (\`/usr/bin/time\`: start-up, scene, every step, output, exit); peak RSS is
\`/usr/bin/time -f %M\`. Particle-steps per second are over the whole run, and over the steps
alone (the solver's clock).

$(section "runs_table($WHOLE)")

At 2,029 particles the peak RSS per particle is mostly fixed start-up memory (the program, its
libraries: HDF5, CGAL, Boost, PLplot, the OpenMP runtime), not particles; the
$(section "$LARGE_COUNT | commas")-particle run and the memory a particle adds between the two sizes
are the figures that scale: **$(section "marginal_rss(\"paper\"; \"n$LARGE_COUNT\") | if . == null then \"not measured\" else (round | commas) + \" bytes per particle\" end")**
(peak RSS difference over particle difference).

### Output against steps

A frame's wall time (HDF5 write and flush, XDMF at the end) against a step's (inside the solver),
from the runs' own accounting (\`sphfrac run\` prints it: "wall time: ... ms a frame = N steps"):

$(section "frame_table($WHOLE)")

### Where a whole run's time goes

Milliseconds per step of each part, and its share of the run (sphfrac's own clock, which starts
at the scene; the process wall above adds program start and exit):

$(section "split_table($WHOLE)")

## Each term's cost: the paper disc for $(micro "$TERMS_END"), one term left out at a time

2,029 particles (serial), from the start of the run; wall time per step inside the solver and
its split by part. Leaving a term out also changes the physics and so the number of steps
(without damage the rock stays intact and viscosity sets the step, not the damage limit); the
per-step cost is what isolates a term. A term left out costs nothing: it is neither allocated nor
run (unit test \`ElasticSolver.LeftOutTermIsNeitherAllocatedNorComputed\`).

$(section "terms_table($TERM_LABELS)")

## Against the targets of issue 6

Computed from the medians above. The speed-up and the per-core rate come from the solver bench;
the paper-disc time and the memory a particle adds from the whole runs.

$(section "targets(\"paper\"; \"n$MID_COUNT\"; \"n$LARGE_COUNT\")")

Raw measurements of this report: \`$OUT_SHOWN/\` (\`solver-bench.json\`, \`machine-bench.json\`, \`runs.jsonl\`, one log per run).
EOF
}

progress "writing $DOC"
: > "$REPORT_ERRORS"
report=$(write_report)
if [[ -s $REPORT_ERRORS ]]; then
  cat "$REPORT_ERRORS" >&2
  echo "performance: the report could not be made; $DOC left as it was" >&2
  exit 1
fi
printf '%s\n' "$report" > "$DOC"
progress "done: $DOC ($(($(date +%s) - T_START)) s)"
