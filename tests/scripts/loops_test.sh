#!/bin/bash
# torshear loops on a closed-form Masing record (gamma_a = 1e-4, gamma_r =
# 6e-4: D = 3.268 % from science notes 3.5, within 2e-4), or (bad) on a
# record of less than one cycle: exit status 2, no output, the file and line
# named.
# usage: loops_test.sh TORSHEAR masing RECORD.csv | loops_test.sh TORSHEAR short
set -u
exe=$1
case $2 in
  masing)
    out=$("$exe" loops "$3") || exit 1
    echo "$out"
    echo "$out" | awk -F, 'NR == 2 { d = $4 - 0.032684; exit !(d < 2e-4 && d > -2e-4) }' ;;
  short)
    printf 'time,gamma,tau\n0,0,0\n1,1,1\n2,nan,0\n' > short_loops_record.csv
    out=$("$exe" loops short_loops_record.csv 2> err_short_loops_record.txt); status=$?
    cat err_short_loops_record.txt
    test $status -eq 2 && test -z "$out" && grep -q 'short_loops_record.csv:4' err_short_loops_record.txt ;;
  *) echo "unknown case $2"; exit 1 ;;
esac
