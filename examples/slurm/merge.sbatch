#!/bin/bash
# The merge of an atlas's shards (atlas.sbatch), queued by submit_atlas.sh with --dependency=afterok on the
# array: $ATLAS_OUT/shard-1 ... shard-N combined into $ATLAS_OUT/atlas (atlas.csv, atlas.md, fig/).
#SBATCH --job-name=snakesim-atlas-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=snakesim-atlas-merge-%j.out
set -euo pipefail
: "${ATLAS_OUT:?set ATLAS_OUT}" "${ATLAS_SHARDS:?set ATLAS_SHARDS}"
shards=()
for ((i = 1; i <= ATLAS_SHARDS; i++)); do shards+=("$ATLAS_OUT/shard-$i"); done
exec "${SNAKESIM:-snakesim}" merge "${shards[@]}" --out "$ATLAS_OUT/atlas"
