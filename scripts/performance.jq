# The markdown sections of docs/performance.md, from the measurements scripts/performance.sh makes.
# Inputs (jq --slurpfile): $bench, the Google Benchmark JSON of sphfrac_bench_solver (medians of the
# repetitions; a single repetition when REPS=1), and $runs, one record per `sphfrac run` (its
# --summary-json plus run (its label), rep, process_wall in s and rss_kib from /usr/bin/time).
# Every figure is a median over the repetitions, never a mean.

# ------------------------------------------------------------------ numbers
def median:
  sort | if length == 0 then null
         elif length % 2 == 1 then .[(length - 1) / 2]
         else (.[length / 2 - 1] + .[length / 2]) / 2 end;

# n significant digits, as text with its trailing zeros ("1.00", "0.0500"; "-" for a missing number)
def sig($n):
  if . == null then "-"
  elif . == 0 then "0"
  else (fabs | log10 | floor) as $e0
    | (fabs | . * pow(10; $n - 1 - $e0) | round | log10 | floor) as $up  # 9.996 rounds to 10.0
    | ($e0 + $up - ($n - 1)) as $e | ([$n - 1 - $e, 0] | max) as $d
    | (if . < 0 then "-" else "" end) as $sign
    | (fabs * pow(10; $d) | round | tostring) as $digits
    | if $d == 0 then $sign + $digits
      else ("0" * ([$d + 1 - ($digits | length), 0] | max) // "") + $digits
        | $sign + .[:length - $d] + "." + .[length - $d:] end
  end;
def s3: sig(3);
def commas: tostring | if length > 3 then (.[:-3] | commas) + "," + .[-3:] else . end;
def mega: if . == null then "-" else (. / 1e6 | s3) + " M" end;
def pct: if . == null then "-" else (. | round | tostring) + " %" end;
def row: "| " + join(" | ") + " |";
def verdict($ok): if $ok == null then "not measured" elif $ok then "**met**" else "**not met**" end;

# ------------------------------------------------------------------ the solver bench
# One entry per (particles, threads): median aggregates, or the single run of REPS=1.
def bench_entries:  # the paper disc's (2D)
  [$bench[0].benchmarks[]
   | select(.run_type == "iteration" or .aggregate_name == "median")
   | select(.run_name | startswith("BM_PaperDiscStep/"))
   | (.run_name | capture("particles:(?<n>[0-9]+)/threads:(?<t>[0-9]+)")) as $k
   | . + {n: ($k.n | tonumber), t: ($k.t | tonumber)}]
  | sort_by(.n, .t);
def bench_cv($e):  # the coefficient of variation of the wall time, when there were repetitions
  [$bench[0].benchmarks[] | select(.aggregate_name == "cv" and .run_name == $e.run_name) | .real_time][0];
def bench_at($n; $t): [bench_entries[] | select(.n == $n and .t == $t)][0];
def speedup($n):
  bench_at($n; 1) as $a | bench_at($n; 2) as $b
  | if $a == null or $b == null then null else $a.real_time / $b.real_time end;
# The bench's parts ("%neighbour search", ...; Google Benchmark sorts them by name) in the solver's
# order of a step, as the whole runs list them.
def part_names:
  [bench_entries[0] | keys_unsorted[] | select(startswith("%"))] as $all
  | ([$runs[0].time_by_part[]?.part | "%" + . | select(. as $p | $all | index($p))]) as $ordered
  | $ordered + ($all - $ordered);

def bench_table:
  "| particles | threads | wall per step | spread (CV) | particle-steps / s | pair interactions / s | pairs per particle | bytes per particle (counted arrays) |",
  "|---|---|---|---|---|---|---|---|",
  (bench_entries[] as $e
   | [($e.particles | round | commas), ($e.t | tostring), ($e.real_time | s3) + " ms",
      (bench_cv($e) | if . == null then "-" else . * 100 | pct end),
      ($e["particle_steps/s"] | mega), ($e["pairs/s"] | mega),
      ($e["pairs/s"] / $e["particle_steps/s"] | s3),
      ($e["bytes/particle"] | round | commas) + " B (" + ($e["bytes/particle"] / 1024 | s3) + " KiB)"]
   | row);

def bench_split_table:
  part_names as $names
  | "| particles | threads | " + ($names | map(.[1:]) | join(" | ")) + " |",
    "|---|---|" + ($names | map("---|") | join("")),
    (bench_entries[] as $e
     | [($e.particles | round | commas), ($e.t | tostring)]
       + [$names[] | ($e[.] / 100 * $e.real_time | s3) + " ms (" + ($e[.] | pct) + ")"]
     | row);

def speedup_table:
  "| particles | 1 thread | 2 threads | speed-up 1 → 2 threads | parallel efficiency |",
  "|---|---|---|---|---|",
  ([bench_entries[].n] | unique[] as $n
   | bench_at($n; 1) as $a | bench_at($n; 2) as $b
   | select($a != null and $b != null)
   | [($a.particles | round | commas), ($a.real_time | s3) + " ms", ($b.real_time | s3) + " ms",
      (speedup($n) | sig(3)), (speedup($n) / 2 * 100 | pct)]
   | row);

# ------------------------------------------------------------------ whole runs
# The median record of the runs labelled $name (null when there were none).
def run_median($name):
  [$runs[] | select(.run == $name)] as $r
  | if ($r | length) == 0 then null else
    {run: $name, reps: ($r | length), particles: $r[0].particles, steps: ([$r[].steps] | median),
     frames: $r[0].frames, physical_time: $r[0].physical_time,
     wall: ([$r[].process_wall] | median), wall_min: ([$r[].process_wall] | min),
     wall_max: ([$r[].process_wall] | max), rss_kib: ([$r[].rss_kib] | median),
     rate: ([$r[] | .particles * .steps / .process_wall] | median),
     step_rate: ([$r[] | .particles * .steps / .step_seconds] | median),
     step_ms: ([$r[] | .step_seconds / .steps * 1e3] | median),
     frame_ms: ([$r[] | .frame_seconds / .frames * 1e3] | median),
     frame_steps: ([$r[] | (.frame_seconds / .frames) / (.step_seconds / .steps)] | median),
     output_share: ([$r[] | (.frame_seconds + .row_seconds) / .wall_seconds * 100] | median),
     setup: ([$r[].setup_seconds] | median),
     threaded: ([$r[] | (.parallel_steps // 0) / .steps * 100] | median),
     # ms per step of each part of the run, the solver's parts first
     parts: ([$r[0].time_by_part[].part] as $names
             | [$names[] as $p
                | {part: $p, ms: ([$r[] | (.time_by_part[] | select(.part == $p) | .seconds) / .steps * 1e3] | median)}]
             + [{part: "health checks", ms: ([$r[] | .health_seconds / .steps * 1e3] | median)},
                {part: "time step choice and the rest of the step",
                 ms: ([$r[] | (.step_seconds - .health_seconds - ([.time_by_part[].seconds] | add)) / .steps * 1e3] | median)},
                {part: "frames (output)", ms: ([$r[] | .frame_seconds / .steps * 1e3] | median)},
                {part: "time-series rows (diagnostics)", ms: ([$r[] | .row_seconds / .steps * 1e3] | median)},
                {part: "start-up (scene, particles, output file)", ms: ([$r[] | .setup_seconds / .steps * 1e3] | median)},
                {part: "whole run (sphfrac's own clock)", ms: ([$r[] | .wall_seconds / .steps * 1e3] | median)}])}
    end;
def whole_runs($names): [$names[] | run_median(.) | select(. != null)];
def physical($t): if $t >= 1e-4 then ($t * 1e3 | s3) + " ms" else ($t * 1e6 | s3) + " µs" end;

def runs_table($names):
  "| run | particles | physical time | steps | frames | wall (process, median) | min – max | particle-steps / s (whole run) | particle-steps / s (steps only) | steps threaded | peak RSS | RSS / particle |",
  "|---|---|---|---|---|---|---|---|---|---|---|---|",
  (whole_runs($names)[] as $m
   | [$m.run, ($m.particles | commas), physical($m.physical_time), ($m.steps | commas),
      ($m.frames | tostring), ($m.wall | s3) + " s", ($m.wall_min | s3) + " – " + ($m.wall_max | s3) + " s",
      ($m.rate | mega), ($m.step_rate | mega), ($m.threaded | pct), ($m.rss_kib / 1024 | s3) + " MiB",
      ($m.rss_kib / $m.particles | s3) + " KiB"]
   | row);

# The memory a particle adds: peak RSS between the smallest and the largest whole run.
def marginal_rss($small; $large):
  run_median($small) as $a | run_median($large) as $b
  | if $a == null or $b == null or $b.particles == $a.particles then null
    else ($b.rss_kib - $a.rss_kib) * 1024 / ($b.particles - $a.particles) end;

def frame_table($names):
  "| run | particles | wall per step | wall per frame | one frame = | frames + rows, share of wall | start-up |",
  "|---|---|---|---|---|---|---|",
  (whole_runs($names)[] as $m
   | [$m.run, ($m.particles | commas), ($m.step_ms | s3) + " ms", ($m.frame_ms | s3) + " ms",
      ($m.frame_steps | sig(2)) + " steps", ($m.output_share | sig(2)) + " %", ($m.setup | s3) + " s"]
   | row);

def split_table($names):
  whole_runs($names) as $ms
  | "| part (ms per step) | " + ($ms | map(.run + " (" + (.particles | commas) + ")") | join(" | ")) + " |",
    "|---|" + ($ms | map("---|") | join("")),
    ($ms[0].parts | to_entries[] as $p
     | [$p.value.part] + [$ms[] | .parts[$p.key].ms as $v
                          | ($v | s3) + " (" + ($v / (.parts[-1].ms) * 100 | pct) + ")"]
     | row);

# ------------------------------------------------------------------ terms left out
def terms_table($names):
  "| terms | steps | wall per step | particle-steps / s | split of the step |",
  "|---|---|---|---|---|",
  ($names[] as $l | [$runs[] | select(.run == $l)] as $r | select(($r | length) > 0)
   | run_median($l) as $m
   | [$l | ltrimstr("terms-"), ($m.steps | commas), ($m.step_ms | s3) + " ms", ($m.step_rate | mega),
      ([$m.parts[] | select(.part as $p | $r[0].time_by_part | map(.part) | index($p))
        | .part + " " + (.ms / $m.step_ms * 100 | pct)] | join(", "))]
   | row);

# ------------------------------------------------------------------ the targets of issue 6
def targets($paper; $mid; $large):
  run_median($paper) as $p
  | bench_at(20000; 1) as $b1 | bench_at(20000; 2) as $b2
  | ([bench_entries[].n] | unique | map(select(. >= 20000))) as $big
  | [$big[] | {n: ., s: speedup(.)} | select(.s != null)] as $sp
  | (bench_entries | max_by(.n)) as $bl
  | marginal_rss($paper; $large) as $mr
  | [run_median($paper), run_median($mid)] | map(select(. != null)) as $fr
  | "| target | measured (median) | verdict |",
    "|---|---|---|",
    (["paper disc, 1 ms, under 2 s wall including start-up and output",
      (if $p == null then "-" else ($p.wall | s3) + " s (" + ($p.steps | commas) + " steps of " + ($p.particles | commas) + " particles)" end),
      verdict(if $p == null then null else $p.wall < 2 end)] | row),
    (["at least 3 M particle-steps / s per core at 20,000 particles",
      (if $b1 == null then "-" else ($b1["particle_steps/s"] | mega) + " on 1 thread"
         + (if $b2 == null then "" else "; " + ($b2["particle_steps/s"] / 2 | mega) + " per core on 2" end) end),
      verdict(if $b1 == null then null else $b1["particle_steps/s"] >= 3e6 end)] | row),
    (["2-thread speed-up at least 1.8 at 20,000 particles and above",
      (if ($sp | length) == 0 then "-" else $sp | map((.n | commas) + ": " + (.s | sig(3))) | join("; ") end)
      + (if ($big | index(80000)) == null then " (80,000 not measured)" else "" end),
      verdict(if ($sp | length) == 0 then null else ($sp | all(.s >= 1.8)) end)] | row),
    (["under 1 KiB per particle in 2D: the counted arrays (solver bench, largest size)",
      (if $bl == null then "-" else ($bl["bytes/particle"] | round | commas) + " B at " + ($bl.n | commas) end),
      verdict(if $bl == null then null else $bl["bytes/particle"] < 1024 end)] | row),
    (["under 1 KiB per particle in 2D: peak RSS a particle adds (whole runs, smallest to largest)",
      (if $mr == null then "-" else ($mr | round | commas) + " B" end),
      verdict(if $mr == null then null else $mr < 1024 end)] | row),
    (["output never dominates: a frame costs less than a few (here: 3) steps",
      ($fr | map((.particles | commas) + ": " + (.frame_steps | sig(2)) + " steps") | join("; ")),
      verdict(if ($fr | length) == 0 then null else ($fr | all(.frame_steps < 3)) end)] | row);

# ------------------------------------------------------------------ the roofline
# $machine: the Google Benchmark JSON of sphfrac_bench_machine (medians, or single runs).
def machine_at($name; $t):
  [$machine[0].benchmarks[] | select(.run_type == "iteration" or .aggregate_name == "median")
   | select(.run_name == "\($name)/threads:\($t)/real_time")][0];
def bandwidth($t): machine_at("BM_StreamTriad"; $t)["bytes/s"];
def peak_flops($t): machine_at("BM_MultiplyAdd"; $t)["flops/s"];
def ridge: peak_flops(1) / bandwidth(1) | s3;
def giga: if . == null then "-" else (. / 1e9 | s3) + " G" end;

def machine_table:
  "| threads | memory bandwidth (STREAM triad) | multiply-add rate (SSE2, double) |",
  "|---|---|---|",
  ((1, 2) as $t | [($t | tostring), (bandwidth($t) | giga) + "B/s", (peak_flops($t) | giga) + "flop/s"] | row);

# The 1-thread bench entries' neighbour passes (bench/pass_model.hpp: the counters flops:<part> and
# bytes:<part>, per step), each timed as its share of the step's CPU time.
def pass_parts: ["elasticity", "forces pass", "rates pass"];
def pass_label: {"elasticity": "moment matrix B_i (elasticity)", "forces pass": "forces pass (Pi_ij formed in it)",
                 "rates pass": "rates pass"}[.];
def sphere_entries:  # the 3D peer sphere's
  [$bench[0].benchmarks[]
   | select(.run_type == "iteration" or .aggregate_name == "median")
   | select(.run_name | startswith("BM_SphereStep/"))
   | (.run_name | capture("threads:(?<t>[0-9]+)")) as $k
   | . + {n: .particles, t: ($k.t | tonumber), dim: "3D"}];
def roofline_table:
  "| rock | particles | pass | share of the step | flops per step | compulsory bytes per step | intensity (flop/B) | achieved | attainable (roofline) | achieved / attainable | side of the ridge |",
  "|---|---|---|---|---|---|---|---|---|---|---|",
  ((((bench_entries[] | .dim = "2D disc"), (sphere_entries[] | .dim = "3D sphere")) | select(.t == 1)) as $e
  | pass_parts[] as $part
   | ($e["flops:" + $part]) as $f | ($e["bytes:" + $part]) as $b
   | select($f != null and $b != null)
   | ($e.cpu_time * 1e-3 * $e["%" + $part] / 100) as $time
   | ($f / $b) as $ai
   | ([peak_flops(1), $ai * bandwidth(1)] | min) as $roof
   | [$e.dim, ($e.particles | round | commas), ($part | pass_label), ($e["%" + $part] | pct),
      ($f | mega), ($b / 1e6 | s3) + " MB", ($ai | s3), ($f / $time | giga) + "flop/s",
      ($roof | giga) + "flop/s", ($f / $time / $roof * 100 | pct),
      (if $ai > peak_flops(1) / bandwidth(1) then "arithmetic" else "memory" end)] | row);
