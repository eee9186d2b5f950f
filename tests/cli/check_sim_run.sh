#!/bin/sh
# safepath sim on a free loopback port, safepath run against it over TCP to a
# nearby goal in real time, then SIGTERM: the run reaches the goal with no
# overrun, the simulator's session line says it touched nothing, and the
# simulator stops cleanly.
set -u
safepath=$1; dir=$(mktemp -d)
"$safepath" sim --listen 127.0.0.1:0 >"$dir/sim.log" 2>&1 &
sim=$!
for i in $(seq 50); do grep -q listening "$dir/sim.log" && break; sleep 0.1; done
port=$(sed -n 's/.*listening on 127.0.0.1:\([0-9]*\).*/\1/p' "$dir/sim.log")
status=0
[ -n "$port" ] || { echo "sim did not start"; cat "$dir/sim.log"; kill $sim; exit 1; }
timeout 60 "$safepath" run --port "tcp:127.0.0.1:$port" --goal 20,8 --csv "$dir/run.csv" 2>"$dir/run.err" || { echo "run failed"; status=1; }
grep -q "arrived after" "$dir/run.err" || { echo "run did not arrive"; status=1; }
grep -q " 0 overruns" "$dir/run.err" || { echo "overruns"; status=1; }
head -1 "$dir/run.csv" | grep -q "time_s,x_m,y_m,heading_deg,cmd_mm_s,cmd_deg_s,tick_us,sweeps,state,link" || { echo "bad CSV header"; status=1; }
kill -TERM $sim
wait $sim || { echo "sim exited non-zero"; status=1; }
grep -q "stopped" "$dir/sim.log" || { echo "sim did not stop cleanly"; status=1; }
grep -q "^safepath sim: session time_s [0-9.]* distance_m [0-9.]* contacts 0 min_clearance_m [0-9.]* cell [0-9]*,[0-9]*$" "$dir/sim.log" ||
  { echo "no session line with 0 contacts"; status=1; }
[ $status -eq 0 ] || { cat "$dir/sim.log" "$dir/run.err"; }
rm -rf "$dir"
exit $status
