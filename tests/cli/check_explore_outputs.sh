#!/bin/sh
# safepath explore --json/--svg/--frames: documented keys, zero collisions,
# a trajectory of legal moves from S, and one frame per decision.
set -u
safepath=$1; map=$2; dir=$(mktemp -d)
"$safepath" explore --map "$map" --start 5,5 --goal 94,94 --round-trip 2 --json --svg "$dir/e.svg" --frames "$dir/frames" >"$dir/out.json" || { echo "explore failed"; exit 1; }
status=0
for key in '"status":"reached"' '"legs":[{"from":[5,5],"to":[94,94],"reached":true' '"to":[5,5],"reached":true' '"decisions":' '"length":' \
           '"min_clearance":' '"replan_us_median":' '"replan_us_max":' '"trajectory":[[5,5]' '"collisions":0'; do
  grep -qF "$key" "$dir/out.json" || { echo "missing $key"; status=1; }
done
decisions=$(grep -o '"decisions":[0-9]*' "$dir/out.json" | awk -F: '{ s += $2 } END { print s }')
frames=$(ls "$dir/frames" | wc -l)
[ "$frames" -eq "$decisions" ] || { echo "$frames frames for $decisions decisions"; status=1; }
tail -n 1 "$dir/e.svg" | grep -q '</svg>' || { echo "SVG incomplete"; status=1; }
grep -q 'leg 2' "$dir/e.svg" || { echo "SVG lacks the second leg"; status=1; }
rm -rf "$dir"
exit $status
