#!/bin/bash
# Submits a snakesim atlas to Slurm: a job array of N shards (atlas.sbatch) and a merge job that starts when
# every shard succeeded (merge.sbatch, sbatch --dependency=afterok:<array>). Prints the two job ids.
#   examples/slurm/submit_atlas.sh [-n SHARDS] [-c CPUS_PER_SHARD] [-e SNAKESIM] SCENARIO OUT_DIR [ATLAS OPTIONS…]
#   examples/slurm/submit_atlas.sh -n 8 case2_right_turn /shared/atlas-case2 --times 0,25,50 --seeds 1,2,3
# The result: OUT_DIR/atlas/atlas.csv, atlas.md and fig/ (the shards stay in OUT_DIR/shard-I).
# Further sbatch options (partition, account, time limit) go into SBATCH_* variables, e.g.
# SBATCH_PARTITION=short, which sbatch reads itself.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
shards=4 cpus=2 exe=${SNAKESIM:-$(command -v snakesim || true)}
while getopts "n:c:e:" opt; do
  case $opt in
    n) shards=$OPTARG ;;
    c) cpus=$OPTARG ;;
    e) exe=$OPTARG ;;
    *) echo "usage: $0 [-n SHARDS] [-c CPUS] [-e SNAKESIM] SCENARIO OUT_DIR [ATLAS OPTIONS...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if [[ $# -lt 2 ]]; then
  echo "usage: $0 [-n SHARDS] [-c CPUS] [-e SNAKESIM] SCENARIO OUT_DIR [ATLAS OPTIONS...]" >&2
  exit 2
fi
[[ -n $exe ]] || { echo "$0: no snakesim on PATH: give -e /path/to/snakesim" >&2; exit 2; }
command -v sbatch > /dev/null ||
  { echo "$0: no sbatch on PATH: run this on a Slurm login node (Debian: apt-get install slurm-client)" >&2; exit 2; }
scenario=$1 out=$2
shift 2
mkdir -p "$out"
out=$(cd "$out" && pwd)
export SNAKESIM=$exe ATLAS_SCENARIO=$scenario ATLAS_OUT=$out ATLAS_SHARDS=$shards ATLAS_ARGS="$*"
array=$(sbatch --parsable --export=ALL --array="1-$shards" --cpus-per-task="$cpus" --chdir="$out" \
  "$here/atlas.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable --export=ALL --dependency="afterok:$array" --kill-on-invalid-dep=yes --chdir="$out" \
  "$here/merge.sbatch")
merge=${merge%%;*}
echo "$array $merge"
