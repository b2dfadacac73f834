#!/bin/bash
# `torshear prm-template COMMAND` prints a starting case that passes
# prm-check from another directory, for every command that reads a case;
# without a command it exits 2 naming the commands; --markdown gives the
# reference table.
# usage: prm_template_test.sh TORSHEAR
set -u
exe=$1; fail=0
dir=$(mktemp -d); cd "$dir" || exit 1
for c in dem specimen run gap continuum curves; do
  "$exe" prm-template "$c" > "$c.prm" || { echo "prm-template $c failed"; fail=1; continue; }
  grep -q "^subsection" "$c.prm" || { echo "$c: no case printed"; fail=1; }
  "$exe" prm-check "$c.prm" > "check_$c.txt" 2>&1 ||
    { echo "the $c template fails prm-check:"; cat "check_$c.txt"; fail=1; }
done
"$exe" prm-template > none.txt 2>&1; rc=$?
test $rc -eq 2 || { echo "prm-template without a command: exit $rc, expected 2"; fail=1; }
grep -q "dem, specimen, run, gap, continuum, curves" none.txt ||
  { echo "prm-template without a command does not name them:"; cat none.txt; fail=1; }
"$exe" prm-template nosuch > bad.txt 2>&1 && { echo "prm-template nosuch: exit 0"; fail=1; }
"$exe" prm-template --markdown | grep -q "^| \`dem/simulation/time step\` |" ||
  { echo "--markdown: no reference table"; fail=1; }
cd / && rm -rf "$dir"
exit $fail
