#!/bin/bash
# Joins the refine array's shards and scores the result (docs/scaling.md): ppc_eval merge checks
# that OUT holds every shard of one run exactly once (else it fails, naming the file, and writes
# nothing), writes OUT/merged.csv, then ppc_eval score writes OUT/scores/ and OUT/scores.json.
#   sbatch --dependency=afterok:$REFINE_JOB tools/slurm/merge_score.sbatch
# Environment: PPC_BUILD, DATASET, OUT (the refine array's OUT); optional SPLIT (test), TARGETS,
# SCORE_EXTRA (more score flags, e.g. --obj 1,5 --no-vsd).
#SBATCH --job-name=ppc-merge-score
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=ppc-merge-score-%j.out
set -euo pipefail
: "${PPC_BUILD:?set PPC_BUILD to the build folder}" "${DATASET:?}" "${OUT:?}"
read -ra extra <<< "${SCORE_EXTRA:-}"
"$PPC_BUILD/eval/ppc_eval" merge --out "$OUT/merged.csv" "$OUT"
args=(--dataset "$DATASET" --split "${SPLIT:-test}" --results "$OUT/merged.csv" --json "$OUT/scores.json"
      --out "$OUT/scores")
[[ -n ${TARGETS:-} ]] && args+=(--targets "$TARGETS")
exec "$PPC_BUILD/eval/ppc_eval" score "${args[@]}" "${extra[@]}"
