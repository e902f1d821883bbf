#!/usr/bin/env bash
# `keyswarm farm slurm --submit` on a real single-node Slurm cluster that this script starts:
# munged, slurmctld and slurmd (Debian's munge and slurm-wlm) with their key, sockets, state, pid
# and log files in a temporary folder, on private ports. Two shots are submitted (one printing its
# job ids as lines, one as JSON); when every job is done, the frames the cluster rendered and the
# manifest its finish job wrote must be byte-identical to a local `keyswarm render`. A third shot
# is submitted with the commands `farm slurm` prints, after its document was deleted: its
# simulation fails, and Slurm cancels the jobs that wait for it. A partition the cluster does not
# have is refused by sbatch, and farm slurm says so with status 1.
# Every daemon and job started here is stopped at the end, whatever happens (trap); each daemon
# also runs under `timeout`, so not even a SIGKILL of this script leaves one running for long.
# The daemons run as the user running the test (root in CI; checked as `nobody` too).
# Exit 77 (CTest's "skipped") only when Slurm or munge is not installed.
set -euo pipefail

keyswarm=${KEYSWARM_EXE:?KEYSWARM_EXE is not set (run through ctest)}
source_dir=${KEYSWARM_SOURCE_DIR:?KEYSWARM_SOURCE_DIR is not set (run through ctest)}
document=$source_dir/resources/examples/letter-s.keyswarm
PATH=$PATH:/usr/sbin:/sbin

for tool in munged slurmctld slurmd sbatch squeue sinfo scancel; do
    if ! command -v "$tool" > /dev/null; then
        echo "SKIP: $tool is not installed (Debian: apt-get install slurm-wlm munge)"
        exit 77
    fi
done

# The whole test must end well inside CTest's timeout, so that this script, not CTest, stops
# the daemons.
deadline=$((SECONDS + 150))
work=$(mktemp -d "${TMPDIR:-/tmp}/keyswarm-slurm.XXXXXX")
export SLURM_CONF=$work/slurm.conf

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

stop_daemons() {
    local status=$? name pid i
    trap - EXIT
    # Jobs first (only this cluster's: SLURM_CONF points at it), so no slurmstepd outlives slurmd.
    if [[ -s $work/slurmctld.bgpid ]]; then
        scancel --full --user="$(id -un)" 2> /dev/null || true
        for ((i = 0; i < 50; ++i)); do
            [[ -z $(squeue -h -o %i 2> /dev/null) ]] && break
            sleep 0.2
        done
    fi
    for name in slurmd slurmctld munged; do
        [[ -s $work/$name.bgpid ]] || continue
        pid=$(< "$work/$name.bgpid")
        kill "$pid" 2> /dev/null || true
        for ((i = 0; i < 50; ++i)); do
            kill -0 "$pid" 2> /dev/null || break
            sleep 0.2
        done
        kill -9 "$pid" 2> /dev/null || true
        wait "$pid" 2> /dev/null || true
    done
    if ((status != 0)); then
        for log in "$work"/slurmctld.log "$work"/slurmd.log "$work"/*/slurm/logs/*.log; do
            [[ -f $log ]] || continue
            echo "---- $log (last lines)" >&2
            tail -n 15 "$log" >&2
        done
    fi
    rm -rf "$work"
    exit "$status"
}
trap stop_daemons EXIT
trap 'exit 130' INT TERM

# Starts a daemon in the foreground of a `timeout` in the background; records the pid to stop.
start() {
    local name=$1
    shift
    timeout --kill-after=5 300 "$@" > "$work/$name.out" 2>&1 &
    echo $! > "$work/$name.bgpid"
}

port_is_free() {
    ! (: < "/dev/tcp/127.0.0.1/$1") 2> /dev/null
}

# ---- munge: its own key, socket, pid and log.
head -c 1024 /dev/urandom > "$work/munge.key"
chmod 600 "$work/munge.key"
start munged munged --foreground --force --key-file="$work/munge.key" --socket="$work/munge.sock" \
    --pid-file="$work/munged.pid" --log-file="$work/munged.log" --seed-file="$work/munge.seed"
for ((i = 0; i < 100; ++i)); do
    [[ -S $work/munge.sock ]] && break
    sleep 0.1
done
[[ -S $work/munge.sock ]] || fail "munged did not start: $(cat "$work/munged.out")"

# ---- Slurm: one node, this machine, all of its CPUs; no accounting.
for ((i = 0; i < 50; ++i)); do
    port=$((20000 + RANDOM % 20000))
    port_is_free "$port" && port_is_free $((port + 1)) && break
done
node=$(hostname -s)
mkdir "$work/state" "$work/spool"
cat > "$SLURM_CONF" << EOF
ClusterName=keyswarmtest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge.sock
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=shots Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
start slurmctld slurmctld -D -f "$SLURM_CONF"
start slurmd slurmd -D -f "$SLURM_CONF"
until [[ $(sinfo -h -n "$node" -o %T 2> /dev/null) == idle ]]; do
    ((SECONDS < deadline)) || fail "the node never became idle: $(sinfo 2>&1)"
    sleep 0.5
done
echo "slurm: node $node idle on port $port"

# ---- Two shots through the cluster.
"$keyswarm" farm slurm "$document" -o "$work/a" --frames 100-107 --size 160x90 --chunk 3 --threads 1 \
    --partition shots --submit > "$work/a.ids" || fail "farm slurm --submit (a) failed"
"$keyswarm" farm slurm "$document" -o "$work/b" --frames 0-1 --size 64x36 --chunk 1 --submit \
    --progress json > "$work/b.ids" || fail "farm slurm --submit --progress json (b) failed"
# A wedge (issue 27): one array task per variation, then the gather job.
wedge_options=(--vary 'seed=1:3' --vary 'settings.look.exposure=1,2' --frames 0-30 --size 48x27 --rank travel)
"$keyswarm" farm slurm "$document" -o "$work/w" --wedge "${wedge_options[@]}" --partition shots --submit \
    > "$work/w.ids" || fail "farm slurm --wedge --submit (w) failed"
cp "$document" "$work/gone.keyswarm"
"$keyswarm" farm slurm "$work/gone.keyswarm" -o "$work/c" --frames 0-3 --chunk 2 > "$work/c.out" ||
    fail "farm slurm (c) failed"
rm "$work/gone.keyswarm"
sed -n 's/^  //p' "$work/c.out" > "$work/c-submit.sh"
[[ $(wc -l < "$work/c-submit.sh") -eq 3 ]] || fail "farm slurm printed no sbatch commands: $(cat "$work/c.out")"
bash "$work/c-submit.sh" > /dev/null || fail "the printed sbatch commands failed: $(cat "$work/c-submit.sh")"
cat "$work/a.ids" "$work/b.ids"
ids=()
for job in simulate render finish; do
    id=$(sed -n "s/^$job \\([0-9][0-9]*\\)\$/\\1/p" "$work/a.ids")
    [[ -n $id ]] || fail "no '$job ID' line in: $(cat "$work/a.ids")"
    ids+=("$id")
    id=$(grep -o "\"$job\":[0-9]*" "$work/b.ids" | cut -d: -f2)
    [[ -n $id ]] || fail "no \"$job\" id in: $(cat "$work/b.ids")"
    ids+=("$id")
done
for job in wedge gather; do
    id=$(sed -n "s/^$job \\([0-9][0-9]*\\)\$/\\1/p" "$work/w.ids")
    [[ -n $id ]] || fail "no '$job ID' line in: $(cat "$work/w.ids")"
    ids+=("$id")
done
[[ $(wc -l < "$work/a.ids") -eq 3 && $(wc -l < "$work/b.ids") -eq 1 ]] || fail "unexpected output"
joblist=$(IFS=,; echo "${ids[*]}")

# Accounting is off: squeue still lists finished jobs (MinJobAge) with their state. The cluster is
# this test's own, so it waits until every job on it is over.
# (Read whole before grep: under pipefail, `squeue | grep -q` fails when grep stops reading early.)
while everything=$(squeue -h -t all -o '%i %j %T') &&
    grep -qvE ' (COMPLETED|FAILED|CANCELLED|TIMEOUT|OUT_OF_MEMORY|NODE_FAIL|DEADLINE)$' <<< "$everything"; do
    ((SECONDS < deadline)) || fail "jobs still not done: $everything"
    sleep 0.5
done
echo "$everything"
states=$(squeue -h -t all -j "$joblist" -o '%i %T')
# a: simulate, 3 render tasks, finish; b: simulate, 2 render tasks, finish; w: 6 wedge tasks,
# gather. All COMPLETED.
[[ $(grep -c ' COMPLETED$' <<< "$states") -eq 16 ]] || fail "not every job completed: $states"

# ---- What the cluster rendered against a local render of the same frames.
check_shot() {
    local shot=$1 frames=$2 size=$3 count=$4 file
    grep -q "farm finish: frames $frames are whole" "$work/$shot"/slurm/logs/finish-*.log ||
        fail "$shot: the finish job did not confirm the frames"
    "$keyswarm" render "$document" -o "$work/$shot-local" --frames "$frames" --size "$size" --progress none ||
        fail "$shot: the local render failed"
    [[ $(find "$work/$shot/frames" -name '*.png' | wc -l) -eq $count ]] || fail "$shot: not $count PNG frames"
    for file in "$work/$shot-local"/*; do
        cmp "$file" "$work/$shot/frames/${file##*/}" || fail "$shot: ${file##*/} differs from the local render"
    done
    [[ -f $work/$shot-local/manifest.json ]] || fail "$shot: no local manifest"
}
check_shot a 100-107 160x90 8
check_shot b 0-1 64x36 2
[[ $(find "$work/a/slurm/logs" -name 'render-*.log' | wc -l) -eq 3 ]] || fail "a: not 3 render task logs"
# w: the ranking the cluster gathered is the local wedge's, byte for byte, and so is its sheet.
[[ $(find "$work/w/slurm/logs" -name 'wedge-*.log' | wc -l) -eq 6 ]] || fail "w: not 6 wedge task logs"
"$keyswarm" wedge "$document" -o "$work/w-local" "${wedge_options[@]}" 2> /dev/null || fail "w: the local wedge failed"
for file in wedge.json contact_sheet.png; do
    cmp "$work/w-local/$file" "$work/w/$file" || fail "w: $file differs from the local wedge"
done

# c: the simulation failed on the missing document; what waited for it was cancelled, not left
# pending for ever (--kill-on-invalid-dep), and nothing was drawn.
for expected in 'keyswarm-simulate-gone FAILED' 'keyswarm-render-gone CANCELLED' 'keyswarm-finish-gone CANCELLED'; do
    grep -q " $expected\$" <<< "$everything" || fail "c: no '$expected' in: $everything"
done
grep -q 'gone.keyswarm: no such file' "$work"/c/slurm/logs/simulate-*.log || fail "c: the simulation log says nothing"
[[ ! -e $work/c/frames ]] || fail "c: frames were drawn without a cache"

# A partition the cluster does not have: sbatch refuses it, farm slurm ends with status 1.
set +e
"$keyswarm" farm slurm "$document" -o "$work/d" --chunk 50 --partition nowhere --submit 2> "$work/d.err"
status=$?
set -e
((status == 1)) || fail "d: status $status for a partition sbatch refuses"
grep -q 'sbatch .*/d/slurm/simulate.sh: .*invalid partition' "$work/d.err" || fail "d: $(cat "$work/d.err")"
# Issue 29: '#' in the farm folder. Slurm cut "#SBATCH --output=.../notes.txt#v2/slurm/logs/..." at
# '#', so every job's log overwrote the user's notes.txt beside the folder. Refused before sbatch:
# status 2, one line naming -o and the '#', notes.txt untouched, no job submitted.
mkdir "$work/e"
echo "the user's own notes" > "$work/e/notes.txt"
before_jobs=$(squeue -h -t all -o %i | wc -l)
set +e
"$keyswarm" farm slurm "$document" -o "$work/e/notes.txt#v2" --frames 0-1 --chunk 1 --submit 2> "$work/e.err"
status=$?
set -e
((status == 2)) || fail "e: status $status for -o with '#': $(cat "$work/e.err")"
[[ $(wc -l < "$work/e.err") -eq 1 ]] && grep -q "^keyswarm: -o: .*'#'" "$work/e.err" || fail "e: $(cat "$work/e.err")"
[[ $(cat "$work/e/notes.txt") == "the user's own notes" ]] || fail "e: notes.txt was overwritten"
[[ ! -e "$work/e/notes.txt#v2" ]] || fail "e: the folder was made"
[[ $(squeue -h -t all -o %i | wc -l) -eq $before_jobs ]] || fail "e: a job was submitted"

echo "PASS: the frames and manifests rendered through Slurm are byte-identical to a local render;"
echo "PASS: a failed simulation cancels its chunks and finish; a refused submission is status 1;"
echo "PASS: a farm folder with '#' is refused (status 2) and the file beside it is untouched"
echo "PASS: a wedge through Slurm (an array task per variation, a gather) ranks as a local wedge"
