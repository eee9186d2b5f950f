#!/bin/sh
# Runs one safepath command and checks its exit code and, optionally, that
# stdout (or stderr) contains a fixed string. stderr must be one line, except
# for STREAM=log: a long-running command's stderr log, any number of lines.
# usage: run_cli_case.sh EXPECTED_EXIT STREAM NEEDLE -- safepath args...
expected=$1; stream=$2; needle=$3; shift 4
out=$(mktemp); err=$(mktemp)
"$@" >"$out" 2>"$err"
code=$?
status=0
if [ "$code" -ne "$expected" ]; then
  echo "exit code $code, expected $expected"; status=1
fi
if [ -n "$needle" ]; then
  file=$out; [ "$stream" = stderr ] || [ "$stream" = log ] && file=$err
  if ! grep -qF -- "$needle" "$file"; then
    echo "$stream does not contain: $needle"; status=1
  fi
fi
if [ "$stream" = stderr ] && [ "$(wc -l <"$err")" -gt 1 ]; then
  echo "stderr has more than one line"; status=1
fi
if [ $status -ne 0 ]; then echo "--- stdout"; cat "$out"; echo "--- stderr"; cat "$err"; fi
rm -f "$out" "$err"
exit $status
