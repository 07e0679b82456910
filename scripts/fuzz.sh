#!/usr/bin/env bash
# Fuzz the scene parser and the snapshot readers (CSV, LAMMPS dump, sphfrac HDF5) with libFuzzer,
# each for a fixed time. Not part of CI (scripts/test.sh); run it after touching a parser.
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET=60] [TARGET ...]    targets: scene csv lammps hdf5
# Builds into build-fuzz (clang, ASan + UBSan). The corpus grows in build-fuzz/corpus/TARGET across
# runs; a crash, sanitizer report or hang is saved as build-fuzz/artifacts/TARGET-* and makes the
# script exit 1. Replay one with: build-fuzz/fuzz/fuzz_TARGET FILE; then turn it into a unit test.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
shift || true
TARGETS=("$@")
((${#TARGETS[@]})) || TARGETS=(scene csv lammps hdf5)
BUILD_DIR=${FUZZ_BUILD_DIR:-build-fuzz}

bash scripts/install-fuzz-deps.sh
mkdir -p "$BUILD_DIR"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DSPHFRAC_FUZZ=ON ${CMAKE_ARGS:-} > "$BUILD_DIR.configure.log" 2>&1 \
  || { cat "$BUILD_DIR.configure.log"; exit 1; }
cmake --build "$BUILD_DIR" -j"$(nproc)" --target fuzz_make_seeds "${TARGETS[@]/#/fuzz_}"

seeds() {  # committed and generated seed inputs per target
  case $1 in
    scene) echo cases/paper cases/validation cases/demo cases/shapes ;;
    hdf5) "$BUILD_DIR/fuzz/fuzz_make_seeds" "$BUILD_DIR/seeds/hdf5" && echo "$BUILD_DIR/seeds/hdf5" fuzz/seeds/hdf5 ;;
    *) echo "fuzz/seeds/$1" ;;
  esac
}

# A report whose first frame outside the sanitizer runtime is in a system library we link but do
# not build (libhdf5 parsing a corrupt file) is that library's bug: it is kept in
# artifacts/library/ and fuzzing goes on. Anything else is ours and fails the script.
first_frame() {
  ASAN_OPTIONS=allocator_may_return_null=1:fast_unwind_on_malloc=0:detect_leaks=${2:-1} \
    "$BUILD_DIR/fuzz/fuzz_$1" "$3" 2>&1 | grep -E '^ +#[0-9]+ ' \
    | grep -vE ' in (__interceptor_|__asan|__ubsan|__sanitizer|__lsan|malloc|calloc|realloc|free|operator new|operator delete)' \
    | head -n 1 || true
}

export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=()
for t in "${TARGETS[@]}"; do
  corpus=$BUILD_DIR/corpus/$t
  mkdir -p "$corpus" "$BUILD_DIR/artifacts/library" "$BUILD_DIR/artifacts/previous"
  mv "$BUILD_DIR"/artifacts/"$t"-* "$BUILD_DIR/artifacts/previous/" 2> /dev/null || true  # earlier runs' findings
  dict=()
  [[ -f fuzz/$t.dict ]] && dict=(-dict="fuzz/$t.dict")
  # libhdf5 1.10 leaks on every corrupt file it fails to open; leaks are checked in the text targets.
  leaks=1
  [[ $t == hdf5 ]] && leaks=0
  log=$BUILD_DIR/fuzz-$t.log
  : > "$log"
  echo "fuzz.sh: $t for ${SECONDS_PER_TARGET} s"
  end=$((SECONDS + SECONDS_PER_TARGET)) library=0
  while ((SECONDS < end)); do  # a library crash stops libFuzzer: start again on the grown corpus
    # shellcheck disable=SC2046
    if ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=$leaks "$BUILD_DIR/fuzz/fuzz_$t" "${dict[@]}" \
        -max_total_time=$((end - SECONDS)) -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
        -artifact_prefix="$BUILD_DIR/artifacts/$t-" "$corpus" $(seeds "$t") >> "$log" 2>&1; then
      continue
    fi
    artifact=$(ls "$BUILD_DIR"/artifacts/"$t"-* 2>/dev/null | head -n 1 || true)
    if [[ -z $artifact ]]; then  # failed without an input to blame: the harness itself
      echo "fuzz.sh: $t: the fuzzer failed (see $log)"
      failed+=("$t")
      tail -n 20 "$log"
      break
    fi
    frame=$(first_frame "$t" "$leaks" "$artifact")
    if [[ $frame == *libhdf5* ]]; then
      library=$((library + 1))
      mv "$artifact" "$BUILD_DIR/artifacts/library/"
    else
      echo "fuzz.sh: $t: finding $artifact"
      echo "  first frame: ${frame:-none (timeout, out of memory or abort: see $log)}"
      failed+=("$t")
      tail -n 40 "$log"
      break
    fi
  done
  runs=$(grep -oE '^stat::number_of_executed_units: *[0-9]+' "$log" | awk '{s += $NF} END {print s + 0}' || true)
  echo "fuzz.sh: $t: ${runs:-0} inputs, $library crashes inside libhdf5 (kept in $BUILD_DIR/artifacts/library)"
done
if ((${#failed[@]})); then
  echo "fuzz.sh: findings in: ${failed[*]} (artifacts in $BUILD_DIR/artifacts)"
  exit 1
fi
echo "fuzz.sh: no findings in our code"
