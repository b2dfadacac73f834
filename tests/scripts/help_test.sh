#!/bin/bash
# Every command of `torshear --help` answers `torshear COMMAND --help` with
# exit 0, its usage line, its arguments and an example whose input files
# exist in the source tree; without arguments it exits 2 naming what is
# missing; `torshear --version` prints version, commit and build flags.
# usage: help_test.sh TORSHEAR SOURCE_DIR
set -u
exe=$1; src=$2; fail=0
commands=$("$exe" --help | awk '/^Subcommands:/ {s = 1; next} s && /^  [a-z]/ {print $1}')
test "$(echo "$commands" | wc -w)" -ge 10 ||
  { echo "torshear --help lists too few commands: $commands"; exit 1; }
for c in $commands; do
  out=$("$exe" "$c" --help); rc=$?
  if [ $rc -ne 0 ]; then echo "$c --help: exit $rc"; fail=1; fi
  echo "$out" | grep -q "^Usage: torshear $c " || { echo "$c: no usage line"; fail=1; }
  echo "$out" | grep -q "^Options:" || { echo "$c: no options"; fail=1; }
  example=$(echo "$out" | awk '/^example:/ {getline; print; exit}')
  test -n "$example" || { echo "$c: no example"; fail=1; continue; }
  for word in $example; do
    case $word in
      examples/*|tests/*) test -e "$src/$word" ||
        { echo "$c: the example's $word does not exist"; fail=1; } ;;
    esac
  done
done
for c in run specimen gap dem curves continuum loops measure prm-check; do
  "$exe" "$c" > /dev/null 2> err.txt; rc=$?
  if [ $rc -ne 2 ]; then echo "$c without arguments: exit $rc, expected 2"; fail=1; fi
  grep -q "is required" err.txt || { echo "$c: the error does not say what is missing"; cat err.txt; fail=1; }
done
"$exe" --version | grep -q "^commit " || { echo "--version: no commit"; fail=1; }
"$exe" --version | grep -q "^build .*-O" || { echo "--version: no build flags"; fail=1; }
exit $fail
