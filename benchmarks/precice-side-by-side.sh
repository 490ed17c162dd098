#!/bin/sh
# The implicit-window case (ImplicitWindowCase.hpp) through preCICE's API, run once on preCICE
# itself and once on Tether (adapters/precice-compat), the same source and configuration, over
# m2n:mpi between two mpirun jobs, for 1e3, 1e4, 1e5, 1e6 vertices (ms per window).
# preCICE is not part of Tether: build it from its public sources outside the repository and
# give its install prefix. Usage: benchmarks/precice-side-by-side.sh PRECICE_PREFIX [BUILD_DIR]
set -eu
prefix=$1
build=$(cd "${2:-build}" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
export OMPI_MCA_oob_tcp_if_include=lo OMPI_MCA_btl_tcp_if_include=lo
dir=$(mktemp -d /tmp/tether-precice-side-by-side.XXXXXX)
ompi-server --no-daemonize -r "$dir/uri" &
server=$!
trap 'kill $server 2>/dev/null; rm -rf "$dir"' EXIT INT TERM
while [ ! -s "$dir/uri" ]; do sleep 0.05; done
mpicxx -std=c++17 -O2 -DNDEBUG -I"$prefix/include" -o "$dir/precice-window-cost" \
  "$here/precice_window_cost.cpp" -L"$prefix/lib" -Wl,-rpath,"$prefix/lib" -lprecice
cd "$dir" # preCICE writes its iteration and convergence logs into the working directory
run="mpirun --bind-to none --oversubscribe --ompi-server file:$dir/uri -np 1"
side() { # program vertices folder -> "vertices explicit implicit"
  $run "$1" Solid "$2" "$3" > /dev/null &
  solid=$!
  $run "$1" Fluid "$2" "$3"
  wait $solid
}
printf '%9s %18s %18s %18s %18s\n' vertices "preCICE explicit" "Tether explicit" \
  "preCICE implicit" "Tether implicit"
for n in 1000 10000 100000 1000000; do
  p=$(side "$dir/precice-window-cost" "$n" "$dir/p$n")
  t=$(side "$build/benchmarks/precice-window-cost" "$n" "$dir/t$n")
  echo "$p $t" | awk '{ printf "%9d %18.3f %18.3f %18.3f %18.3f   implicit: Tether %.1fx faster\n", $1, $2, $5, $3, $6, $3 / $6 }'
done
