#!/bin/bash
# The Slurm test: a one-node Slurm cluster started in the foreground in a
# scratch folder (munged, slurmctld -D, slurmd -D; no systemd), an array job of
# four tasks running deploy/slurm/versor-render.sbatch, then `versor verify`
# and a byte-for-byte comparison with a one-process render. Every daemon is
# stopped by its own PID at the end, whatever happens.
#
# usage: slurm_array_test.sh VERSOR SCENE SBATCH_SCRIPT SCRATCH
# It needs root (munged and slurmd run as root here) and the Debian packages
# slurm-wlm slurmd slurmctld slurm-client munge, which it installs when they
# are missing. When it cannot have them it fails, saying why: it is never
# skipped quietly.
set -euo pipefail
versor=$(realpath "$1") scene=$(realpath "$2") sbatchScript=$(realpath "$3") scratch=$(realpath -m "$4")

fail() { echo "slurm test: FAILED: $*" >&2; exit 1; }

packages="slurm-wlm slurmd slurmctld slurm-client munge"
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null ||
   ! command -v sbatch >/dev/null; then
    [ "$(id -u)" = 0 ] || fail "Slurm is not installed, and installing it ($packages) needs root"
    apt-get install -y --no-install-recommends $packages >/dev/null ||
        fail "cannot install $packages from the Debian archive"
fi
[ "$(id -u)" = 0 ] || fail "munged and slurmd must run as root in this test; run the suite as root (make test does)"

rm -rf "$scratch"
mkdir -p "$scratch"/{state,spool,log,out,whole}
chmod 700 "$scratch"
pids=()
cleanup() {
    for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
    for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
    rm -f "$scratch/slurmctld.pid" "$scratch/slurmd.pid" "$scratch/munged.pid"
}
trap cleanup EXIT

# Ports of our own, so a test run beside another cluster (or itself) does not collide.
port=$(( 20000 + ($$ % 20000) ))
while ss -ltn 2>/dev/null | grep -q ":$port \|:$((port + 1)) "; do port=$(( port + 2 )); done
host=$(hostname -s)

dd if=/dev/urandom of="$scratch/munge.key" bs=1024 count=1 status=none
chmod 400 "$scratch/munge.key"
munged --foreground --force --key-file="$scratch/munge.key" --socket="$scratch/munge.socket" \
    --pid-file="$scratch/munged.pid" --log-file="$scratch/log/munged.log" --seed-file="$scratch/munged.seed" \
    >"$scratch/log/munged.out" 2>&1 &
pids+=($!)

cat > "$scratch/slurm.conf" <<CONF
ClusterName=versortest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$scratch/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/log/slurmctld.log
SlurmdLogFile=$scratch/log/slurmd.log
NodeName=$host CPUs=2 State=UNKNOWN
PartitionName=versor Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$scratch/slurm.conf"

for _ in $(seq 50); do [ -S "$scratch/munge.socket" ] && break; sleep 0.1; done
[ -S "$scratch/munge.socket" ] || fail "munged did not start: $(tail -5 "$scratch/log/munged.log" 2>/dev/null)"
slurmctld -D -i -f "$SLURM_CONF" >"$scratch/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$scratch/log/slurmd.out" 2>&1 &
pids+=($!)

idle=""
for _ in $(seq 100); do  # the node is idle about 2 s after the daemons start
    idle=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
    [ "$idle" = idle ] && break
    sleep 0.2
done
[ "$idle" = idle ] || fail "the node never became idle (state '$idle'): $(tail -5 "$scratch/log/slurmctld.log" "$scratch/log/slurmd.log" 2>/dev/null)"

common=(--size 64x48 --frames 0-40:2)
job=$(VERSOR="$versor" sbatch --parsable --array=0-3 --cpus-per-task=1 --chdir="$scratch" --output="$scratch/log/task-%a.log" \
    --export=ALL "$sbatchScript" "$scene" "$scratch/out" "${common[@]}") || fail "sbatch refused the job"
echo "slurm test: array job $job submitted"
# Polled here rather than sbatch --wait, which sleeps 2, 8, then 32 s between its polls.
for _ in $(seq 600); do
    [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
    sleep 0.2
done
[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] || fail "the job did not finish in 120 s"
for k in 0 1 2 3; do
    state=$(scontrol show job "${job}_$k" 2>/dev/null | grep -o 'JobState=[A-Z]*' | head -1)
    [ "$state" = JobState=COMPLETED ] || fail "task $k ended as $state: $(cat "$scratch/log/task-$k.log" 2>/dev/null)"
done

"$versor" verify "$scratch/out" --scene "$scene" || fail "versor verify did not find the sequence whole"
for k in 0 1 2 3; do [ -f "$scratch/out/versor-manifest-$k-of-4.json" ] || fail "no manifest from task $k"; done
"$versor" render "$scene" -o "$scratch/whole" -q "${common[@]}" || fail "the one-process render failed"
frames=0
for f in "$scratch/whole"/frame_*.png; do
    cmp -s "$f" "$scratch/out/$(basename "$f")" || fail "$(basename "$f") differs from the one-process render"
    frames=$((frames + 1))
done
[ "$frames" = 21 ] || fail "expected 21 frames, the one-process render made $frames"
[ "$(ls "$scratch/out"/frame_*.png | wc -l)" = 21 ] || fail "the shards made other frames than the one-process render"
echo "slurm test: 4 tasks, 21 frames, verified and identical to a one-process render"
