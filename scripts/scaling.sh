#!/usr/bin/env bash
# Strong scaling on this machine (issue 15), written to docs/scaling.md: the 2D paper disc at 80,000
# particles and the 3D sandstone sphere at about 100,000, each over a short window (a few tens of
# steps: the cost of a step, not of a whole run), as 1 process x 1 thread, 1 x 2 threads and
# 2 processes x 1 thread. Each configuration REPEATS times (default 3), alternating, medians quoted;
# the share of a step spent choosing and refreshing ghosts comes from the run's own clocks. Then the
# cost of migration and rebalancing: a spinning disc (tests/parallel/spinning_disc.toml) at 20,000
# particles over 0.1 ms (about 22 degrees, 2,600 steps), whose domains are cut again as it turns.
# Usage: bash scripts/scaling.sh [OUT.md]   (about 8 minutes on 2 quiet cores)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-docs/scaling.md}
REPEATS=${REPEATS:-3}
bash scripts/ensure-packages.sh scaling jq >&2
BUILD_TARGETS=sphfrac bash scripts/build.sh >&2
SPHFRAC=$PWD/build/cli/sphfrac
WORK=$(mktemp -d /tmp/sphfrac-scaling.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
MPI=(mpiexec --oversubscribe --allow-run-as-root)

# name | scene and its settings
CASES=(
  "disc 2D, 80,000 particles|cases/paper/disc.toml --set target_count=80000 --set time.end=2e-6"
  "sphere 3D, 100,000 particles|bench/peers/sphere.toml --set spacing=0.001736 --set bodies.0.center=[0.0,0.0505,0.0] --set time.end=6e-6"
)
CONFIGS=("1 1" "1 2" "2 1")  # processes threads
SPIN="tests/parallel/spinning_disc.toml --set target_count=20000 --set time.end=1e-4"
SPIN_CONFIGS=("1 1" "2 1")

run_one() {  # scene-args processes threads json [output-dir]
  local args=$1 procs=$2 threads=$3 json=$4 out=${5:-$WORK/run}
  # shellcheck disable=SC2086
  if [[ $procs == 1 ]]; then
    OMP_NUM_THREADS=$threads "$SPHFRAC" run $args -o "$out" -q --overwrite --checkpoint-every -1 \
      --set output.every=0 --set 'output.times=[]' --threads "$threads" --summary-json "$json" > /dev/null
  else
    OMP_NUM_THREADS=$threads "${MPI[@]}" -np "$procs" -x OMP_NUM_THREADS "$SPHFRAC" run $args -o "$out" \
      -q --overwrite --checkpoint-every -1 --set output.every=0 --set 'output.times=[]' --threads "$threads" \
      --summary-json "$json" > /dev/null
  fi
}
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

{
  echo "# Strong scaling on one machine"
  echo
  echo "Written by \`bash scripts/scaling.sh\` at $(git rev-parse --short HEAD)$(git diff --quiet || echo ' (with uncommitted changes)') on $(date -u +%Y-%m-%d)."
  echo "Machine: $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')), load before the runs: $(cut -d' ' -f1-3 /proc/loadavg)."
  echo "Each configuration ran $REPEATS times, alternating; the table gives medians of the step time"
  echo "(the run's own clock of Solver::step, process 0's), not of start-up or output."
  echo
} > "$WORK/head.md"

for c in "${CASES[@]}"; do
  name=${c%%|*} args=${c#*|}
  for r in $(seq "$REPEATS"); do
    for cfg in "${CONFIGS[@]}"; do
      read -r procs threads <<< "$cfg"
      echo "$name: $procs process(es) x $threads thread(s), repeat $r" >&2
      run_one "$args" "$procs" "$threads" "$WORK/$(echo "$name" | tr -cd 'a-z0-9')-$procs-$threads-$r.json"
    done
  done
done

for r in $(seq "$REPEATS"); do
  for cfg in "${SPIN_CONFIGS[@]}"; do
    read -r procs threads <<< "$cfg"
    echo "spinning disc: $procs process(es) x $threads thread(s), repeat $r" >&2
    run_one "$SPIN" "$procs" "$threads" "$WORK/spin-$procs-$threads-$r.json"
  done
done

# The machine's own ceiling: two independent one-thread runs at once against one alone (2.0 when
# the two cores are two full cores; less when they share one, or the host is busy).
CEIL_ARGS=${CASES[0]#*|}
for r in $(seq "$REPEATS"); do
  echo "ceiling: one run alone, then two at once, repeat $r" >&2
  run_one "$CEIL_ARGS" 1 1 "$WORK/alone-$r.json"
  (run_one "$CEIL_ARGS" 1 1 "$WORK/pairA-$r.json" "$WORK/runA" &
    run_one "$CEIL_ARGS" 1 1 "$WORK/pairB-$r.json" "$WORK/runB"
    wait)
done

{
  cat "$WORK/head.md"
  alone=$(for f in "$WORK"/alone-*.json; do jq '.step_seconds / .steps_this_run' "$f"; done | median)
  pair=$(for f in "$WORK"/pairA-*.json "$WORK"/pairB-*.json; do jq '.step_seconds / .steps_this_run' "$f"; done | median)
  printf 'The ceiling this machine allowed during the measurement: two independent one-thread runs of the\n'
  printf 'disc at once took %.3g ms a step each, one alone %.3g ms: a throughput of **%.2f** cores (2.00 on\n' \
    "$(echo "1000 * $pair" | bc -l)" "$(echo "1000 * $alone" | bc -l)" "$(echo "2 * $alone / $pair" | bc -l)"
  printf 'two full, idle cores), measured after the table'"'"'s runs. These virtual cores are shared with other\n'
  printf 'machines: where a speed-up below exceeds it (or it exceeds 2), the host'"'"'s load changed between the\n'
  printf 'runs, and every figure here carries that uncertainty.\n\n'


  share_of() {  # part json: its share of the step, in per cent (jq may print 1e-05: no bc on it)
    jq --arg p "$1" '100 * ([.time_by_part[] | select(.part == $p) | .seconds] | add // 0) / .step_seconds' "$2"
  }
  step_figures() {  # json files: sets ms (a step), share (ghost exchange) and cut (rebalance), medians
    ms=$(for f in "$@"; do jq '1000 * .step_seconds / .steps_this_run' "$f"; done | median)
    share=$(for f in "$@"; do share_of "ghost exchange" "$f"; done | median)
    cut=$(for f in "$@"; do share_of rebalance "$f"; done | median)
  }
  echo "| case | processes x threads | particles | steps | ms a step (median) | speed-up over 1 x 1 | ghost exchange share of the step | rebalance share | ghosts at the end (per particle, all processes) |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|---:|"
  for c in "${CASES[@]}"; do
    name=${c%%|*}
    key=$(echo "$name" | tr -cd 'a-z0-9')
    base=""
    for cfg in "${CONFIGS[@]}"; do
      read -r procs threads <<< "$cfg"
      files=("$WORK/$key-$procs-$threads-"*.json)
      step_figures "${files[@]}"
      [[ -n $base ]] || base=$ms
      f=${files[0]}
      printf '| %s | %s x %s | %s | %s | %.3g | %.2f | %.1f %% | %.1f %% | %.2f |\n' "$name" "$procs" "$threads" \
        "$(jq .particles "$f")" "$(jq .steps_this_run "$f")" "$ms" "$(echo "$base / $ms" | bc -l)" \
        "$share" "$cut" "$(jq .ghost_fraction "$f")"
    done
  done
  echo
  echo "**Migration and rebalancing**: the spinning disc, $(jq .particles "$WORK/spin-1-1-1.json") particles, 0.1 ms"
  echo "($(jq .steps_this_run "$WORK/spin-1-1-1.json") steps, about 22 degrees of turn), medians of $REPEATS runs. The domains are cut"
  echo "again when the work grows uneven or the ghosts grow 1.5x (sim/parallel/mpi_halo.hpp, RebalanceRule); the"
  echo "rebalance share is judging the rule, Zoltan's cut and the migration; the search it forces is in the search."
  echo
  echo "| processes x threads | ms a step (median) | speed-up over 1 x 1 | ghost exchange share | rebalance share | ghosts chosen | cuts | particles migrated | ghosts at the end (per particle) |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
  base=""
  for cfg in "${SPIN_CONFIGS[@]}"; do
    read -r procs threads <<< "$cfg"
    files=("$WORK/spin-$procs-$threads-"*.json)
    step_figures "${files[@]}"
    [[ -n $base ]] || base=$ms
    f=${files[0]}
    printf '| %s x %s | %.3g | %.2f | %.1f %% | %.1f %% | %s | %s | %s | %.3f |\n' "$procs" "$threads" "$ms" \
      "$(echo "$base / $ms" | bc -l)" "$share" "$cut" \
      "$(jq .ghost_selections "$f")" "$(jq .recuts "$f")" "$(jq .migrated "$f")" "$(jq .ghost_fraction "$f")"
  done
  echo
  cat docs/scaling-notes.md
} > "$OUT"
echo "wrote $OUT" >&2
