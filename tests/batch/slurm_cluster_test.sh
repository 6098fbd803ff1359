#!/usr/bin/env bash
# A batch on a real Slurm: starts a single-node cluster on this machine (scripts/slurm-single-node.sh), submits
# a manifest as job arrays with `rigforge batch --slurm`, waits for it, checks the outputs and --status, cancels
# a second batch half-way (scancel), re-submits it and checks that only what was missing ran; then stops the
# daemons it started. Exit 77 (CTest: skipped) with the reason when the daemons cannot run here.
# Usage: slurm_cluster_test.sh RIGFORGE_CLI SOURCE_DIR OUTPUT_DIR MODELS_DIR
set -euo pipefail
cli=$1 source_dir=$2 out=$3 models=$4
cluster=$out/cluster
rm -rf "$out"
mkdir -p "$out"

set +e
started=$(bash "$source_dir/scripts/slurm-single-node.sh" start "$cluster")
status=$?
set -e
if [[ $status -eq 77 ]]; then
  echo "skipped: a single-node Slurm cannot run here (see the line above)"
  exit 77
fi
[[ $status -eq 0 ]] || { echo "FAIL: the cluster did not start (exit $status)"; exit 1; }
eval "$started"
trap 'bash "$source_dir/scripts/slurm-single-node.sh" stop "$cluster" >&2' EXIT

fail() { echo "FAIL: $*"; exit 1; }
# Waits until no task of the given Slurm jobs is in the queue (at most $2 seconds).
wait_for_jobs() {
  local ids=$1 limit=$2 waited=0
  while [[ -n "$(squeue -h -r -j "$ids" -o %i 2>/dev/null)" ]]; do
    ((waited++ < limit * 5)) || fail "Slurm jobs $ids still queued after $limit s: $(squeue -r -j "$ids")"
    sleep 0.2
  done
}
job_ids() { grep -o 'as Slurm job [0-9]*' | awk '{print $4}' | paste -sd, -; }

# 1. A rig of HUMAN.blend, three motions onto it (stage 1) and onto BCN_Epileptic (stage 0), three conversions:
#    10 jobs in two job arrays of at most 4 tasks.
cat >"$out/library.json" <<JSON
{"rigforge": "batch", "version": 1, "name": "library",
 "jobs": [
  {"name": "scans", "rig": {"meshes": ["{models}/BLEND/HUMAN.blend"], "output": "rigged/{mesh}.glb"}},
  {"name": "walks", "retarget": {"motions": ["{models}/BVH/01_0*.bvh", "{models}/BVH/Boxing_Toes.bvh"],
                                 "characters": [{"outputsOf": "scans"}, "{models}/X/BCN_Epileptic.X"],
                                 "output": "out/{character}/{motion}.glb"}},
  {"name": "bvh", "convert": {"inputs": ["{models}/BVH/*.bvh"], "output": "bvh/{input}.glb", "fps": 30}}]}
JSON
submitted=$("$cli" batch "$out/library.json" --slurm --array 4 --models "$models")
echo "$submitted"
ids=$(job_ids <<<"$submitted")
[[ $(tr ',' '\n' <<<"$ids" | wc -l) -eq 2 ]] || fail "expected two arrays (two stages), found '$ids'"
wait_for_jobs "$ids" 240
report=$("$cli" batch "$out/library.json" --status --models "$models")
echo "$report"
grep -q "library: 1[0-9] jobs in 2 stages: 1[0-9] done, 0 failed, 0 stale, 0 missing" <<<"$report" ||
  fail "expected every job done after the arrays ended"
for file in rigged/HUMAN.glb out/HUMAN/01_01.glb out/BCN_Epileptic/Boxing_Toes.glb bvh/01_03.glb; do
  [[ -s "$out/$file" && -s "$out/$file.job.json" ]] || fail "expected $file and its record"
done
tasks=$(ls "$out"/library.batch/slurm/stage-*-*_*.out | wc -l)
[[ $tasks -ge 5 ]] || fail "expected the output of every array task, found $tasks files"
again=$("$cli" batch "$out/library.json" --slurm --models "$models")
grep -q "nothing submitted" <<<"$again" || fail "expected nothing to submit once everything is done: $again"

# 2. Twelve rigs, 6 tasks of 2 jobs, 2 at a time: cancelled once the first job is done, then re-submitted.
mkdir -p "$out/scans"
for i in $(seq -w 1 12); do cp "$models/BLEND/HUMAN.blend" "$out/scans/human-$i.blend"; done
cat >"$out/scans.json" <<JSON
{"rigforge": "batch", "version": 1, "name": "scans",
 "jobs": [{"name": "rig", "rig": {"meshes": ["scans/*.blend"], "output": "rigged/{mesh}.glb"}}]}
JSON
submitted=$("$cli" batch "$out/scans.json" --slurm --array 6)
ids=$(job_ids <<<"$submitted")
for ((i = 0; i < 600; ++i)); do
  grep -qs '"state":"done"' "$out"/scans.batch/logs/*.jsonl && break
  sleep 0.1
done
scancel "$ids"
wait_for_jobs "$ids" 60
partial=$("$cli" batch "$out/scans.json" --status)
echo "$partial"
done_before=$(grep -o '[0-9]* done' <<<"$partial" | head -1 | awk '{print $1}')
missing=$(grep -o '[0-9]* missing' <<<"$partial" | awk '{print $1}')
[[ $done_before -ge 1 && $missing -ge 1 ]] || fail "expected some rigs done and some missing after scancel"
resubmitted=$("$cli" batch "$out/scans.json" --slurm --array 6)
echo "$resubmitted"
# Not done: the missing ones and any the cancel caught part way (stale or failed).
not_done=$((12 - done_before))
grep -q "over 12 jobs ($not_done not done)" <<<"$resubmitted" ||
  fail "expected the $not_done jobs not done ($missing missing) to be re-submitted"
wait_for_jobs "$(job_ids <<<"$resubmitted")" 240
final=$("$cli" batch "$out/scans.json" --status)
echo "$final"
grep -q "12 done, 0 failed, 0 stale, 0 missing" <<<"$final" || fail "expected all 12 rigs done after resuming"
reran=$(cat "$out"/scans.batch/logs/*.jsonl | grep -c '"state":"done"')
stale=$(grep -o '[0-9]* stale' <<<"$partial" | head -1 | awk '{print $1}')
[[ $reran -le $((12 + stale)) ]] ||
  fail "expected no rig made twice but the $stale stale (at most $((12 + stale)) done lines in the logs), found $reran"
echo "PASS: two-stage arrays ran to completion; a cancelled batch resumed with only the jobs not done"
