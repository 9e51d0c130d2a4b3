#!/bin/sh
# SymPy-C baseline end to end: derive, cse + ccode (two variants), compile, check, time.
# Usage: benches/sympy_baseline/run.sh [calls] [repeats]   (defaults 10000000 5)
# Build products go to ${BUILD:-${TMPDIR:-/tmp}/flexlink-sympy-baseline}.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${BUILD:-${TMPDIR:-/tmp}/flexlink-sympy-baseline}
mkdir -p "$build"

python3 "$here/derive.py" --quiet
python3 "$here/codegen_c.py" "$build"
cp "$here/harness.c" "$build/"
cd "$build"
CFLAGS="-O3 -march=native"
gcc $CFLAGS -c kernel_expanded.c -o kernel_expanded.o
gcc $CFLAGS -c kernel_pow.c -o kernel_pow.o
gcc $CFLAGS -I. harness.c kernel_expanded.o kernel_pow.o -lm -o harness
echo "gcc $(gcc -dumpfullversion) $CFLAGS (no fast-math)"
./harness "${1:-10000000}" "${2:-5}"
