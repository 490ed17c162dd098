#!/bin/sh
# Explicit and implicit window cost through the Participant API against raw MPI moving the same
# messages, over MPI ports between two mpirun jobs (with an ompi-server) and within one MPMD
# mpirun, for 1e3, 1e4, 1e5, 1e6 vertices (implicit_mpi_window_cost.cpp says what is timed).
# Usage: benchmarks/implicit-window-mpi.sh [BUILD_DIR]     (default: build)
set -eu
build=${1:-build}
program="$build/benchmarks/implicit-mpi-window-cost"
export OMPI_MCA_oob_tcp_if_include=lo OMPI_MCA_btl_tcp_if_include=lo
dir=$(mktemp -d /tmp/tether-implicit-benchmark.XXXXXX)
ompi-server --no-daemonize -r "$dir/uri" &
server=$!
trap 'kill $server 2>/dev/null; rm -rf "$dir"' EXIT INT TERM
while [ ! -s "$dir/uri" ]; do sleep 0.05; done
run="mpirun --bind-to none --oversubscribe"
echo "nearest-neighbor read + write mappings on Solid, one 3D vector field each way;"
echo "implicit: serial-implicit, 2 iterations per window; ms per window (10 windows after a warm-up)"
printf '%-6s %9s %12s %10s %7s %12s %10s %7s %10s\n' "how" "vertices" "explicit" "raw" "ratio" \
  "implicit" "raw" "ratio" "impl/2expl"
for n in 1000 10000 100000 1000000; do
  $run --ompi-server "file:$dir/uri" -np 1 "$program" ports Solid "$n" "$dir/ports$n" &
  solid=$!
  $run --ompi-server "file:$dir/uri" -np 1 "$program" ports Fluid "$n" "$dir/ports$n"
  wait $solid
done
for n in 1000 10000 100000 1000000; do
  $run -np 1 "$program" mpmd Fluid "$n" "$dir/mpmd$n" : -np 1 "$program" mpmd Solid "$n" "$dir/mpmd$n"
done
