#!/bin/sh
# safepath plan --json/--svg/--field-out on the bundled office map: the JSON
# object has every documented key, the field file is H lines of W numbers,
# and the SVG is a complete document.
set -u
safepath=$1; map=$2; dir=$(mktemp -d)
"$safepath" plan --map "$map" --start 5,5 --goal 94,94 --json --svg "$dir/p.svg" --field-out "$dir/f.txt" >"$dir/out.json" || { echo "plan failed"; exit 1; }
status=0
[ "$(wc -l <"$dir/out.json")" -eq 1 ] || { echo "JSON is not one line"; status=1; }
for key in '"status":"ok"' '"path":[[5,5]' '[94,94]]' '"length":' '"min_clearance":' '"sweeps":2' '"cells":10000' '"reachable":' \
           '"timing_us":{"edt":' '"cdt":' '"path":' '"total":'; do
  grep -qF "$key" "$dir/out.json" || { echo "missing $key"; status=1; }
done
lines=$(wc -l <"$dir/f.txt")
[ "$lines" -eq 100 ] || { echo "field has $lines lines"; status=1; }
awk 'NF != 100 { bad = 1 } END { exit bad }' "$dir/f.txt" || { echo "a field line does not have 100 numbers"; status=1; }
grep -q -- '-inf' "$dir/f.txt" || { echo "no -inf for obstacles"; status=1; }
awk '{ for (i = 1; i <= NF; ++i) if ($i != "-inf" && $i + 0 > 0) bad = 1 } END { exit bad }' "$dir/f.txt" || { echo "ln x > 0 somewhere"; status=1; }
tail -n 1 "$dir/p.svg" | grep -q '</svg>' || { echo "SVG incomplete"; status=1; }
grep -q 'data:image/png;base64,' "$dir/p.svg" || { echo "SVG has no potential raster"; status=1; }
rm -rf "$dir"
exit $status
