#!/usr/bin/env bash
# A 4-case study through a real single-node Slurm cluster (Debian's slurm-wlm and munge, run
# as root): munged, slurmctld and slurmd with a slurm.conf in a temporary folder; then
# `wap study slurm --submit` (an array job and a report job depending on it, afterany); waits
# for both; checks summary.csv and the report; stops the daemons it started.
# Usage: WAP=build/wap bash tests/slurm_test.sh
set -u
tmp=$(mktemp -d /tmp/wap-slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail=0
check() { if [ "$2" -eq 0 ]; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }
host=$(hostname -s)

# munge: a key, and a daemon of our own (root needs --force).
mkdir -p "$tmp/munge" /etc/munge
[ -s /etc/munge/munge.key ] || dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 2>/dev/null
chmod 400 /etc/munge/munge.key
munged --force --socket="$tmp/munge/munge.socket" --pid-file="$tmp/munge/munged.pid" \
  --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/seed" 2>"$tmp/munge/err"
sleep 1
[ -f "$tmp/munge/munged.pid" ] && pids+=("$(cat "$tmp/munge/munged.pid")")

mkdir -p "$tmp/state" "$tmp/spool" "$tmp/log"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=wap
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
SlurmctldPort=16817
SlurmdPort=16818
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -f "$SLURM_CONF"
sleep 2
[ -f "$tmp/slurmctld.pid" ] && pids+=("$(cat "$tmp/slurmctld.pid")")
slurmd -f "$SLURM_CONF"
sleep 3
[ -f "$tmp/slurmd.pid" ] && pids+=("$(cat "$tmp/slurmd.pid")")
for i in $(seq 1 30); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %T 2>/dev/null | grep -q idle; check "single-node cluster is up (sinfo: $(sinfo -h -o %T 2>&1 | head -1))" $?

cat > "$tmp/four.toml" <<'TOML'
name = "four"
[study]
f_ratios = [3.0, 6.0]
realizations = [1, 2]
dx = 0.06
t_end = 2.0
transient_periods = 0.0
ramp_time = 0.5
[[sea_state]]
name = "SS2"
hs_wind = 1.5
TOML
"$WAP" study slurm "$tmp/four.toml" --out "$tmp/study" --time 00:10:00 --submit > "$tmp/submit.log" 2>&1
check "wap study slurm --submit ($(tail -1 "$tmp/submit.log"))" $?
for i in $(seq 1 300); do
  [ -z "$(squeue -h 2>/dev/null)" ] && break
  sleep 2
done
[ -z "$(squeue -h 2>/dev/null)" ]; check "all jobs left the queue" $?
[ "$(grep -c ',finished,' "$tmp/study/summary.csv" 2>/dev/null)" = 4 ]; check "4 cases finished through the array" $?
[ -f "$tmp/study/report/index.html" ]; check "the dependent job wrote the report" $?
if [ $fail -ne 0 ]; then
  echo "--- slurmctld log"; tail -20 "$tmp/log/slurmctld.log" 2>/dev/null
  echo "--- job outputs"; tail -5 "$tmp"/study/slurm/* 2>/dev/null
  echo "slurm test failed"; exit 1
fi
echo "slurm test passed"
