#!/bin/bash
# torshear continuum end to end on 2 MPI ranks: summary, ParaView index and
# height profiles written, one summary row per amplitude.
# usage: continuum_np2_test.sh TORSHEAR MPIEXEC CASE.prm
set -u
exe=$1; mpiexec=$2; case_file=$3
rm -rf continuum_small_output
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
  "$mpiexec" --oversubscribe -np 2 "$exe" continuum "$case_file" || exit 1
for f in summary.csv continuum.pvd height_profile_2.csv; do
  test -s continuum_small_output/$f || { echo "missing continuum_small_output/$f"; exit 1; }
done
test "$(grep -c '^[12],' continuum_small_output/summary.csv)" -eq 2
