#!/bin/bash
# One command-line case of tests/scripts/exit_cases.tsv: runs torshear with
# the case's arguments and checks its exit status, that its standard error
# matches the case's pattern (grep basic regular expression) and that the
# path that must not be written does not exist afterwards.
# Columns (tab-separated): name, expected status, pattern, path that must
# not exist ('-' for none), sed script applied to the input ('-' for none),
# arguments. In the arguments @EXE@ is torshear, @SRC@ the source tree and
# @PRM@ the input (or, with a sed script, its edited copy NAME.prm).
# usage: exit_case_test.sh TORSHEAR SOURCE_DIR NAME
set -u
exe=$1; src=$2; name=$3
row=$(awk -F'\t' -v n="$name" '$1 == n' "$src/tests/scripts/exit_cases.tsv")
test -n "$row" || { echo "no case '$name' in exit_cases.tsv"; exit 1; }
IFS=$'\t' read -r _ status pattern absent sed_script input args <<< "$row"
input=${input//@SRC@/$src}
if [ "$absent" != "-" ]; then rm -rf "$absent"; fi
prm=$input
if [ "$sed_script" != "-" ]; then
  prm=$name.prm
  sed -e "$sed_script" "$input" > "$prm"
fi
args=${args//@SRC@/$src}
args=${args//@PRM@/$prm}
# shellcheck disable=SC2086
"$exe" $args > "out_$name.txt" 2> "err_$name.txt"
got=$?
cat "err_$name.txt"
test "$got" -eq "$status" || { echo "exit status $got, expected $status"; exit 1; }
grep -q -- "$pattern" "err_$name.txt" || { echo "standard error does not match: $pattern"; exit 1; }
# a refused input is never reported as accepted (prm-check printed
# "FILE: ok (" before the rejection's message)
if [ "$status" -ne 0 ] && grep -q ": ok (" "out_$name.txt"; then
  echo "standard output says ok:"; cat "out_$name.txt"; exit 1
fi
if [ "$absent" != "-" ] && [ -e "$absent" ]; then
  echo "$absent was written"; exit 1
fi
exit 0
