#!/usr/bin/env bash
# Label `slurm` (opt-in: ./tools/test -L slurm): a real single-node Slurm on localhost runs
# tools/slurm/table1.sbatch over a 4-query sample (2 array tasks, the merge as a dependent job),
# and the merged records are checked. Installs Debian's slurm-wlm and munge if they are missing
# (only when this test runs), starts munged (private socket and key) and slurmctld + slurmd
# (private config, state and ports) in a scratch folder, and stops exactly those daemons at exit.
# Usage: slurm_test.sh HMP_BINARY SOURCE_DIR
set -u
HERE=$(cd "$(dirname "$0")" && pwd)
HMP=$(realpath "$1")
SRC=$(realpath "$2")
TMP=$(mktemp -d /tmp/hmp_slurm.XXXXXX)
chmod 700 "$TMP"
PIDS=()
cleanup() {
  for pid in "${PIDS[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  if [[ ${KEEP_TMP:-0} != 1 ]]; then rm -rf "$TMP"; fi
}
trap cleanup EXIT
cd "$SRC" || exit 2
source "$SRC/tests/cli/expect.sh"
check() {
  local what=$1
  shift
  checks=$((checks + 1))
  if "$@"; then echo "ok: $what"; else echo "FAIL: $what"; failures=$((failures + 1)); fi
}
fail_now() { echo "FAIL: $*"; for f in "$TMP"/*.log; do echo "--- $f"; tail -20 "$f"; done; exit 1; }

# --- packages ------------------------------------------------------------------------------------
need=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if ((${#need[@]})); then
  echo "slurm test: installing ${need[*]}" >&2
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq >/dev/null && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq \
    "${need[@]}" >"$TMP/apt.log" 2>&1 || fail_now "apt-get install ${need[*]} (see $TMP/apt.log)"
fi
for b in munged mungekey slurmctld slurmd sbatch squeue sinfo; do
  command -v "$b" >/dev/null || fail_now "$b not found after installing slurm-wlm and munge"
done

# --- munge: a private daemon ---------------------------------------------------------------------
mkdir -p "$TMP/munge" && chmod 700 "$TMP/munge"
mungekey --create --keyfile="$TMP/munge/munge.key" >/dev/null 2>&1 || fail_now "mungekey"
munged --foreground --force --socket="$TMP/munge/munge.sock" --key-file="$TMP/munge/munge.key" \
  --pid-file="$TMP/munge/munged.pid" --log-file="$TMP/munged.log" \
  --seed-file="$TMP/munge/munge.seed" >"$TMP/munged.out.log" 2>&1 &
PIDS+=($!)
for _ in $(seq 50); do [[ -S $TMP/munge/munge.sock ]] && break; sleep 0.1; done
munge -n --socket="$TMP/munge/munge.sock" | unmunge --socket="$TMP/munge/munge.sock" >/dev/null 2>&1 ||
  fail_now "munged does not answer on $TMP/munge/munge.sock"

# --- slurm: controller and one node on localhost ------------------------------------------------
HOST=$(hostname -s)
CPUS=$(nproc)
PORT=$((17000 + RANDOM % 2000))
mkdir -p "$TMP/state" "$TMP/spool"
export SLURM_CONF=$TMP/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=hmptest
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$TMP/munge/munge.sock
StateSaveLocation=$TMP/state
SlurmdSpoolDir=$TMP/spool
SlurmctldPidFile=$TMP/slurmctld.pid
SlurmdPidFile=$TMP/slurmd.pid
SlurmctldLogFile=$TMP/slurmctld.log
SlurmdLogFile=$TMP/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmdParameters=config_overrides
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=hmptest Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -i -f "$SLURM_CONF" >"$TMP/slurmctld.out.log" 2>&1 &
PIDS+=($!)
slurmd -D -f "$SLURM_CONF" -N "$HOST" >"$TMP/slurmd.out.log" 2>&1 &
PIDS+=($!)
state=""
for _ in $(seq 120); do
  state=$(sinfo -h -o %t 2>/dev/null | head -1)
  [[ $state == idle ]] && break
  sleep 0.5
done
[[ $state == idle ]] || fail_now "the node did not come up idle (state '$state')"
echo "ok: single-node Slurm up on $HOST ($CPUS CPUs, port $PORT)"

# --- the job array and the merge -----------------------------------------------------------------
start=$SECONDS
out=$(HMP_BIN=$HMP HMP_ROOT=$SRC HMP_TABLE1_SHARDS=2 HMP_TABLE1_OUT=$TMP/t1 \
  HMP_TABLE1_ARGS="--world worlds/flat.xml --starts tests/data/table1/flat_starts.yaml --goals goal_ahead --max-expansions 20000" \
  HMP_SBATCH_ARGS="--cpus-per-task=1" "$SRC/tools/slurm/table1.sbatch")
echo "$out"
merge=$(sed -n 's/.* merge \([0-9]*\) .*/\1/p' <<<"$out")
[[ -n $merge ]] || fail_now "no merge job id in '$out'"
for _ in $(seq 1800); do  # up to 15 min
  [[ -z $(squeue -h -j "$merge" 2>/dev/null) ]] && break
  sleep 0.5
done
elapsed=$((SECONDS - start))
echo "slurm test: array + merge finished in $elapsed s"
check "2 shards, 2 records each" test "$(cat "$TMP"/t1/shard_1.jsonl | wc -l) $(cat "$TMP"/t1/shard_2.jsonl | wc -l)" = "2 2"
check "merged: 4 records, every query once, all executed successfully" python3 -c '
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
assert [r["index"] for r in rows] == [0, 1, 2, 3], [r["index"] for r in rows]
assert sorted(r["shard"] for r in rows) == ["1/2", "1/2", "2/2", "2/2"]
assert all(r["success"] for r in rows), [(r["index"], r["status"], r["reason"]) for r in rows]
' "$TMP/t1/all.jsonl"
check "merge log names the records" grep -q "merged 4 records from 2 files" "$TMP/t1/merge.log"
if ((failures)); then for f in "$TMP"/t1/*.log "$TMP"/slurm*.log; do echo "--- $f"; tail -20 "$f"; done; fi
finish
