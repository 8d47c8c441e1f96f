#!/usr/bin/env bash
# Interruptions and determinism of `wap run` (docs/run.md, "what happens when"):
#  - SIGKILL at random moments, then --resume: every output byte-identical to an
#    uninterrupted run (the seed of the moments is printed, so a failure can be replayed);
#  - SIGTERM: a checkpoint, exit 130 and a message; --resume finishes it identically;
#  - 1 and 2 threads give identical bytes; an unwritable output folder is a clear error.
set -u
seed=${WAP_KILL_SEED:-$(date +%s)}
RANDOM=$seed
echo "kill moments seed: $seed (WAP_KILL_SEED=$seed to replay)"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if [ "$2" -eq 0 ]; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
cat > "$tmp/case.toml" <<'TOML'
name = "kill"
[sea_state]
hs_wind = 1.5
[pitch]
f_ratio = 5.0
[simulation]
dx = 0.06
ramp_time = 0.5
t_end = 4.0
checkpoint_every = 20
fields_every = 0.25
TOML
# metrics.json less this session's timings, which differ between runs by nature
results() {
  grep -v -e wall_s -e timed_steps -e steps_at_start -e ns_per_cell -e '"threads"' \
    -e pressure_iterations -e substeps_per_step "$1/metrics.json"
}
same() { # run dir A, run dir B
  cmp -s "$1/timeseries.csv" "$2/timeseries.csv" && cmp -s "$1/fields.pvd" "$2/fields.pvd" &&
    diff -rq "$1/fields" "$2/fields" > /dev/null && diff -rq "$1/body" "$2/body" > /dev/null &&
    diff <(results "$1") <(results "$2") > /dev/null
}
"$WAP" run "$tmp/case.toml" --out "$tmp/ref" --threads 1 > /dev/null 2>&1
check "reference run" $?
"$WAP" run "$tmp/case.toml" --out "$tmp/two" --threads 2 > /dev/null 2>&1
same "$tmp/ref" "$tmp/two"; check "1 and 2 threads give identical bytes" $?
"$WAP" run "$tmp/case.toml" --out "$tmp/again" --threads 1 > /dev/null 2>&1
same "$tmp/ref" "$tmp/again"; check "the same case twice gives identical bytes" $?

for trial in 1 2 3; do
  d="$tmp/k$trial"
  kills=0
  "$WAP" run "$tmp/case.toml" --out "$d" --threads 1 > /dev/null 2>&1 &
  pid=$!
  for round in 1 2; do
    sleep "0.$((RANDOM % 9 + 1))"
    if kill -9 "$pid" 2>/dev/null; then kills=$((kills + 1)); fi
    wait "$pid" 2>/dev/null
    if [ -f "$d/checkpoint/state.bin" ]; then
      "$WAP" run --resume "$d" --threads 1 > /dev/null 2>&1 &
    else
      "$WAP" run "$tmp/case.toml" --out "$d" --threads 1 > /dev/null 2>&1 &
    fi
    pid=$!
  done
  wait "$pid"
  rc=$?
  if [ $rc -ne 0 ]; then "$WAP" run --resume "$d" --threads 1 > /dev/null 2>&1; fi
  same "$tmp/ref" "$d"; check "trial $trial: $kills SIGKILLs, then --resume: identical outputs" $?
done

"$WAP" run "$tmp/case.toml" --out "$tmp/term" --threads 1 > "$tmp/term.out" 2> "$tmp/term.err" &
pid=$!
# Signal it once it is stepping (its handler is installed before the first row): a fixed delay
# let a loaded machine deliver SIGTERM while the process was still starting.
for _ in $(seq 300); do
  [ "$(wc -l < "$tmp/term/timeseries.csv" 2> /dev/null || echo 0)" -ge 3 ] && break
  sleep 0.1
done
kill -TERM "$pid"
wait "$pid"
rc=$?
if [ -f "$tmp/term/metrics.json" ]; then
  echo "skip SIGTERM check (the run finished within a second)"
else
  [ $rc -eq 130 ] && grep -q "checkpoint written" "$tmp/term.err"; check "SIGTERM: exit 130 with a message" $?
  "$WAP" run --resume "$tmp/term" --threads 1 > /dev/null 2>&1
  same "$tmp/ref" "$tmp/term"; check "SIGTERM then --resume: identical outputs" $?
fi

# A prescribed-motion run (the body-fitted solver) keeps checkpoints too: SIGKILL, --resume.
cat > "$tmp/prescribed.toml" <<'TOML'
name = "kill_prescribed"
[flow]
re = 1000
solver = "ogrid"
[body]
shape = "ellipse"
thickness = 0.12
pivot = 0.25
[ogrid]
around = 64
wall_spacing = 4e-3
growth = 1.08
far_field = 10.0
[motion]
kind = "harmonic"
y_amp = 0.3
y_freq = 0.5
angle_amp = 0.2
angle_freq = 0.5
[time]
t_end = 2.0
cfl = 0.4
u_max = 2.5
[output]
every = 3
average_from = 0.3
checkpoint_every = 70
fields_every = 0.2
TOML
"$WAP" run "$tmp/prescribed.toml" --out "$tmp/pref" --threads 1 > /dev/null 2>&1
check "prescribed: reference run" $?
for trial in 1 2; do
  d="$tmp/p$trial"
  kills=0
  "$WAP" run "$tmp/prescribed.toml" --out "$d" --threads 1 > /dev/null 2>&1 &
  pid=$!
  sleep "0.$((RANDOM % 9 + 1))"
  if kill -9 "$pid" 2>/dev/null; then kills=$((kills + 1)); fi
  wait "$pid" 2>/dev/null
  if [ -f "$d/checkpoint/state.bin" ]; then
    "$WAP" run --resume "$d" --threads 1 > /dev/null 2>&1
  else
    "$WAP" run "$tmp/prescribed.toml" --out "$d" --threads 1 > /dev/null 2>&1
  fi
  same "$tmp/pref" "$d"; check "prescribed trial $trial: $kills SIGKILL, then --resume: identical outputs" $?
done

"$WAP" run "$tmp/case.toml" --out /proc/wap-cannot-write > /dev/null 2> "$tmp/err"
rc=$?
[ $rc -ne 0 ] && grep -q "cannot" "$tmp/err" && [ "$(wc -l < "$tmp/err")" -eq 1 ]; check "unwritable folder: one clear line ($(cat "$tmp/err"))" $?
# A full disk, simulated by a file-size limit of 200 kB: a clear error, exit non-zero, no crash.
(ulimit -f 200; exec "$WAP" run "$tmp/case.toml" --out "$tmp/full" --threads 1) > /dev/null 2> "$tmp/full.err"
rc=$?
[ $rc -ne 0 ] && [ $rc -lt 128 ] && grep -q "cannot write" "$tmp/full.err" && [ ! -f "$tmp/full/metrics.json" ]
check "full disk (file-size limit): exit $rc, $(head -c 160 "$tmp/full.err")" $?
# A study whose case fails (this sea state's heave does not fit the domain) marks it failed
# with the reason and goes on with the rest.
cat > "$tmp/study.toml" <<'TOML'
name = "mixed"
[study]
dx = 0.08
t_end = 0.5
ramp_time = 0.2
[[sea_state]]
name = "huge"
hs_wind = 20.0
[[sea_state]]
name = "SS2"
hs_wind = 1.5
TOML
"$WAP" study run "$tmp/study.toml" --out "$tmp/mixed" --jobs 2 > /dev/null 2>&1
rc=$?
grep -q '^huge_bimodal_f5_R1,.*,failed,wap run exited with 2' "$tmp/mixed/summary.csv" &&
  grep -q '^SS2_bimodal_f5_R1,.*,finished,' "$tmp/mixed/summary.csv" && [ $rc -ne 0 ]
check "a failed case is marked with its reason; the others finish" $?
if [ $fail -ne 0 ]; then echo "interruption tests failed"; exit 1; fi
echo "interruption tests passed"
