#!/bin/bash
# A command that does not distribute, started on 2 MPI ranks, stops with
# exit status 2 and a message naming the command and the rank count before
# anything is written; 'continuum' on 2 ranks is cli_continuum_small_np2.
# usage: mpi_ranks_test.sh TORSHEAR MPIEXEC CASE.prm
set -u
exe=$1; mpiexec=$2; case_file=$3
rm -rf mpi_ranks_out
sed 's|set directory .*|set directory = mpi_ranks_out|' "$case_file" > mpi_ranks.prm
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
  "$mpiexec" --oversubscribe -np 2 "$exe" run mpi_ranks.prm > mpi_ranks.log 2>&1
status=$?
cat mpi_ranks.log
test $status -ne 0 || { echo "exit status 0 on 2 ranks"; exit 1; }
grep -q "'torshear run' runs on one MPI rank.*started on 2 ranks" mpi_ranks.log ||
  { echo "no message naming the command and the ranks"; exit 1; }
test ! -e mpi_ranks_out || { echo "mpi_ranks_out was written"; exit 1; }
