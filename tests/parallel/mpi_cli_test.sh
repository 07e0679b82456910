#!/usr/bin/env bash
# `sphfrac run` under mpirun against the run alone, through the command line (ctest, tests/CMakeLists.txt):
#   same RANKS...   the paper disc (every paper term, 600 particles, 0.1 ms) on each rank count
#                   (N, or NxT for N processes of T threads): every frame h5diff-equal to the run alone
#   sphere RANKS... the same for a small 3D sphere
#   tiny RANKS...   the disc at 4 particles: more processes than particles (some hold none)
#   periodic RANKS... a slab periodic in x whose ends collide through the face (ghosts through it)
#   spin RANKS...   a spinning disc: the domains are cut again and particles migrate (the summary
#                   counts the cuts and the migrants), every frame as the run alone's
#   resume          a run on 2 processes stopped by SIGTERM, resumed on 3, and one on 3 stopped and
#                   resumed alone: final frames equal to the uninterrupted run
#   health          a scene that fails a health check (cases/stability/unstable_cfl.toml) on 2
#                   processes: both stop at the same step, the last good frame as the run alone's
#   kill            kill -9 of one process of a 2-process run: the run ends with a message, the
#                   restart data is intact, and resuming on 1 process ends as the uninterrupted run
# Usage: mpi_cli_test.sh SPHFRAC MPIEXEC SOURCE_DIR MODE [RANKS...]
set -euo pipefail
SPHFRAC=$1 MPIEXEC=$2 SRC=$3 MODE=$4
shift 4
WORK=$(mktemp -d /tmp/sphfrac-mpi-cli.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
export OMP_NUM_THREADS=1
MPI=("$MPIEXEC" --oversubscribe --allow-run-as-root)

fail() { echo "FAIL: $*" >&2; exit 1; }
# Same particle data in every frame file of two runs (h5diff exit 0: no difference at all).
same_frames() {
  local a=$1 b=$2 n=0
  for f in "$a"/*.frames/*.h5; do
    h5diff -q "$f" "$b/$(basename "$(dirname "$f")")/$(basename "$f")" || fail "$f differs from the run in $b"
    n=$((n + 1))
  done
  [[ $n -gt 0 ]] || fail "no frames in $a"
  echo "  $n frames identical"
}
# A whole-number value of the summary JSON (no jq on a fresh machine).
json_count() { grep -oE "\"$1\": [0-9]+" "$2" | grep -oE '[0-9]+$'; }
last_frame() { ls "$1"/*.frames/*.h5 | tail -1; }
same_last_frame() {
  local a b
  a=$(last_frame "$1") b=$(last_frame "$2")
  [[ $(basename "$a") == $(basename "$b") ]] || fail "last frames $a and $b are not the same frame"
  h5diff -q "$a" "$b" || fail "last frame $b differs from $a"
  echo "  last frame $(basename "$a") identical"
}

DISC=("$SRC/cases/paper/disc.toml" --set target_count=600 --set time.end=1e-4 --set output.every=2e-5 -q)
SPHERE=("$SRC/tests/parallel/sphere_small.toml" -q)

case "$MODE" in
  same | sphere | tiny | periodic | spin)
    case $MODE in
      same) ARGS=("${DISC[@]}") ;;
      sphere) ARGS=("${SPHERE[@]}") ;;
      tiny) ARGS=("$SRC/cases/paper/disc.toml" --set target_count=4 --set time.end=2e-5 --set output.every=5e-6 -q) ;;
      periodic) ARGS=("$SRC/tests/parallel/periodic_slab.toml" -q) ;;
      spin) ARGS=("$SRC/tests/parallel/spinning_disc.toml" -q) ;;
    esac
    "$SPHFRAC" run "${ARGS[@]}" -o "$WORK/alone" --checkpoint-every -1 > "$WORK/alone.log"
    for spec in "$@"; do  # N processes, or NxT: N processes of T threads each
      n=${spec%x*} threads=1
      [[ $spec == *x* ]] && threads=${spec#*x}
      OMP_NUM_THREADS=$threads "${MPI[@]}" -np "$n" -x OMP_NUM_THREADS "$SPHFRAC" run "${ARGS[@]}" \
        -o "$WORK/np$spec" --checkpoint-every -1 --threads "$threads" \
        --summary-json "$WORK/np$spec.json" > "$WORK/np$spec.log" \
        || { cat "$WORK/np$spec.log"; fail "the run on $spec processes failed"; }
      echo "$spec processes: $(grep -oE '"(ghost_fraction|ghost_selections|recuts|migrated)": [0-9.e+-]+' "$WORK/np$spec.json" | tr '\n' ' ')"
      same_frames "$WORK/alone" "$WORK/np$spec"
      if [[ $MODE == spin && $n -gt 1 ]]; then
        recuts=$(json_count recuts "$WORK/np$spec.json") migrated=$(json_count migrated "$WORK/np$spec.json")
        [[ $recuts -ge 1 && $migrated -gt 0 ]] \
          || fail "the spinning disc on $n processes was cut again $recuts times, $migrated particles migrated"
      fi
    done
    ;;
  resume)
    LONG=("$SRC/cases/paper/disc.toml" --set target_count=600 --set time.end=4e-4 -q)
    "$SPHFRAC" run "${LONG[@]}" -o "$WORK/alone" --checkpoint-every -1 > /dev/null
    # Stop with SIGTERM once restart data exists; mpirun passes it on to every process.
    stop_and_resume() {  # FIRST_RANKS RESUME_RANKS
      local dir=$WORK/r$1to$2
      if [[ $1 == 1 ]]; then
        "$SPHFRAC" run "${LONG[@]}" -o "$dir" --checkpoint-every 0 > "$dir.log" 2>&1 &
      else
        "${MPI[@]}" -np "$1" "$SPHFRAC" run "${LONG[@]}" -o "$dir" --checkpoint-every 0 > "$dir.log" 2>&1 &
      fi
      local pid=$!
      for _ in $(seq 600); do [[ -e $dir/disc.restart.h5 ]] && break; sleep 0.05; done
      sleep 0.5
      kill -TERM "$pid" || true
      wait "$pid" || true
      [[ -e $dir/disc.restart.h5 ]] || { cat "$dir.log"; fail "no restart data after SIGTERM ($1 processes)"; }
      if [[ $2 == 1 ]]; then
        "$SPHFRAC" run --resume "$dir/disc.h5" -q > "$dir.resume.log" 2>&1 || { cat "$dir.resume.log"; fail "resume alone"; }
      else
        "${MPI[@]}" -np "$2" "$SPHFRAC" run --resume "$dir/disc.h5" -q > "$dir.resume.log" 2>&1 \
          || { cat "$dir.resume.log"; fail "resume on $2 processes"; }
      fi
      grep -h "resumed from" "$dir.resume.log" || true
      echo "stopped on $1, resumed on $2:"
      same_last_frame "$WORK/alone" "$dir"
    }
    stop_and_resume 2 3
    stop_and_resume 3 1
    stop_and_resume 1 2
    ;;
  health)
    SCENE=("$SRC/cases/stability/unstable_cfl.toml" -q --checkpoint-every -1)
    code=0
    "$SPHFRAC" run "${SCENE[@]}" -o "$WORK/alone" > "$WORK/alone.log" 2>&1 || code=$?
    [[ $code == 1 ]] || fail "the scene alone should stop with exit code 1, got $code"
    code=0
    "${MPI[@]}" -np 2 "$SPHFRAC" run "${SCENE[@]}" -o "$WORK/np2" > "$WORK/np2.log" 2>&1 || code=$?
    [[ $code != 0 ]] || fail "the run on 2 processes did not stop"
    grep -c "stopped (process" "$WORK/np2.log" | grep -q '^2$' || { cat "$WORK/np2.log"; fail "not both processes stopped"; }
    same_last_frame "$WORK/alone" "$WORK/np2"
    ;;
  kill)
    LONG=("$SRC/cases/paper/disc.toml" --set target_count=600 --set time.end=4e-4 -q)
    "$SPHFRAC" run "${LONG[@]}" -o "$WORK/alone" --checkpoint-every -1 > /dev/null
    dir=$WORK/killed
    "${MPI[@]}" -np 2 "$SPHFRAC" run "${LONG[@]}" -o "$dir" --checkpoint-every 0 > "$dir.log" 2>&1 &
    pid=$!
    for _ in $(seq 600); do [[ -e $dir/disc.restart.h5 ]] && break; sleep 0.05; done
    sleep 0.5
    # One of the two sphfrac processes (the highest pid: not necessarily process 0).
    victim=$(pgrep -f "sphfrac run .*$dir" | grep -v "^$pid\$" | sort -n | tail -1)
    [[ -n $victim ]] || fail "no sphfrac process to kill"
    kill -9 "$victim"
    code=0
    wait "$pid" || code=$?
    [[ $code -ne 0 ]] || fail "the run ended with exit code 0 after one of its processes was killed"
    echo "killed process $victim: mpirun exit code $code; its message:"
    grep -iE "exited|killed|signal|abort" "$dir.log" | head -3 || true
    [[ -e $dir/disc.restart.h5 ]] || fail "restart data lost"
    "$SPHFRAC" run --resume "$dir/disc.h5" -q > "$dir.resume.log" 2>&1 \
      || { cat "$dir.resume.log"; fail "resume after the kill"; }
    same_last_frame "$WORK/alone" "$dir"
    ;;
  *) fail "unknown mode $MODE" ;;
esac
echo "OK"
