#!/bin/bash
# The installed package as a user meets it: `cmake --install` of BUILD into a
# temporary prefix, then examples/ configured and built alone against it with
# find_package(eigenhand), and run; the installed CLI runs the shipped main
# job from an unrelated folder (its data found under PREFIX/share/eigenhand).
#   consumer_test.sh SOURCE_DIR BUILD_DIR
set -eo pipefail
src=$1
build=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/eigenhand-consumer-XXXXXX")
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/lib/cmake/eigenhand/eigenhandConfig.cmake"
test -f "$work/prefix/include/eigenhand/lib/analysis/equilibrium.hpp"
test -d "$work/prefix/share/eigenhand/designs/gripper2f"
# The Python package (when the build has it), imported from the prefix alone.
if grep -q '^EIGENHAND_PYTHON:BOOL=ON' "$build/CMakeCache.txt"; then
  site=$(grep '^EIGENHAND_PYTHON_INSTALL_DIR:' "$build/CMakeCache.txt" | cut -d= -f2)
  python=$(grep '^Python3_EXECUTABLE:' "$build/CMakeCache.txt" | cut -d= -f2)
  test -f "$work/prefix/$site/eigenhand/__init__.pyi"
  (cd "$work" && PYTHONPATH="$work/prefix/$site" "$python" -c "
import eigenhand, sys
assert eigenhand.__file__.startswith('$work/prefix/'), eigenhand.__file__
data = '$work/prefix/share/eigenhand/'
d = eigenhand.load_design(data + 'designs/gripper2f')
r = eigenhand.analyze(d, eigenhand.load_pool(data + 'pools/gripper2f-basics.yaml', d))
assert r.counts['stable'] == 12, r
print('python package:', eigenhand.__file__, r)")
fi
# The same compiler; in the sanitized tree (EIGENHAND_FUZZ) the libraries carry ASan + UBSan, so the consumer does too.
extra=()
if grep -q '^EIGENHAND_FUZZ:BOOL=ON' "$build/CMakeCache.txt"; then
  extra=(-DCMAKE_CXX_FLAGS="-fsanitize=address,undefined" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined")
fi
cmake -S "$src/examples" -B "$work/examples" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$(grep '^CMAKE_CXX_COMPILER:' "$build/CMakeCache.txt" | cut -d= -f2)" "${extra[@]}" > "$work/configure.log"
cmake --build "$work/examples" -j2 > "$work/build.log"
out=$("$work/examples/analyze_one_grasp")
echo "$out"
grep -Eq ': (stable|unbalanced|slip), unbalanced ' <<< "$out"
# The installed CLI, run where no source tree is.
mkdir "$work/run"
cd "$work/run"
"$work/prefix/bin/eigenhand" optimize --no-plot -o main-job > main-job.txt 2> main-job.log
grep -q '^optimize: 140 grasps' main-job.log
grep -q '^status: optimal' main-job/params.yaml
test -f main-job/gripper2f/gripper2f.yaml
"$work/prefix/bin/eigenhand" analyze --help | grep -q 'designs/gripper2f (shipped)'
# A backend module from PREFIX/lib/eigenhand: assimp for an STL object, Ipopt for --backend ipopt.
test -f "$work/prefix/lib/eigenhand/libeigenhand_assimp.so"
"$work/prefix/bin/eigenhand" simulate -q --object "$work/prefix/share/eigenhand/pools/objects/cylinder.stl" --json stl.json
grep -q '"outcome"' stl.json
"$work/prefix/bin/eigenhand" analyze -q --backend ipopt --csv ipopt.csv
test -s ipopt.csv
# A copy of the binary with no data beside it says so, and EIGENHAND_DATA_DIR points it at the data.
mkdir "$work/lonely"
cp "$work/prefix/bin/eigenhand" "$work/lonely/"
if "$work/lonely/eigenhand" analyze > lonely.txt 2>&1; then exit 1; fi
grep -q 'set EIGENHAND_DATA_DIR' lonely.txt
EIGENHAND_DATA_DIR="$work/prefix/share/eigenhand" "$work/lonely/eigenhand" analyze | grep -q '^summary: stable 12 '
echo "consumer test: installed, examples built with find_package(eigenhand), the installed CLI ran the main job and loaded its modules"
