#!/usr/bin/env bash
# Installs the build tree into a temporary prefix and builds + runs an external consumer with
# find_package(Tether) and with pkg-config. Usage: check-install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
cmake -S "$source/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_RPATH="$work/prefix/lib" > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log"
config="$source/tutorials/solverdummies/precice-config.xml"
"$work/consumer/consumer-cmake" "$config" | grep -q "SolverOne-Mesh has 3 dimensions"
"$work/consumer/consumer-pkgconfig" "$config" | grep -q "SolverOne-Mesh has 3 dimensions"
"$work/consumer/consumer-c" "$config" > "$work/consumer-c.log"
grep -q "C: SolverOne-Mesh has 3 dimensions" "$work/consumer-c.log"
test -f "$work/prefix/share/tether/schema/precice-configuration.xsd"
test -x "$work/prefix/bin/tether"

# The preCICE compatibility component, installed on its own prefix (it would shadow a real
# preCICE): a preCICE v3 program finds package "precice" there, builds and couples with itself.
cmake --install "$build" --component precice-compat --prefix "$work/compat" > "$work/compat-install.log"
test ! -e "$work/prefix/lib/cmake/precice" # the default install leaves it out
cmake -S "$source/tests/precice-compat/cpp" -B "$work/compat-cpp" \
  -Dprecice_DIR="$work/compat/lib/cmake/precice" > "$work/compat-configure.log"
cmake --build "$work/compat-cpp" > "$work/compat-build.log"
ldd "$work/compat-cpp/solverdummy" > "$work/compat-ldd.log"
grep -q "$work/compat/lib/libprecice.so.3" "$work/compat-ldd.log"
mkdir "$work/compat-run" && cp "$config" "$work/compat-run/"
(cd "$work/compat-run" && timeout 60 "$work/compat-cpp/solverdummy" precice-config.xml SolverOne > one.log 2>&1) &
(cd "$work/compat-run" && timeout 60 "$work/compat-cpp/solverdummy" precice-config.xml SolverTwo > two.log 2>&1)
wait $!
grep -q "SolverOne: 2 time windows, 4 solver calls, 2 repeated iterations; last values read: 6 6 6 6 6 6 6 6 6" "$work/compat-run/one.log"
grep -q "SolverTwo: 2 time windows, 4 solver calls, 2 repeated iterations; last values read: 7 7 7 7 7 7 7 7 7" "$work/compat-run/two.log"
# pyprecice's module name: a script that does `import precice` runs on the compat prefix.
if compgen -G "$work/compat/lib/python3/dist-packages/tether*.so" > /dev/null; then
  (cd "$work/compat-run" && LD_LIBRARY_PATH="$work/compat/lib" \
    PYTHONPATH="$work/compat/lib/python3/dist-packages" python3 -c "
import precice
p = precice.Participant('SolverOne', 'precice-config.xml', 0, 1)
assert p.get_mesh_dimensions('SolverOne-Mesh') == 3
print('import precice:', precice.get_version_information())") | grep -q "import precice: Tether"
fi
echo "install check passed: find_package(Tether), pkg-config and find_package(precice) consumers run; import precice works"
