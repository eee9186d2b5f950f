#!/usr/bin/env bash
# Firmware in the loop: the unmodified Cortex-M image (safepath-firmware.elf)
# runs under QEMU with its UART0 connected over TCP to `safepath sim`, which
# simulates the Pioneer 2 in real time; the image drives it from S to G and
# back and reports over semihosting. This script starts both, waits for the
# firmware's summary, stops both and checks the outcome:
#   - the mission completed (every leg reached);
#   - the simulator saw no contact;
#   - the worst tick, in instructions, within --max-tick (when given);
#   - with --compare-host, the same outcome from the host build of the same
#     firmware configuration (safepath demo --firmware-config) on the same world.
# Exit status: 0 every check passed; 1 a check failed; 2 bad usage;
# 77 skipped (QEMU or the host tools missing, outside CI only).
#
# Clocks: QEMU runs with -icount shift=0, so one instruction is 1 ns of
# virtual time and SysTick's counts give each tick's exact instruction
# count; while the core sleeps between ticks (WFI), virtual time follows
# the host's clock (icount's default sleep=on). So the firmware's 0.1 s
# period stays in step with the simulator's real time to within the share
# of each period spent computing at QEMU's speed (a few per cent).
set -u

usage() {
  cat <<'EOF'
usage: in_the_loop.sh --qemu QEMU --machine M --firmware ELF --safepath BIN [options]

  --qemu PATH          qemu-system-arm
  --machine M          QEMU board: mps2-an386 (Cortex-M4F) or mps2-an385 (Cortex-M0+)
  --firmware ELF       the image (safepath-firmware.elf)
  --safepath BIN       the host build's safepath (its simulator, and the host comparison)
  --world FILE         the true world (default: the simulator's bundled office)
  --start X,Y          start cell (default 5,5)
  --goal X,Y           goal cell (default 88,78)
  --legs N             legs: 1 to the goal, 2 and back (default 2)
  --leg-time S         the firmware's time limit per leg, seconds (default 600)
  --timeout S          stop QEMU after S seconds (default: legs x leg time + 60)
  --max-tick N         fail when the worst tick took more than N instructions
  --compare-host       also run the host build (safepath demo --firmware-config) and require
                       the same outcome (legs must be 2)
  --name TEXT          a label for the report (e.g. the preset)
  --log-dir DIR        keep firmware.log and sim.log here (default: a temporary folder, removed)
  -h, --help           this text
EOF
}

qemu="" machine="" firmware="" safepath="" world="" start="5,5" goal="88,78" legs=2 leg_time=600
timeout_s="" max_tick="" compare_host=0 name="" log_dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --qemu) qemu="${2-}"; shift 2 ;;
    --machine) machine="${2-}"; shift 2 ;;
    --firmware) firmware="${2-}"; shift 2 ;;
    --safepath) safepath="${2-}"; shift 2 ;;
    --world) world="${2-}"; shift 2 ;;
    --start) start="${2-}"; shift 2 ;;
    --goal) goal="${2-}"; shift 2 ;;
    --legs) legs="${2-}"; shift 2 ;;
    --leg-time) leg_time="${2-}"; shift 2 ;;
    --timeout) timeout_s="${2-}"; shift 2 ;;
    --max-tick) max_tick="${2-}"; shift 2 ;;
    --compare-host) compare_host=1; shift ;;
    --name) name="${2-}"; shift 2 ;;
    --log-dir) log_dir="${2-}"; shift 2 ;;
    -h | --help) usage; exit 0 ;;
    *) echo "in_the_loop.sh: unknown option '$1' (--help lists them)" >&2; exit 2 ;;
  esac
done

is_cell() { [[ "$1" =~ ^[0-9]+,[0-9]+$ ]]; }
is_count() { [[ "$1" =~ ^[0-9]+$ ]]; }
if [ -z "$machine" ] || [ -z "$firmware" ] || [ -z "$safepath" ]; then
  echo "in_the_loop.sh: --machine, --firmware and --safepath are required (--help)" >&2
  exit 2
fi
if ! is_cell "$start" || ! is_cell "$goal" || ! is_count "$legs" || ! is_count "$leg_time" ||
  { [ -n "$max_tick" ] && ! is_count "$max_tick"; } || { [ -n "$timeout_s" ] && ! is_count "$timeout_s"; }; then
  echo "in_the_loop.sh: --start/--goal need X,Y and --legs, --leg-time, --timeout, --max-tick whole numbers" >&2
  exit 2
fi
[ -n "$timeout_s" ] || timeout_s=$((legs * leg_time + 60))

# Missing tools: a skip with the reason, except in CI, where it is a failure.
missing() {
  if [ "${CI:-}" = "true" ]; then
    echo "in_the_loop.sh: FAIL: $1" >&2
    exit 1
  fi
  echo "in_the_loop.sh: SKIPPED: $1"
  exit 77
}
[ -n "$qemu" ] && [ -x "$qemu" ] || missing "qemu-system-arm not found (apt-get install qemu-system-arm)"
[ -x "$safepath" ] || missing "no host safepath at $safepath (build the host preset first: cmake --preset host && cmake --build --preset host)"
[ -f "$firmware" ] || { echo "in_the_loop.sh: no image at $firmware" >&2; exit 2; }
[ -z "$world" ] || [ -f "$world" ] || { echo "in_the_loop.sh: no world at $world" >&2; exit 2; }

if [ -n "$log_dir" ]; then
  mkdir -p "$log_dir" || exit 2
  work="$log_dir"
else
  work="$(mktemp -d)"
fi
sim_pid="" qemu_pid="" view_pid=""
cleanup() {
  # timeout passes the signal on to QEMU.
  for pid in $qemu_pid $view_pid $sim_pid; do kill "$pid" 2>/dev/null; done
  [ -n "$log_dir" ] || rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM  # stopped by hand or by a time-out: still stop both

world_args=()
[ -n "$world" ] && world_args=(--world "$world")
"$safepath" sim "${world_args[@]}" --start "$start" --listen 127.0.0.1:0 --once >"$work/sim.log" 2>&1 &
sim_pid=$!
port=""
for _ in $(seq 1 200); do
  port="$(sed -n 's/^safepath sim: listening on 127\.0\.0\.1:\([0-9]*\)$/\1/p' "$work/sim.log")"
  [ -n "$port" ] && break
  kill -0 "$sim_pid" 2>/dev/null || break
  sleep 0.05
done
if [ -z "$port" ]; then
  echo "in_the_loop.sh: FAIL: the simulator did not start:" >&2
  cat "$work/sim.log" >&2
  exit 1
fi

label="${name:+$name, }$machine"
echo "in the loop ($label): world ${world:-the bundled office}, $start -> $goal, $legs legs; simulator on port $port"
mission="--start $start --goal $goal --legs $legs --leg-time $leg_time"
# Created here: the background QEMU's redirection may come after tail opens it.
: >"$work/firmware.log"
timeout --kill-after=5 "$timeout_s" "$qemu" -M "$machine" -display none -monitor none \
  -serial "tcp:127.0.0.1:$port" -chardev stdio,id=sh0 -semihosting-config enable=on,target=native,chardev=sh0 \
  -icount shift=0 -kernel "$firmware" -append "$mission" >"$work/firmware.log" 2>&1 &
qemu_pid=$!
# The firmware's lines as they come, without the state changes.
tail --pid="$qemu_pid" -n +1 -f "$work/firmware.log" | grep --line-buffered -v ": link \|: state " &
view_pid=$!
wait "$qemu_pid"
firmware_rc=$?
qemu_pid=""
wait "$view_pid" 2>/dev/null
view_pid=""
# The simulator ends its session on the firmware's CLOSE (--once); give it
# a few seconds, then stop it.
for _ in $(seq 1 100); do
  kill -0 "$sim_pid" 2>/dev/null || break
  sleep 0.05
done
kill "$sim_pid" 2>/dev/null
wait "$sim_pid" 2>/dev/null
sim_pid=""

failed=0
check() { # check OK|FAIL text
  if [ "$1" = ok ]; then echo "  ok:   $2"; else echo "  FAIL: $2"; failed=1; fi
}
field() { # field NAME LINE: the word after NAME
  sed -n "s/.* $1 \([^ ]*\).*/\1/p" <<<"$2" | head -1
}
summary_end="$(grep '^safepath-firmware: summary end ' "$work/firmware.log" | head -1)"
summary_tick="$(grep '^safepath-firmware: summary worst_tick_instructions ' "$work/firmware.log" | head -1)"
session="$(grep '^safepath sim: session ' "$work/sim.log" | tail -1)"
if [ -z "$summary_end" ] || [ -z "$summary_tick" ]; then
  echo "  FAIL: no summary from the firmware (QEMU exit $firmware_rc):"
  tail -n 20 "$work/firmware.log"
  exit 1
fi
end="$(field end "$summary_end")"
reached="$(field legs "$summary_end")"
worst="$(field worst_tick_instructions "$summary_tick")"
over_period="$(field over_period "$summary_tick")"
contacts="$(field contacts "$session")"
[ "$end" = completed ] && [ "$reached" = "$legs/$legs" ] && st=ok || st=FAIL
check $st "mission: end $end, legs $reached (QEMU exit $firmware_rc)"
[ -n "$session" ] && [ "$contacts" = 0 ] && st=ok || st=FAIL
check $st "simulator: ${session#safepath sim: session }"
if [ -n "$max_tick" ]; then
  [ "$worst" -le "$max_tick" ] && st=ok || st=FAIL
  check $st "worst tick $worst instructions (limit $max_tick), $over_period ticks over the part's 0.1 s period"
else
  echo "  worst tick $worst instructions, $over_period ticks over the part's 0.1 s period"
fi
if [ "$compare_host" = 1 ]; then
  if [ "$legs" != 2 ]; then
    echo "in_the_loop.sh: --compare-host needs --legs 2 (safepath demo drives there and back)" >&2
    exit 2
  fi
  "$safepath" demo "${world_args[@]}" --start "$start" --goal "$goal" --firmware-config --json \
    --svg "$work/host.svg" --csv "$work/host.csv" >"$work/host.json" 2>"$work/host.err"
  host_rc=$?
  host_status="$(sed -n 's/^{"status":"\([a-z_]*\)".*/\1/p' "$work/host.json")"
  [ -n "$host_status" ] || host_status="$(grep -o '"status":"[a-z_]*"' "$work/host.json" | head -1 | cut -d'"' -f4)"
  firmware_ok=$([ "$end" = completed ] && echo 1 || echo 0)
  host_ok=$([ "$host_rc" = 0 ] && echo 1 || echo 0)
  [ "$firmware_ok" = "$host_ok" ] && st=ok || st=FAIL
  check $st "host build of the same configuration: ${host_status:-no status} (exit $host_rc); firmware: $end"
fi
exit $failed
