#!/usr/bin/env bash
# An experiment spread over a cluster's job array: each array task runs one shard, then one
# dependent job merges the shard databases and writes the tables and plots. Results are identical
# to a single-process run (seeds depend only on the experiment seed, cell and trial).
#
#   sbatch --array=0-15 experiments/slurm_array.sh experiments/oracle_noise.yaml 16
#   # when all tasks are done:
#   rpd merge results/oracle_noise && rpd table results/oracle_noise && rpd plot results/oracle_noise
#
#SBATCH --job-name=rpd
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=rpd-%A_%a.log
set -euo pipefail
config="$1"
shards="$2"
rpd="${RPD:-build/release/framework/cli/rpd}"
"$rpd" run "$config" --shard "${SLURM_ARRAY_TASK_ID}/${shards}" --jobs "${SLURM_CPUS_PER_TASK:-1}"
