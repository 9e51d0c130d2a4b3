#!/bin/sh
# SymPy-C baseline end to end: derive, cse + ccode (two variants), compile, check, time; beside
# them, in the same harness and the same run, the generated C kernel and the generated Rust kernel.
# Usage: benches/sympy_baseline/run.sh [calls] [repeats]   (defaults 10000000 5)
# Build products go to ${BUILD:-${TMPDIR:-/tmp}/flexlink-sympy-baseline}.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${BUILD:-${TMPDIR:-/tmp}/flexlink-sympy-baseline}
mkdir -p "$build"

python3 "$here/derive.py" --quiet
python3 "$here/codegen_c.py" "$build"
(cd "$root" && cargo run --release -q -- generate --model model/beam_particle.flex --lang c \
    --out "$build" >/dev/null)
cp "$here/harness.c" "$here/flexlink_c.c" "$build/"
RUSTFLAGS_KERNEL="-C opt-level=3 -C target-cpu=native --edition 2021"
rustc $RUSTFLAGS_KERNEL --crate-type rlib --crate-name flexlink_kernel_api \
    "$root/generated/api/src/lib.rs" -o "$build/libflexlink_kernel_api.rlib"
rustc $RUSTFLAGS_KERNEL --crate-type staticlib --crate-name rust_kernel -C panic=abort \
    --extern flexlink_kernel_api="$build/libflexlink_kernel_api.rlib" \
    "$here/rust_kernel.rs" -o "$build/librust_kernel.a"
cd "$build"
CFLAGS="-O3 -march=native"
gcc $CFLAGS -c kernel_expanded.c -o kernel_expanded.o
gcc $CFLAGS -c kernel_pow.c -o kernel_pow.o
gcc $CFLAGS -I. -c flexlink_c.c -o flexlink_c.o
gcc $CFLAGS -I. harness.c kernel_expanded.o kernel_pow.o flexlink_c.o librust_kernel.a -lm \
    -lpthread -ldl -o harness
echo "gcc $(gcc -dumpfullversion) $CFLAGS (no fast-math); $(rustc --version)"
./harness "${1:-10000000}" "${2:-5}"
