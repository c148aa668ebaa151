#!/bin/sh
# The 1,000-episode evaluations of the README's "Robots that learn" table, one at a time, on 2
# processes, niced (the machine is shared). Every run uses seed 100 (no policy was trained or
# chosen on it), so the scripted and the trained policy of a row meet the same episodes.
#   sh scripts/envs_eval_queue.sh [JOB[:FIRST:N] ...]
# JOB is one of the names below; FIRST:N plays episodes FIRST .. FIRST+N-1 only (a long run in
# pieces; default 0:1000). Rows go to data/policies/eval/JOB.FIRST.json; scripts/envs_paired_table.py
# joins the pieces and pairs the runs.
set -e
cd "$(dirname "$0")/.."
PY=${PY:-python}
SEED=${SEED:-100}
W=${W:-2}
run() {
  name=$1; first=$2; n=$3; shift 3
  out=$(printf "data/policies/eval/%s.%04d.json" "$name" "$first")
  echo "== $name: ballthrow evaluate $* -n $n --first $first --seed $SEED --workers $W --rows $out ($(date -u +%H:%M:%S))"
  nice -n 15 $PY -m ballthrow evaluate "$@" -n "$n" --first "$first" --seed "$SEED" --workers "$W" --rows "$out"
}
for spec in ${*:-keeper-scripted keeper-trained catch-150ms-scripted catch-150ms-trained catch-scripted catch-trained catch-150ms-policy-at-20ms bat-scripted bat-trained}; do
  job=${spec%%:*}
  case $spec in *:*:*) range=${spec#*:}; first=${range%%:*}; n=${range#*:} ;; *) first=0; n=1000 ;; esac
  case $job in
    keeper-scripted) run "$job" "$first" "$n" keeper ;;
    keeper-trained) run "$job" "$first" "$n" keeper data/policies/keeper.npz --engine-baseline ;;
    catch-scripted) run "$job" "$first" "$n" catch ;;
    catch-150ms-scripted) run "$job" "$first" "$n" catch --latency "150 ms" ;;
    catch-trained) run "$job" "$first" "$n" catch data/policies/catch.npz ;;
    catch-150ms-policy-at-20ms) run "$job" "$first" "$n" catch data/policies/catch-150ms.npz --latency "20 ms" ;;
    catch-150ms-trained) run "$job" "$first" "$n" catch data/policies/catch-150ms.npz --latency "150 ms" ;;
    bat-scripted) run "$job" "$first" "$n" bat ;;
    bat-trained) run "$job" "$first" "$n" bat data/policies/bat.npz ;;
    *) echo "unknown job $job"; exit 2 ;;
  esac
done
echo "== done ($(date -u +%H:%M:%S))"
