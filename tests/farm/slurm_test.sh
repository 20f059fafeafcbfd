#!/usr/bin/env bash
# voxsurf on a real Slurm: starts a single-node cluster by hand (slurm_cluster.sh) and runs
#  1. a job array from `voxsurf submit slurm`: every frame byte-identical to one machine's render,
#     `voxsurf verify` clean, one log per task;
#  2. a task killed with SIGKILL mid-frame and one cancelled (SIGTERM) mid-frame, both requeued
#     with `scontrol requeue`: the set completes, byte-identical, with no temporary left;
#  3. mismatched arrays (too few tasks, 0-based) refused by every task before any frame.
# Usage: slurm_test.sh VOXSURF_BINARY BOOTH_DIR WORK_DIR. Exits 77 (ctest SKIP) with the reason
# where Slurm cannot run here (not root, not installed); any other failure fails the test.
set -euo pipefail
VOXSURF=$1
BOOTH=$2
WORK=$3
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/slurm_cluster.sh"

reason=$(slurm_cluster_skip_reason)
if [ -n "$reason" ]; then
  echo "SKIP: Slurm cannot run here: $reason"
  exit $SLURM_TEST_SKIP
fi

rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK"
fail() {
  echo "FAIL: $*" >&2
  slurm_dump_logs
  for f in "$WORK"/*.log; do [ -f "$f" ] && { echo "----- $f" >&2; cat "$f" >&2; }; done
  exit 1
}
trap slurm_cluster_stop EXIT

ms() { echo $(($(date +%s%N) / 1000000)); }
t0=$(ms)
slurm_cluster_start "$WORK/cluster" || fail "the cluster did not start"
echo "cluster up in $(($(ms) - t0)) ms"

SCENE=$BOOTH/flythrough.yaml
FRAMES=1-72x6  # 12 frames
FAST=(--size 32x18 --no-png)
# ~1 s a frame on one thread, so a 6-frame task runs for seconds and signals land mid-frame.
SLOW=(--size 48x27 --no-png --step 0.000005)

# task_pid JOB TASK: the pid of the task's batch step, which is voxsurf itself (the script execs it).
task_pid() {
  local id pid
  id=$(squeue -h -j "$1_$2" -o %A)
  pid=$(scontrol listpids "$id" "$(hostname -s)" | awk '$3 == "batch" {print $1; exit}' || true)
  [ -n "$pid" ] || fail "no pid for task $1_$2: $(scontrol listpids "$id" "$(hostname -s)" 2>&1)"
  [ "$(readlink "/proc/$pid/exe")" = "$(readlink -f "$VOXSURF")" ] || fail "pid $pid of task $1_$2 is not voxsurf"
  echo "$pid"
}
# exit_codes JOB: "task:code" of every finished task of JOB (from slurmctld's records).
exit_codes() {
  scontrol -o show job "$1" | sed -n 's/.*ArrayTaskId=\([0-9]*\) .* ExitCode=\([0-9]*\):\([0-9]*\).*/\1:\2:\3/p' | sort -n
}
# submit_wait SCRIPT [SBATCH OPTIONS]: submits, waits for every task, prints the job id.
submit_wait() {
  local job
  job=$(sbatch --parsable "${@:2}" "$1") || fail "sbatch $*"
  wait_job "$job"
  echo "$job"
}
# wait_job JOB: until no task of JOB is pending or running (at most 120 s).
wait_job() {
  local i
  for i in $(seq 1 2400); do
    [ -z "$(squeue -h -j "$1" -o %i 2>/dev/null)" ] && return 0
    sleep 0.05
  done
  fail "job $1 did not finish: $(squeue -j "$1" 2>&1)"
}
# same_frames DIR REF: every .exr of REF exists in DIR with the same bytes, and DIR has nothing else.
same_frames() {
  local f n=0
  for f in "$2"/*.exr; do
    cmp -s "$f" "$1/$(basename "$f")" || fail "$1/$(basename "$f") differs from the one-machine render"
    n=$((n + 1))
  done
  [ "$(ls "$1" | wc -l)" -eq "$n" ] || fail "$1 holds more than the $n frames: $(ls "$1" | tr '\n' ' ')"
}
count_exr() { ls "$1" 2>/dev/null | grep -c '\.exr$' || true; }

echo "== 1. job array, byte-identical to one machine"
"$VOXSURF" render "$SCENE" --frames $FRAMES "${FAST[@]}" --out ref/f.####.exr --quiet || fail "reference render"
"$VOXSURF" submit slurm "$SCENE" --frames $FRAMES --frames-per-task 3 "${FAST[@]}" --out farm/f.####.exr \
  --script array.sbatch -- --cpus-per-task=1 --time=10 || fail "submit"
grep -q '^#SBATCH --array=1-4$' array.sbatch || fail "array.sbatch: no --array=1-4: $(cat array.sbatch)"
job=$(submit_wait array.sbatch)
[ "$(exit_codes "$job" | tr '\n' ' ')" = "1:0:0 2:0:0 3:0:0 4:0:0 " ] || fail "task exit codes: $(exit_codes "$job")"
same_frames farm ref
for t in 1 2 3 4; do
  grep -q "chunk $t of 4: 3 of 12 frames" "voxsurf-flythrough-${job}_$t.log" || fail "task $t log"
done
"$VOXSURF" verify "$SCENE" --frames $FRAMES "${FAST[@]}" --out farm/f.####.exr >verify.out ||
  fail "verify after the array: $(cat verify.out)"
echo "ok: 12 frames in 4 tasks, byte-identical, verify clean"

echo "== 2. SIGKILL and SIGTERM mid-frame, requeued"
# Images are bit-identical for any thread count, so the reference may use every core.
"$VOXSURF" render "$SCENE" --frames $FRAMES "${SLOW[@]}" --out slowref/f.####.exr --quiet || fail "slow reference"
"$VOXSURF" submit slurm "$SCENE" --frames $FRAMES --frames-per-task 6 "${SLOW[@]}" --threads 1 --out kill/f.####.exr \
  --script kill.sbatch -- --cpus-per-task=1 --time=10 || fail "submit"
job=$(sbatch --parsable kill.sbatch) || fail "sbatch"
# Both tasks running, each with at least one frame written: frames 1-31 are task 1's, 37-67 task 2's.
for i in $(seq 1 1200); do
  one=$(ls kill 2>/dev/null | grep -cE '^f\.00(0[1-9]|1[0-9]|2[0-9]|3[01])\.exr$' || true)
  two=$(ls kill 2>/dev/null | grep -cE '^f\.00(3[7-9]|[4-6][0-9])\.exr$' || true)
  [ "$one" -ge 1 ] && [ "$two" -ge 1 ] && break
  sleep 0.05
done
[ "$one" -ge 1 ] && [ "$two" -ge 1 ] || fail "the tasks did not start writing frames"
pid1=$(task_pid "$job" 1)
pid2=$(task_pid "$job" 2)
kill -KILL "$pid1"
t_term=$(ms)
scancel "${job}_2"  # SIGTERM to the task's processes (then SIGKILL after KillWait=5 s)
while kill -0 "$pid2" 2>/dev/null; do sleep 0.01; done
t_done=$(ms)
wait_job "$job"
written=$(count_exr kill)
[ "$written" -lt 12 ] || fail "both tasks finished before the signals; the frames must be slower"
grep -q "terminated: [0-9]* of 6 frames written; rerun with --resume" "voxsurf-flythrough-${job}_2.log" ||
  fail "task 2 did not stop cleanly on SIGTERM"
stop=$((t_done - t_term))
[ "$stop" -lt 2000 ] || fail "the cancelled task took $stop ms to stop"
[ "$(exit_codes "$job" | tr '\n' ' ')" = "1:0:9 2:143:0 " ] || fail "exit codes after the signals: $(exit_codes "$job")"
# What a SIGKILL during a write leaves: a temporary beside a frame of task 1 (the kill above
# lands mid-render, so none is there by chance).
touch kill/f.0031.exr.tmp-999999-0
# slurmctld delays a requeued job's start by two minutes; a test need not wait for that. Started
# at once, a task can reach slurmd while it still holds the job id as just killed: slurmd then
# refuses the launch ("Job N already killed, do not launch batch job") and the task ends failed
# without running. That refusal is Slurm's, not voxsurf's, so the requeue is repeated (at most
# 5 times) while slurmd's log shows a new one; any other outcome is judged below.
# Only the refused tasks go again: a finished one would rerun with every frame complete.
refusals() { grep -c "already killed, do not launch batch job" "$SLURM_TEST_DIR/log/slurmd.log" || true; }
# A refused task may be left failed or held, so a retry also releases it.
tasks="${job}_1,${job}_2"
for attempt in 1 2 3 4 5; do
  before=$(refusals)
  if [ "$attempt" = 1 ]; then
    scontrol requeue "$tasks" || fail "scontrol requeue $tasks"
  else
    scontrol requeue "$tasks" 2>/dev/null || true
    scontrol release "$tasks" 2>/dev/null || true
  fi
  scontrol update JobId="$tasks" StartTime=now || fail "scontrol update StartTime"
  wait_job "$job"
  [ "$(exit_codes "$job" | tr '\n' ' ')" = "1:0:0 2:0:0 " ] && break
  [ "$(refusals)" -gt "$before" ] || break
  tasks=""
  for t in 1 2; do exit_codes "$job" | grep -qx "$t:0:0" || tasks="${tasks:+$tasks,}${job}_$t"; done
  echo "slurmd refused a requeued launch (attempt $attempt); requeued again: $tasks"
  sleep 1
done
[ "$(exit_codes "$job" | tr '\n' ' ')" = "1:0:0 2:0:0 " ] || fail "exit codes after requeue: $(exit_codes "$job")"
same_frames kill slowref
grep -q "removed 1 stale temporary file" "voxsurf-flythrough-${job}_1.log" || fail "task 1 did not clean up"
grep -q -- "--resume: [1-5] of 6 frames already complete" "voxsurf-flythrough-${job}_1.log" ||
  fail "requeued task 1 did not resume"
grep -q -- "--resume: [1-5] of 6 frames already complete" "voxsurf-flythrough-${job}_2.log" ||
  fail "requeued task 2 did not resume"
"$VOXSURF" verify "$SCENE" --frames $FRAMES "${SLOW[@]}" --out kill/f.####.exr >verify.out ||
  fail "verify after requeue: $(cat verify.out)"
echo "ok: $written of 12 frames survived SIGKILL + SIGTERM (SIGTERM stopped its task in $stop ms); requeue completed the set"

echo "== 3. mismatched arrays are refused before any frame"
for array in 1-3 0-3; do
  rm -rf farm
  job=$(submit_wait array.sbatch --array=$array)
  exit_codes "$job" | grep -qv ':2:0$' && fail "--array=$array: a task did not exit 2: $(exit_codes "$job")"
  [ "$(count_exr farm)" -eq 0 ] || fail "--array=$array wrote frames"
  for log in voxsurf-flythrough-${job}_*.log; do
    grep -q "submit with --array=1-4" "$log" || fail "$log does not say what to submit: $(cat "$log")"
  done
done
echo "ok: --array=1-3 and --array=0-3 refused, nothing written"
echo "PASS"
