#!/bin/bash
# A real Slurm cluster of one node on localhost (munged, slurmctld, slurmd started here, as root, from a
# temporary directory; no systemd), an atlas submitted through examples/slurm/submit_atlas.sh as a 4-task
# job array and its dependent merge, compared with the same atlas run unsharded.
#   tests/slurm/test_slurm.sh SNAKESIM_EXE SOURCE_DIR
# Missing Slurm or MUNGE binaries fail the test with the package names, unless SNAKESIM_ALLOW_MISSING_PACKAGES=1
# (an explicit opt-out CI never sets), which skips it (exit 77, ctest SKIP_RETURN_CODE); so does running as a
# user other than root. A daemon that does not start is a failure, with its log.
set -uo pipefail
exe=$(readlink -f "$1") src=$(readlink -f "$2")
for b in munged slurmctld slurmd sbatch sinfo scontrol squeue; do
  if ! command -v "$b" >/dev/null; then
    msg="$b is missing: install the Debian packages 'slurm-wlm' and 'munge' (apt-get install slurm-wlm munge)"
    [[ ${SNAKESIM_ALLOW_MISSING_PACKAGES:-} == 1 ]] && { echo "SKIP: $msg (SNAKESIM_ALLOW_MISSING_PACKAGES=1)"; exit 77; }
    echo "FAIL: $msg (SNAKESIM_ALLOW_MISSING_PACKAGES=1 skips instead)"
    exit 1
  fi
done
if [[ $(id -u) -ne 0 ]]; then echo "SKIP: the daemons run as root here (SlurmUser=root)"; exit 77; fi

state=$(mktemp -d /tmp/snakesim-slurm.XXXXXX)
chmod 700 "$state"
pids=()
fail() {
  echo "FAIL: $*"
  for f in "$state"/*.log; do [[ -f $f ]] && { echo "--- $f"; tail -n 30 "$f"; }; done
  exit 1
}
cleanup() {
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  rm -rf "$state"
}
trap cleanup EXIT

# MUNGE: a fresh key and a socket of our own.
if command -v mungekey >/dev/null; then
  mungekey --create --keyfile="$state/munge.key" >/dev/null 2>&1 || dd if=/dev/urandom of="$state/munge.key" bs=1024 count=1 2>/dev/null
else
  dd if=/dev/urandom of="$state/munge.key" bs=1024 count=1 2>/dev/null
fi
chmod 400 "$state/munge.key"
mkdir -m 700 "$state/munge"
munged --force --foreground --socket="$state/munge/munge.sock" --key-file="$state/munge.key" \
  --pid-file="$state/munge/munged.pid" --log-file="$state/munged.log" --seed-file="$state/munge/seed" >"$state/munged.out.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [[ -S $state/munge/munge.sock ]] && break; sleep 0.1; done
[[ -S $state/munge/munge.sock ]] || fail "munged did not create its socket"

host=$(hostname -s)
port=$((20000 + $$ % 20000))
mkdir -p "$state/ctld" "$state/d"
export SLURM_CONF=$state/slurm.conf
cat > "$SLURM_CONF" <<CONF
ClusterName=snakesim-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$state/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/d
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -i -f "$SLURM_CONF" >"$state/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$state/slurmd.out.log" 2>&1 &
pids+=($!)
idle=""
for _ in $(seq 60); do
  idle=$(sinfo -h -N -o "%T" 2>/dev/null)
  [[ $idle == idle ]] && break
  sleep 1
done
[[ $idle == idle ]] || fail "the node is not idle after 60 s (sinfo: '$idle')"
echo "slurm up: $(sinfo -h -o '%P %D %T %c')"

work=$state/work
mkdir -p "$work"
atlas_args=(--joints 2,5 --times 0 --seeds 1,2 --duration 2)
read -r array merge < <("$src/examples/slurm/submit_atlas.sh" -n 4 -c 1 -e "$exe" case1_right_turn_truth \
  "$work/study" "${atlas_args[@]}") || fail "submit_atlas.sh failed"
[[ -n ${merge:-} ]] || fail "submit_atlas.sh printed no job ids"
echo "submitted array $array and merge $merge"
st=""
for _ in $(seq 300); do
  st=$(scontrol show job "$merge" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
  case $st in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) break ;; esac
  sleep 1
done
scontrol show job "$array" | grep -E "JobId|JobState" | head -n 8
[[ $st == COMPLETED ]] || {
  cat "$work"/study/*.out 2>/dev/null
  fail "the merge job ended as '$st'"
}
for i in 1 2 3 4; do [[ -f $work/study/shard-$i/shard.json ]] || fail "shard $i wrote no shard.json"; done

"$exe" atlas case1_right_turn_truth "${atlas_args[@]}" --out "$work/whole" >"$work/whole.log" 2>&1 ||
  fail "the unsharded atlas failed: $(cat "$work/whole.log")"
mask() {  # the CSV without its wall_seconds column's values
  python3 -c 'import csv,sys
r=list(csv.reader(open(sys.argv[1])))
k=r[0].index("wall_seconds")
for row in r[1:]: row[k]="*"
csv.writer(sys.stdout,lineterminator="\n").writerows(r)' "$1"
}
diff <(mask "$work/whole/atlas.csv") <(mask "$work/study/atlas/atlas.csv") || fail "merged atlas.csv differs"
[[ $(wc -l <"$work/whole/atlas.csv") -eq 7 ]] || fail "atlas.csv has $(wc -l <"$work/whole/atlas.csv") lines, expected 7"
cmp "$work/whole/atlas.md" "$work/study/atlas/atlas.md" || fail "merged atlas.md differs"
echo "PASS: 4 array tasks + merge through Slurm equal the unsharded atlas"
