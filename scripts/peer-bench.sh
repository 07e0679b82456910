#!/usr/bin/env bash
# sphfrac beside LAMMPS (PERI package, bond-based PMB) on the paper disc, on this machine:
# wall time to solution at equal particle count and physical time, on 1 and 2 cores, and the
# fragment analysis of both codes' final particles; and a 3D row: a sandstone sphere of diameter
# 100 mm at 100 m/s (bench/peers/sphere.toml against LAMMPS PMB in its native 3D setting,
# bench/peers/lammps/sphere.in), timed over the same short physical time. Writes docs/peer-comparison.md (generated:
# do not edit by hand) and keeps logs, dumps and runs in results/peer/.
# The LAMMPS side is bench/peers/lammps/ (input, parameters, README with every reading).
#
# Knobs (environment): SIZES ("2029 20000 80000"), CORES ("1 2"), END (1e-3 s), SHORT_END (5e-5 s,
# used at and above SHORT_FROM=50000 particles), REPS (3, below REPEAT_BELOW=10000 particles;
# larger sizes run once), ANALYZE_SIZES ("2029 20000"), OUT (results/peer), DOC
# (docs/peer-comparison.md), PEER_NO_BUILD=1 to use an existing build; the 3D row: SIZES_3D
# ("20000 80000"; empty: none) and END_3D (5e-5 s, both codes, every size), once per size and cores.
# Not part of the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
SIZES=${SIZES:-"2029 20000 80000"}
CORES=${CORES:-"1 2"}
END=${END:-1e-3}
SHORT_END=${SHORT_END:-5e-5}
SHORT_FROM=${SHORT_FROM:-50000}
REPS=${REPS:-3}
REPEAT_BELOW=${REPEAT_BELOW:-10000}
ANALYZE_SIZES=${ANALYZE_SIZES:-"2029 20000"}
SIZES_3D=${SIZES_3D-"20000 80000"}
END_3D=${END_3D:-5e-5}
OUT=${OUT:-results/peer}
DOC=${DOC:-docs/peer-comparison.md}
BUILD_DIR=${BUILD_DIR:-build}
SPHFRAC=$ROOT/$BUILD_DIR/cli/sphfrac
LMP_IN=$ROOT/bench/peers/lammps/disc.in
PARAMS=$ROOT/bench/peers/lammps/params.awk
SCENE=cases/paper/disc.toml
LMP_IN_3D=$ROOT/bench/peers/lammps/sphere.in
PARAMS_3D=$ROOT/bench/peers/lammps/params3d.awk
SCENE_3D=bench/peers/sphere.toml

# ------------------------------------------------------------------ set-up
bash scripts/ensure-packages.sh peer-bench lammps openmpi-bin jq
[[ ${PEER_NO_BUILD:-0} == 1 ]] || bash scripts/build.sh > /dev/null
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
RESULTS=$OUT/times.tsv
: > "$RESULTS"
MPIRUN=(mpirun --allow-run-as-root --bind-to none -np 2)

commit=$(git rev-parse --short HEAD)
git diff --quiet HEAD -- sim analysis cli bench scripts cases 2> /dev/null || commit="$commit (with uncommitted changes)"
load_start=$(uptime)
date_start=$(date -u '+%Y-%m-%d %H:%M:%S UTC')
t_bench0=$(date +%s.%N)

end_for() { awk -v n="$1" -v s="$SHORT_FROM" -v a="$END" -v b="$SHORT_END" 'BEGIN { print (n >= s ? b : a) }'; }
reps_for() { (($1 < REPEAT_BELOW)) && echo "$REPS" || echo 1; }
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }

# sphfrac: the paper scene at target_count=N; frames only at the start and the end (LAMMPS too
# writes one dump, at the end). Appends "sphfrac N cores end rep wall steps particles".
# CODE (sphfrac, sphfrac3d) SCENE then the --set arguments that size it.
run_sphfrac_scene() {
  local code=$1 n=$2 cores=$3 end=$4 rep=$5 scene=$6 name="$1-$2-c$3-r$5"
  shift 6
  local t0 t1
  t0=$(now)
  OMP_NUM_THREADS=$cores "$SPHFRAC" run "$scene" -o "$OUT" "$@" --set time.end="$end" \
    --set output.every=0 --set 'output.times=[]' --set "output.name=\"$name\"" > "$OUT/$name.log" 2>&1
  t1=$(now)
  local steps particles
  # from the run's summary line "N particles, S steps to t = ..." (the first line writes 2,029)
  read -r particles steps < <(grep -oE '^[^ ]+: [0-9]+ particles, [0-9]+ steps' "$OUT/$name.log" | head -1 |
    awk '{ print $2, $4 }')
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$code" "$n" "$cores" "$end" "$rep" "$(elapsed "$t0" "$t1")" \
    "$steps" "$particles" >> "$RESULTS"
  # keep the run file of the first 1-core repetition (analysed below), drop the others
  if [[ $cores != 1 || $rep != 1 || $code == sphfrac3d ]]; then rm -rf "$OUT/$name.h5" "$OUT/$name.frames" "$OUT/$name.end.h5" "$OUT/$name.xdmf"; fi
}

run_sphfrac() { run_sphfrac_scene sphfrac "$1" "$2" "$3" "$4" "$SCENE" --set target_count="$1"; }
run_sphfrac_3d() {
  local dx ycs
  read -r dx _ _ _ _ _ _ _ _ ycs < <(awk -v N="$1" -f "$PARAMS_3D")
  run_sphfrac_scene sphfrac3d "$1" "$2" "$3" "$4" "$SCENE_3D" --set spacing="$dx" \
    --set "bodies.0.center=[0.0, $ycs, 0.0]"
}

lammps_cmd() {  # the LAMMPS command line for N particles, end time, dump file, log[, 3d]
  local n=$1 end=$2 dump=$3 log=$4 params=$PARAMS input=$LMP_IN
  [[ ${5:-} == 3d ]] && params=$PARAMS_3D input=$LMP_IN_3D
  local dx count yc c s00 dt kwall link dtcrit steps
  read -r dx count yc c s00 dt kwall link dtcrit _ < <(awk -v N="$n" -f "$params")
  steps=$(awk -v e="$end" -v dt="$dt" 'BEGIN { s = e / dt; printf "%d", (s == int(s) ? s : int(s) + 1) }')
  echo "lmp -in $input -log $log -screen none -var dx $dx -var yc $yc -var c $c -var s00 $s00" \
    "-var dt $dt -var steps $steps -var kwall $kwall -var linkcut $link -var out $dump"
}

run_lammps() {  # N cores end rep[, 3d]
  local n=$1 cores=$2 end=$3 rep=$4 dim=${5:-} code=lammps
  [[ $dim == 3d ]] && code=lammps3d
  local name="$code-$1-c$2-r$4" cmd t0 t1
  cmd=$(lammps_cmd "$n" "$end" "$OUT/$name.dump" "$OUT/$name.log" "$dim")
  t0=$(now)
  if ((cores == 1)); then
    OMP_NUM_THREADS=1 $cmd > /dev/null 2>&1
  else
    OMP_NUM_THREADS=1 "${MPIRUN[@]}" $cmd > /dev/null 2>&1
  fi
  t1=$(now)
  local loop steps particles
  read -r loop steps particles < <(awk '/^Loop time of/ { print $4, $9, $12; exit }' "$OUT/$name.log")
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$code" "$n" "$cores" "$end" "$rep" "$(elapsed "$t0" "$t1")" \
    "$steps" "$particles" "$loop" >> "$RESULTS"
  if [[ $cores != 1 || $rep != 1 || $dim == 3d ]]; then rm -f "$OUT/$name.dump"; fi
}

# ------------------------------------------------------------------ timings
# Sizes in order, each code in turn within a repetition, so a load spike hits both codes alike.
for n in $SIZES; do
  end=$(end_for "$n")
  for cores in $CORES; do
    for ((rep = 1; rep <= $(reps_for "$n"); ++rep)); do
      echo "peer-bench: N=$n cores=$cores end=$end rep=$rep"
      run_sphfrac "$n" "$cores" "$end" "$rep"
      run_lammps "$n" "$cores" "$end" "$rep"
    done
  done
done
for n in $SIZES_3D; do
  for cores in $CORES; do
    echo "peer-bench: 3D N=$n cores=$cores end=$END_3D"
    run_sphfrac_3d "$n" "$cores" "$END_3D" 1
    run_lammps "$n" "$cores" "$END_3D" 1 3d
  done
done

# ------------------------------------------------------------------ analysis cross-check
# sphfrac analyze on sphfrac's own run and on the LAMMPS dump (mass column v_mass2d, link length
# the cluster/atom cut-off), and LAMMPS's cluster/atom clusters counted from the same dump.
ANALYSIS=$OUT/analysis.tsv
: > "$ANALYSIS"
top3() { sort -rn | head -3 | paste -sd, -; }
for n in $ANALYZE_SIZES; do
  [[ -f $OUT/sphfrac-$n-c1-r1.h5 && -f $OUT/lammps-$n-c1-r1.dump ]] || continue
  read -r dx _ _ _ _ _ _ link _ < <(awk -v N="$n" -f "$PARAMS")
  for src in sphfrac lammps; do
    if [[ $src == sphfrac ]]; then
      in=$OUT/sphfrac-$n-c1-r1.h5
      "$SPHFRAC" analyze "$in" -o "$OUT/analysis-sphfrac-$n" --no-plots > "$OUT/analysis-sphfrac-$n.log" 2>&1
    else
      in=$OUT/lammps-$n-c1-r1.dump
      "$SPHFRAC" analyze "$in" -o "$OUT/analysis-lammps-$n" --no-plots --mass-column v_mass2d \
        --link-length "$link" --initial-speed 100 > "$OUT/analysis-lammps-$n.log" 2>&1
    fi
    dir=$OUT/analysis-$src-$n
    j=$dir/summary.json
    sizes=$(awk -F, 'NR > 1 && $3 == 1 { print $2 }' "$dir/fragments.csv" | top3)
    singles=$(awk -F, 'NR > 1 && $2 == 1 { k++ } END { print k + 0 }' "$dir/fragments.csv")
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$n" "sphfrac analyze, $([[ $src == sphfrac ]] && echo "sphfrac run" || echo "LAMMPS dump")" \
      "$(jq -r .input.particle_count "$j")" "$(jq -r .fragment_count "$j")" "$sizes" \
      "$(jq -r .largest_fragment_mass_fraction "$j")" "$(jq -r .debris_mass_fraction "$j")" "$singles" \
      "$(jq -r .mean_damage "$j")" "$(jq -r .thresholds.link_length "$j")" >> "$ANALYSIS"
  done
  # cluster/atom: c_cluster is 0 for damaged (>= 0.99) particles, else the smallest id in its cluster
  awk -v n="$n" -v link="$link" '
    /^ITEM: ATOMS/ { for (k = 3; k <= NF; ++k) col[$k] = k - 2; atoms = 1; next }
    /^ITEM:/ { atoms = 0; next }
    atoms {
      m = $col["v_mass2d"]; total += m; dsum += $col["c_damage"]; ++count
      cl = $col["c_cluster"]
      if (cl == 0) debris += m; else { size[cl]++; mass[cl] += m }
    }
    END {
      frag = 0; singles = 0; big = 0; t1 = t2 = t3 = 0
      for (c in size) {
        if (size[c] >= 2) ++frag; else ++singles
        if (mass[c] > big) big = mass[c]
        if (size[c] < 2) continue
        if (size[c] > t1) { t3 = t2; t2 = t1; t1 = size[c] } else if (size[c] > t2) { t3 = t2; t2 = size[c] } else if (size[c] > t3) t3 = size[c]
      }
      top = t1 ? t1 : ""; if (t2) top = top "," t2; if (t3) top = top "," t3
      printf "%s\tLAMMPS compute cluster/atom\t%d\t%d\t%s\t%.6g\t%.6g\t%d\t%.6g\t%.6g\n", n, count, frag, top,
        big / total, debris / total, singles, dsum / count, link
    }' "$OUT/lammps-$n-c1-r1.dump" >> "$ANALYSIS"
done

load_end=$(uptime)
bench_minutes=$(awk -v a="$t_bench0" -v b="$(now)" 'BEGIN { printf "%.1f", (b - a) / 60 }')

# The time-to-solution rows of CODE_S against CODE_L (times.tsv's first column) for SIZES.
time_rows() {
  local code_s=$1 code_l=$2 sizes=$3 n cores
  for n in $sizes; do
    for cores in $CORES; do
      awk -F'\t' -v n="$n" -v c="$cores" -v cs="$code_s" -v cl="$code_l" '
        function median(a, k,   i, j, t) {
          for (i = 2; i <= k; ++i) for (j = i; j > 1 && a[j - 1] > a[j]; --j) { t = a[j]; a[j] = a[j - 1]; a[j - 1] = t }
          return k % 2 ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2
        }
        function big(x) { return x >= 1e6 ? sprintf("%.2f M", x / 1e6) : sprintf("%.0f k", x / 1e3) }
        function secs(x) { return x >= 100 ? sprintf("%.0f s", x) : sprintf("%.3g s", x) }
        $2 == n && $3 == c && $1 == cs { sw[++ks] = $6; ss[ks] = $7; sp = $8; end = $4 }
        $2 == n && $3 == c && $1 == cl { lw[++kl] = $6; ls[kl] = $7; lp = $8; ll[kl] = $9 }
        END {
          if (!ks || !kl) exit
          s = median(sw, ks); st = median(ss, ks); l = median(lw, kl); lst = median(ls, kl); lo = median(ll, kl)
          printf "| %d / %d | %d | %g ms | %d | %s | %d | %s | %s | %d | %s | %s | **%.2f** | %.2f | %.2f |\n", sp, lp, c,
            end * 1e3, ks, secs(s), st, big(sp * st / s), secs(l), lst, big(lp * lst / l), secs(lo), s / l, st / lst,
            (s / (sp * st)) / (l / (lp * lst))
        }' "$RESULTS"
    done
  done
}

# ------------------------------------------------------------------ the document
lmp -h > "$OUT/lmp-help.txt" 2>&1 || true
lmp_version=$(awk -F' - ' '/^Large-scale/ { $1 = ""; sub(/^ - /, ""); print; exit }' OFS=' - ' "$OUT/lmp-help.txt")
cpu=$(lscpu | awk -F: '/Model name/ { gsub(/^ +/, "", $2); print $2; exit }')
mem=$(awk '/MemTotal/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo)
example_lmp=$(lammps_cmd 20000 "$END" "$OUT/lammps-20000-c1-r1.dump" "$OUT/lammps-20000-c1-r1.log")

{
  cat << EOF
# sphfrac beside LAMMPS (peridynamics) on the paper disc

Generated by \`bash scripts/peer-bench.sh\` — do not edit by hand; rerun it. Issue 6 ("side by
side with a peer"). What the LAMMPS run is and every reading behind it: bench/peers/lammps/README.md.

| | |
|---|---|
| date | $date_start |
| commit | $commit |
| machine | $cpu, $(nproc) cores, $mem, $(uname -sr) |
| LAMMPS | Debian package lammps $(dpkg-query -W -f='${Version}' lammps) (LAMMPS $lmp_version), MPI build, PERI package |
| load at start | \`$load_start\` |
| load at end | \`$load_end\` |
| bench wall time | $bench_minutes min |

The machine is shared: other builds and tests may have run during the bench (see the load
above), and that affects both codes (their runs alternate, each repetition runs both).

## What runs

- **sphfrac**: \`OMP_NUM_THREADS=T build/cli/sphfrac run $SCENE --set target_count=N
  --set time.end=END --set output.every=0 --set 'output.times=[]'\` (the paper case, all its
  physics; frames only at the start and the end). Below 1,024 particles sphfrac runs serial
  whatever T; above, each step runs on one thread or T, whichever it measured faster
  (sim/core/thread_tuner.hpp). Its time step is adaptive (CFL 0.3, damage and force limits).
- **LAMMPS**: \`lmp -in bench/peers/lammps/disc.in -var ...\` on 1 core, \`${MPIRUN[*]} lmp ...\` on 2
  (MPI ranks; the Debian build has no OPENMP package). Bond-based PMB, a one-layer slab for
  plane strain, fixed step 0.8 x the Silling-Askari bound. For example, 20,000 particles:
  \`$example_lmp\`
- Time is the wall time of the whole process (set-up, the run, the final output), median of the
  repetitions. Particle-steps per second = particles x steps / wall time. The ratio is sphfrac's
  time / LAMMPS's time at the same particle count and physical time: below 1 sphfrac is faster.
- Physical time END: $END s; at $SHORT_FROM particles and more $SHORT_END s for both codes (a full
  millisecond at 80,000 particles would take sphfrac an hour or more per run). Repetitions: $REPS below
  $REPEAT_BELOW particles, one above (the larger runs are too long to repeat in the time budget).

## Time to solution

| particles (sphfrac / LAMMPS) | cores | physical time | runs | sphfrac wall | sphfrac steps | sphfrac particle-steps/s | LAMMPS wall | LAMMPS steps | LAMMPS particle-steps/s | LAMMPS loop only | time ratio sphfrac / LAMMPS | = steps ratio | x cost ratio per particle-step |
|---|---|---|---|---|---|---|---|---|---|---|---|---|---|
EOF
  time_rows sphfrac lammps "$SIZES"
  cat << EOF

"LAMMPS loop only" is LAMMPS's own "Loop time" (the steps, without start-up and output); the
ratio uses the whole-process wall time of both. The last two columns split the time ratio into
its two factors (their product is the time ratio, up to the particle counts' ratio): how many more
steps sphfrac takes for the same physical time (its adaptive step: CFL 0.3 of the elastic and
Monaghan's viscous limits, and the damage limit, against LAMMPS's fixed 0.8 of the Silling-Askari
bound), and how much more a particle-step costs it (a tensor stress, its rate, B_i, viscosity and
artificial stress per pair, against one central bond force). Every run: \`$(basename "$OUT")/times.tsv\` (code, N,
cores, end, repetition, wall s, steps, particles[, LAMMPS loop s]); logs beside it.

## 3D: a sandstone sphere

A sphere of diameter 100 mm of the paper's sandstone at 100 m/s onto the rigid plate, both codes
in 3D on the same cubic lattice spacing dx = (pi D^3 / 6 N)^(1/3), over the same $END_3D s of physical
time (contact after 0.5 us), one run per size and core count:
- **sphfrac**: \`$SCENE_3D\` (the paper disc's physics and its flaw reading in 3D, threshold
  mode, V = dx^3; the bench sets \`spacing\` and the centre that puts the lowest particle 50 um clear
  of the plate, as the disc);
- **LAMMPS**: \`bench/peers/lammps/sphere.in\`, PMB in its native setting: simple cubic lattice,
  horizon 3 dx, c = 18 K / (pi delta^4) (the LAMMPS manual's 3D micromodulus; bond-based PD fixes
  Poisson's ratio at 1/4, so it matches K and its shear modulus is 3K/5), critical stretch s00 =
  sphfrac's activation strain at V = dx^3 (the disc's reading), fixed step 0.8 x the
  Silling-Askari bound over the 3D bonds, the same wall spring (bench/peers/lammps/params3d.awk).

| particles (sphfrac / LAMMPS) | cores | physical time | runs | sphfrac wall | sphfrac steps | sphfrac particle-steps/s | LAMMPS wall | LAMMPS steps | LAMMPS particle-steps/s | LAMMPS loop only | time ratio sphfrac / LAMMPS | = steps ratio | x cost ratio per particle-step |
|---|---|---|---|---|---|---|---|---|---|---|---|---|---|
$(time_rows sphfrac3d lammps3d "$SIZES_3D")

Over so short a window both codes' start-up (scene, lattice, neighbour search; the output of the
last frame) weighs more than over the disc's millisecond: the cost ratio per particle-step of the
whole process is an upper bound for the steps alone (compare LAMMPS's loop-only time).

## Fragments of the final particles: the analysis stage on particles no one here produced

Final snapshots of the first 1-core run at $END s. Three labellings:
1. \`sphfrac analyze\` on sphfrac's own run (defaults: damage threshold 0.99, link 1.5 x spacing);
2. \`sphfrac analyze\` on the LAMMPS dump (\`--mass-column v_mass2d --link-length L --initial-speed 100\`,
   L = 1.5 dx, the cut-off given to cluster/atom; damage = \`c_damage\`, the fraction of broken bonds
   from \`compute damage/atom\`);
3. LAMMPS's own \`compute cluster/atom L\` on the dynamic group of particles with damage < 0.99,
   counted from the same dump with awk (c_cluster = 0 marks a damaged particle).

Rows 2 and 3 label the same particles by the same rule (an edge joins two particles closer than L
when both have damage < 0.99), so they must agree: that is the cross-check. Row 1 against row 2 is
physics (two different fracture models), not a check.

| particles | labelling | particles read | fragments (>= 2 particles) | largest three (particles) | largest mass fraction | debris mass fraction (damage >= 0.99) | lone intact particles | mean damage | link length (m) |
|---|---|---|---|---|---|---|---|---|---|
EOF
  awk -F'\t' '{ printf "| %s | %s | %s | %s | %s | %.4f | %.4f | %s | %.3f | %.4g |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10 }' "$ANALYSIS"
  cat << EOF

The two codes' damage is not the same quantity: sphfrac's is the Grady-Kipp scalar D, LAMMPS's
the fraction of a particle's initial bonds that broke, so a LAMMPS particle on a crack face has
damage near 0.5 and stays "intact" under the 0.99 threshold; only particles that lost every bond
are debris. The fragment counts of the two codes therefore measure different things; the check
is rows 2 and 3.
EOF
} > "$DOC"
echo "peer-bench: wrote $DOC ($bench_minutes min)"
