#!/usr/bin/env bash
# One shard of a safetrack sweep per task of a Slurm job array. Submit as
#
#   sbatch --array=0-7 assets/slurm/sweep.sbatch SWEEP.toml OUT [FLAGS...]
#
# for 8 shards: task I runs `safetrack sweep SWEEP.toml --shard I/8` (the
# shard comes from SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT) into
# OUT/shard-I/ with as many worker threads as the task has CPUs; FLAGS go to
# `safetrack sweep` (for example --seeds 1000 or --no-timing). Then merge:
#
#   safetrack merge OUT/shard-* --out OUT
#
# Resources: override these defaults on the sbatch command line (-c 8,
# --time 2:00:00, --partition ...). SAFETRACK names the binary (default:
# safetrack on the PATH); it must be reachable from the compute nodes, and
# SWEEP.toml and OUT must be on a file system they share. A task that is
# requeued or resubmitted resumes its shard where it stopped.
#SBATCH --job-name=safetrack-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-(N-1) sweep.sbatch SWEEP.toml OUT [safetrack sweep flags...]" >&2
  exit 2
fi
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "sweep.sbatch: not an array task; submit it with sbatch --array=0-(N-1)" >&2
  exit 2
fi
sweep=$1
out=$2
shift 2

exec "${SAFETRACK:-safetrack}" sweep "$sweep" \
  --out "$out/shard-$SLURM_ARRAY_TASK_ID" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"
