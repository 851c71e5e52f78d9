#!/bin/sh
# The walk's push matrix (docs/walking.md): robot_sim walking at --vx 0.3,
# one push each from behind (+x), the front (-x), the right (+y) and the
# left (-y), at several phases of a step (T = 5.0 .. 5.2 s), per impulse
# (PUSH_TIMES, PUSH_DIRS, JOBS override). PUSH_FRAME=robot pushes along the
# robot's own heading (x forward, y left; --push T:F:robot), the default
# (world) along the field's axes: the walk starts facing 45 deg, so there
# +x is a push from behind and the left, +y from behind and the right;
# prints survived/total per impulse and per direction. PUSH_DURATION (s,
# default 0) spreads each impulse over that long (--push T:F[:robot]:D, a
# hand's push: 2 N s over 0.1 s is 20 N); 0 gives it in one physics step
# (0.5 ms, a spike: the harshest shape).
#   tools/walk_push_matrix.sh [ROBOT_SIM] [IMPULSES] [EXTRA robot_sim ARGS...]
#   e.g. tools/walk_push_matrix.sh build/host/robot_sim "2 4"
#        tools/walk_push_matrix.sh build/host/robot_sim 2 --walk-off all
set -eu
SIM=${1:-build/host/robot_sim}
IMPULSES=${2:-2 3 4}
[ $# -ge 2 ] && shift 2 || shift $#
TIMES=${PUSH_TIMES:-5.0 5.05 5.1 5.15 5.2}
DIRS=${PUSH_DIRS:-+x -x +y -y}
JOBS=${JOBS:-2}
case ${PUSH_FRAME:-world} in
  world) FRAME="" ;; robot) FRAME=":robot" ;;
  *) echo "walk_push_matrix.sh: PUSH_FRAME must be world or robot" >&2; exit 2 ;;
esac
DURATION=${PUSH_DURATION:-0}
case $DURATION in
  0) ;; *) FRAME="$FRAME:$DURATION" ;;
esac
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
for J in $IMPULSES; do
  for DIR in $DIRS; do
    case $DIR in
      +x) F="$J,0,0" ;; -x) F="-$J,0,0" ;; +y) F="0,$J,0" ;; -y) F="0,-$J,0" ;;
    esac
    for T in $TIMES; do
      echo "$J $DIR $T $F$FRAME"
    done
  done
done | EXTRA="$*" xargs -P "$JOBS" -L 1 sh -c '
  # shellcheck disable=SC2086
  "$0" --robot fumanoid2009 --world field --controller walk --vx 0.3 --duration 9 \
    --push "$3:$4" --summary "'"$OUT"'/$1_$2_$3.json" $EXTRA > /dev/null 2>&1 || true' "$SIM"
for J in $IMPULSES; do
  TOTAL=0; SURVIVED=0; LINE=""
  for DIR in $DIRS; do
    N=0; S=0
    for T in $TIMES; do
      N=$((N + 1))
      if grep -q '"pushes_survived": *1' "$OUT/${J}_${DIR}_${T}.json" 2>/dev/null; then S=$((S + 1)); fi
    done
    TOTAL=$((TOTAL + N)); SURVIVED=$((SURVIVED + S)); LINE="$LINE $DIR $S/$N"
  done
  echo "push $J N s: survived $SURVIVED/$TOTAL ($LINE )"
done
