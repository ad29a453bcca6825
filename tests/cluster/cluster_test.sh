#!/usr/bin/env bash
# The `cluster` test: starts a real single-node Slurm cluster on this machine
# (munged, slurmctld and slurmd on localhost with slurm.conf.in, as root),
# runs a sweep through it (`--engine slurm`: sbatch --array, squeue, then the
# results collected into the study's database), runs the same sweep with the
# local engine, and checks that the two databases hold the same figures for
# every point. The daemons are stopped and the scratch folder removed at the
# end, whatever happens.
#
# Usage: cluster_test.sh BUMPSIM
# (BM_CLUSTER_REGRESS=1: the random-hardware regression instead; see below.)
set -euo pipefail
bumpsim=$1
here=$(cd "$(dirname "$0")" && pwd)
if [[ $(id -u) -ne 0 ]]; then
  echo "cluster test: needs root (it runs slurmd and slurmctld as root)" >&2
  exit 1
fi
for tool in munged munge slurmctld slurmd sbatch squeue sinfo scontrol sqlite3; do
  command -v "$tool" >/dev/null || {
    echo "cluster test: $tool is missing (scripts/setup installs slurm-wlm, munge and sqlite3)" >&2
    exit 1
  }
done
dir=$(mktemp -d /tmp/bm_cluster.XXXXXX)
started_munge=0
cleanup() {
  status=$?
  if [[ -f $dir/slurm.conf ]]; then
    SLURM_CONF=$dir/slurm.conf scontrol shutdown >/dev/null 2>&1 || true
  fi
  for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid"; do
    [[ -f $pidfile ]] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  # The controller saves its state as it stops: wait for both to be gone.
  for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid"; do
    [[ -f $pidfile ]] || continue
    pid=$(cat "$pidfile" 2>/dev/null) || continue  # the daemon may remove it as it stops
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  if [[ $started_munge -eq 1 && -f $dir/munged.pid ]]; then kill "$(cat "$dir/munged.pid")" 2>/dev/null || true; fi
  if [[ $status -ne 0 ]]; then
    for log in "$dir"/*.log; do [[ -f $log ]] && { echo "--- $log"; tail -20 "$log"; } >&2; done
  fi
  rm -rf "$dir"
  exit $status
}
trap cleanup EXIT

# munge: the node's credentials. Use a running munged, else start one.
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  mkdir -p /run/munge && chown munge:munge /run/munge 2>/dev/null || true
  munged --force --pid-file="$dir/munged.pid" 2>/dev/null ||
    runuser -u munge -- munged --force --pid-file="$dir/munged.pid"
  started_munge=1
  for _ in $(seq 50); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
  munge -n | unmunge >/dev/null
fi

# Free ports for the two daemons, so that the test never meets another cluster.
port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
ctld_port=$(port)
d_port=$(port)
node=$(slurmd -C | head -1 | sed 's/^NodeName=[^ ]*/NodeName=localhost/')
mkdir -p "$dir/state" "$dir/spool"
sed -e "s|@DIR@|$dir|g" -e "s|@NODE@|$node|" -e "s|@CTLD_PORT@|$ctld_port|" -e "s|@D_PORT@|$d_port|" \
  "$here/slurm.conf.in" >"$dir/slurm.conf"
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
  sinfo -h -o %T 2>/dev/null | grep -qE '^idle' && break
  sleep 0.2
done
sinfo -h -o %T | grep -qE '^idle' || { echo "cluster test: the node never became idle: $(sinfo 2>&1)" >&2; exit 1; }

# With BM_CLUSTER_REGRESS=1: `regress --random-hardware` through the same
# cluster instead (a task verilates its configuration, minutes the first time).
if [[ ${BM_CLUSTER_REGRESS:-0} == 1 ]]; then
  status=0
  "$bumpsim" regress --random-hardware 2 --seed 1 --scene corners --seeds 1 --engine slurm \
    --out-dir "$dir/rh" >"$dir/regress.out" 2>"$dir/regress.err" || status=$?
  if [[ $status -ne 0 ]] || ! grep -q '^PASS: 2 configurations' "$dir/regress.out"; then
    echo "cluster test: regress exit $status: $(cat "$dir/regress.out" "$dir/regress.err")" >&2
    for log in "$dir/rh/logs"/task-*.out; do [[ -f $log ]] && { echo "--- $log"; tail -5 "$log"; } >&2; done
    exit 1
  fi
  ls "$dir/rh/logs"/task-*.out >/dev/null
  echo "cluster test: 2 random hardware configurations regressed through a single-node Slurm cluster"
  exit 0
fi

study=(--scenes sphere,torus --size 64x64 --sweep microarchitecture.pipes=1,2
       --sweep memory_system.kind=shared --sweep memory_system.l1_bytes=1024,4096)
"$bumpsim" sweep --study "$dir/slurm" --engine slurm --tasks 3 "${study[@]}" >"$dir/slurm.out"
"$bumpsim" sweep --study "$dir/local" --engine local --jobs 2 "${study[@]}" >"$dir/local.out"

# The same figures for every point (the columns that time the host excepted).
query='SELECT idx, scene, label, status, cycles, fragments, fragments_per_cycle,
  texel_requests_per_fragment, memory_bytes_per_fragment, l1_hit_rate_percent,
  memory_busy_percent, stall_ii, stall_credit, stall_memory, verdict, table_bytes,
  error_mean_lsb, error_max_lsb, psnr_db FROM points ORDER BY idx'
slurm_rows=$(sqlite3 "$dir/slurm/study.db" "$query")
local_rows=$(sqlite3 "$dir/local/study.db" "$query")
points=$(printf '%s\n' "$slurm_rows" | grep -c '|ok|' || true)
if [[ $points -ne 8 ]]; then
  echo "cluster test: the Slurm run stored $points of 8 points: $(cat "$dir/slurm.out")" >&2
  exit 1
fi
if [[ "$slurm_rows" != "$local_rows" ]]; then
  echo "cluster test: the Slurm and the local databases differ:" >&2
  diff <(printf '%s\n' "$slurm_rows") <(printf '%s\n' "$local_rows") >&2 || true
  exit 1
fi
grep -q "submitted slurm job" "$dir/slurm.out"
ls "$dir/slurm/logs"/task-*.out >/dev/null
echo "cluster test: 8 points through a single-node Slurm cluster (3 array tasks) equal the local run"
