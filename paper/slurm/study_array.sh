#!/bin/bash
# paper/slurm/study_array.sh -- run one study (paper/studies/*.toml) on a Slurm cluster:
# its variants split into N shards run as a job array, then one job, started only when
# every shard has succeeded, that merges them into the table and figures the serial
# `asphalt-dem study STUDY` writes (drivers/study.hpp: shard K holds the variants of
# index i with i mod N = K - 1; the merge refuses shards of another study file, build or N,
# and a missing or duplicate shard).
#
# Usage, on the login node, in the directory the results go under (the study's
# output.directory, or -o DIR, is relative to it; every node must see it):
#   bash paper/slurm/study_array.sh STUDY N [OPTION ...]
#   e.g. bash paper/slurm/study_array.sh paper/studies/loading_speed.toml 10 --quick
# OPTIONs go to every shard and to the merge: --quick, -o DIR, --set KEY=VALUE, --keep-going
# (shards only). It submits
#   sbatch --array=1-N      asphalt-dem study STUDY --shard $SLURM_ARRAY_TASK_ID/N --jobs C OPTION ...
#   sbatch --dependency=afterok:ARRAY   asphalt-dem study STUDY --merge OPTION ...
# with C = the task's SLURM_CPUS_PER_TASK (1 unless SBATCH_OPTIONS asks for more).
# Environment:
#   ASPHALT_DEM     the program (default: asphalt-dem on PATH); give a path every node sees
#   SBATCH_OPTIONS  more sbatch options for both jobs, e.g.
#                   "--partition=short --time=01:00:00 --cpus-per-task=2"
# The same on one machine, with GNU parallel (README.md):
#   parallel asphalt-dem study STUDY --shard {}/4 ::: 1 2 3 4 && asphalt-dem study STUDY --merge
set -euo pipefail

if [ $# -lt 2 ] || ! [[ $2 =~ ^[1-9][0-9]*$ ]]; then
    echo "usage: bash $0 STUDY N [OPTION ...]  (N: the number of shards, a whole number >= 1)" >&2
    exit 2
fi
study=$1
shards=$2
shift 2
program=${ASPHALT_DEM:-asphalt-dem}
read -r -a sbatch_options <<< "${SBATCH_OPTIONS:-}"

# Every option for a shard and for the merge; --keep-going and --jobs are a shard's only.
shard_options=()
merge_options=()
for option in "$@"; do
    shard_options+=("$option")
    [ "$option" = --keep-going ] || merge_options+=("$option")
done
quoted() { printf ' %q' "$@"; }

# The task id is expanded by the batch shell of each task, not here.
shard_command="$(quoted "$program" study "$study") --shard \$SLURM_ARRAY_TASK_ID/$shards --jobs \${SLURM_CPUS_PER_TASK:-1}"
shard_command+="$(quoted ${shard_options[@]+"${shard_options[@]}"})"
array=$(sbatch --parsable --job-name=study-shard --array=1-"$shards" ${sbatch_options[@]+"${sbatch_options[@]}"} \
        --wrap="$shard_command")
array=${array%%;*}   # "jobid;cluster" on a multi-cluster site
merge_command="$(quoted "$program" study "$study" --merge ${merge_options[@]+"${merge_options[@]}"})"
merge=$(sbatch --parsable --job-name=study-merge --dependency=afterok:"$array" ${sbatch_options[@]+"${sbatch_options[@]}"} \
        --wrap="$merge_command")
echo "submitted: shards job array $array (tasks 1-$shards), merge job ${merge%%;*} after all of them succeed"
