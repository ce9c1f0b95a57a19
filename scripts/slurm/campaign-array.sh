#!/usr/bin/env bash
# Submits a vibcon campaign to a SLURM cluster as a job array: N shards, each running every N-th
# point into one shared run cache, then a merge job that starts once every shard has ended and
# writes the dataset (and its run manifest). A shard killed by the scheduler (time limit,
# preemption) is simply submitted again: it reads its finished points from the cache and
# resumes the one it was in from its checkpoint (embedded engine).
#
# Usage: scripts/slurm/campaign-array.sh CAMPAIGN.toml DATASET.json N [embedded|liggghts]
# Environment: VIBCON_CACHE_DIR (required: a folder every node sees, e.g. on /scratch),
# VIBCON_SLURM_PARTITION, VIBCON_SLURM_TIME (per shard, default 24:00:00), VIBCON_SLURM_NP
# (LIGGGHTS: MPI ranks per point, default 16), VIBCON_SLURM_MODULES (modules to load, e.g.
# "liggghts/3.8 openmpi"). Edit the #SBATCH lines below for anything else your site needs.
set -eu
campaign=$1 dataset=$2 shards=$3 engine=${4:-embedded}
: "${VIBCON_CACHE_DIR:?set VIBCON_CACHE_DIR to a cache folder every node can read and write}"
partition=${VIBCON_SLURM_PARTITION:+--partition=$VIBCON_SLURM_PARTITION}
time_limit=${VIBCON_SLURM_TIME:-24:00:00}
modules=${VIBCON_SLURM_MODULES:-}
np=${VIBCON_SLURM_NP:-16}
mkdir -p "$VIBCON_CACHE_DIR" slurm-logs
# Bad shard counts and campaign files fail here, before anything is queued.
vibcon campaign "$campaign" --shard "1/$shards" --list > /dev/null

if [ "$engine" = liggghts ]; then
  # One point at a time per shard, LIGGGHTS over MPI on the shard's tasks: mpirun inside the
  # allocation starts the ranks where SLURM placed them.
  resources="--ntasks=$np --cpus-per-task=1"
  run_point="vibcon campaign $campaign --engine liggghts --np $np --shard \$SLURM_ARRAY_TASK_ID/$shards"
  merge_engine="--engine liggghts --np $np"
else
  # The embedded engine is one process per point; its OpenMP threads use the shard's CPUs.
  resources="--ntasks=1 --cpus-per-task=2"
  run_point="vibcon campaign $campaign --threads \$SLURM_CPUS_PER_TASK --shard \$SLURM_ARRAY_TASK_ID/$shards"
  merge_engine=""
fi

array_job=$(sbatch --parsable $partition --job-name=vibcon-shards --array="1-$shards" \
  --time="$time_limit" $resources --output=slurm-logs/shard-%a.out --export=ALL \
  --wrap="${modules:+module load $modules && }$run_point")
# afterany: the merge runs even when a shard failed, and then names the points still missing.
sbatch $partition --job-name=vibcon-merge --dependency="afterany:$array_job" --time=00:30:00 \
  --ntasks=1 --output=slurm-logs/merge.out --export=ALL \
  --wrap="${modules:+module load $modules && }vibcon campaign $campaign $merge_engine --merge -o $dataset --manifest ${dataset%.json}-manifest.json"
echo "submitted shards $array_job (1-$shards) and their merge; logs in slurm-logs/"
