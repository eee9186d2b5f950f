#!/bin/bash
# The link as a user meets it, over loopback TCP in real time:
# - a robot of another type is refused (exit 3, its subclass named);
# - a second client while one is served is refused at once, a client that
#   never completes the handshake is dropped, and the next one is served;
# - the simulator is killed and restarted mid-run: the run reconnects and
#   reaches its goal;
# - a run killed with SIGKILL has kept its telemetry rows.
set -u
safepath=$1; dir=$(mktemp -d); status=0
fail() { echo "FAIL: $*"; status=1; }
start_sim() {  # start_sim LOG ARGS...: sets sim and port
  local log=$1; shift
  "$safepath" sim "$@" >"$log" 2>&1 &
  sim=$!
  for i in $(seq 100); do grep -q listening "$log" && break; sleep 0.1; done
  port=$(sed -n 's/.*listening on 127.0.0.1:\([0-9]*\).*/\1/p' "$log" | head -1)
  [ -n "$port" ] || { fail "sim did not start: $(cat "$log")"; exit 1; }
}

# A p2at answers: the p2dx firmware refuses it.
start_sim "$dir/sim1.log" --listen 127.0.0.1:0 --robot p2at
timeout 30 "$safepath" run --port "tcp:127.0.0.1:$port" --goal 20,8 --csv /dev/null 2>"$dir/run1.err"
code=$?
[ $code -eq 3 ] || fail "refused robot: exit $code, expected 3"
grep -q "robot refused: it reports subclass 'p2at'" "$dir/run1.err" || fail "no refusal message: $(cat "$dir/run1.err")"
kill -TERM $sim; wait $sim

# A silent client is dropped after the handshake time-out; a second client
# while one is served is closed at once.
start_sim "$dir/sim2.log" --listen 127.0.0.1:0 --handshake-timeout 1
exec 3<>"/dev/tcp/127.0.0.1/$port"
sleep 0.3
exec 4<>"/dev/tcp/127.0.0.1/$port"
timeout 2 cat <&4 >/dev/null; [ $? -eq 0 ] || fail "second client was not closed at once"
exec 4<&-
timeout 3 cat <&3 >/dev/null; [ $? -eq 0 ] || fail "silent client was not dropped"
exec 3<&-
grep -q "refused a second client" "$dir/sim2.log" || fail "no refusal line: $(cat "$dir/sim2.log")"
grep -q "did not complete the handshake" "$dir/sim2.log" || fail "no handshake time-out line"

# The simulator dies mid-run and comes back on the same port.
"$safepath" run --port "tcp:127.0.0.1:$port" --goal 40,8 --csv "$dir/run2.csv" 2>"$dir/run2.err" &
run=$!
sleep 4
kill -KILL $sim; wait $sim 2>/dev/null
sleep 1
start_sim "$dir/sim3.log" --listen "127.0.0.1:$port"
timeout 90 tail --pid=$run -f /dev/null
wait $run; code=$?
[ $code -eq 0 ] || fail "run after the simulator restart: exit $code: $(tail -5 "$dir/run2.err")"
[ "$(grep -c "link connected" "$dir/run2.err")" -ge 2 ] || fail "no reconnect: $(cat "$dir/run2.err")"
grep -q "link link_lost" "$dir/run2.err" || fail "the loss was not reported"

# SIGKILL keeps the rows written so far.
"$safepath" run --port "tcp:127.0.0.1:$port" --goal 90,90 --csv "$dir/run3.csv" 2>/dev/null &
run=$!
sleep 3
kill -KILL $run; wait $run 2>/dev/null
rows=$(wc -l <"$dir/run3.csv")
[ "$rows" -ge 20 ] || fail "only $rows telemetry rows survived SIGKILL"
kill -TERM $sim; wait $sim

[ $status -eq 0 ] || { echo "--- logs"; tail -n 20 "$dir"/*.log "$dir"/*.err; }
rm -rf "$dir"
exit $status
