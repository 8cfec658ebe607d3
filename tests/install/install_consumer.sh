#!/usr/bin/env bash
# cmake --install of a build into a temporary prefix, then what a user of the package does: the
# installed program checks a case, `segrheo help` works, the man page and bash completion are in
# place, a project outside the tree (tests/install/consumer) finds the package with
# find_package(segrheo), builds against it and solves a case, and the Python module imports from
# the prefix.
#   tests/install/install_consumer.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log"
for f in bin/segrheo include/segrheo/study/sweep.hpp share/man/man1/segrheo.1 \
         share/bash-completion/completions/segrheo; do
  [[ -e "$prefix/$f" ]] || { echo "install_consumer: $f was not installed" >&2; exit 1; }
done
ls "$prefix"/lib*/cmake/segrheo/segrheoConfig.cmake >/dev/null
"$prefix/bin/segrheo" check "$src/cases/fig2a_quadratic_literature.yaml"
"$prefix/bin/segrheo" help sweep | grep -q "sweep.zip"
cmake -S "$src/tests/install/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log" >&2; exit 1; }
cmake --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log" >&2; exit 1; }
"$tmp/consumer/consumer" "$src/cases/fig2a_quadratic_literature.yaml"
# The Python module, when the build made one: installed, and importable from the prefix.
if compgen -G "$build/python/segrheo*.so" >/dev/null; then
  PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c "
import segrheo, sys
r = segrheo.solve(segrheo.load_case(sys.argv[1]))
assert abs(r['summary']['mean_f_L'] - 0.5) < 1e-6
print('installed module: f_0L =', r['summary']['f_0L'])" "$src/cases/fig2a_quadratic_literature.yaml"
fi
echo "install_consumer: installed, found and used from $prefix"
