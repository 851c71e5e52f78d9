#!/bin/sh
# The attacker's scoring figure (issue 8, docs/playing.md): robot_sim
# --controller attacker for seeds 1..N (each seed another start of robot
# and ball, host/sim/play_start.hpp), 120 s each, JOBS at a time; prints
# each seed's result and "scored K/N".
#   tools/play_seeds.sh [ROBOT_SIM] [N] [EXTRA robot_sim ARGS...]
#   e.g. tools/play_seeds.sh build/host/robot_sim 10
set -eu
SIM=${1:-build/host/robot_sim}
N=${2:-10}
[ $# -ge 2 ] && shift 2 || shift $#
JOBS=${JOBS:-2}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
seq 1 "$N" | EXTRA="$*" xargs -P "$JOBS" -I SEED sh -c '
  # shellcheck disable=SC2086
  "$0" --controller attacker --seed SEED --duration 120 --summary "'"$OUT"'/SEED.json" $EXTRA > /dev/null 2>&1 || true' "$SIM"
SCORED=0
for S in $(seq 1 "$N"); do
  F="$OUT/$S.json"
  if [ ! -s "$F" ]; then echo "seed $S: no summary (robot_sim failed)"; continue; fi
  field() { sed -n "s/^ *\"$1\": *\([^,]*\),*$/\1/p" "$F" | head -1; }
  if [ "$(field scored)" = true ]; then SCORED=$((SCORED + 1)); fi
  echo "seed $S: scored $(field scored) at $(field time_to_score_s) s, falls $(field falls), walked $(field distance_walked_m) m, real time x$(field real_time_factor)"
done
echo "scored $SCORED/$N"
