#!/bin/sh
# The kernel goals of README's performance table, measured in one run and checked:
#   generated / hand-written M + r <= 1.0, accel / generated <= 1.5 (criterion, `--bench kernels`),
#   generated Rust / SymPy-C <= 0.33 (one C harness, `sympy_baseline/run.sh`),
#   RK4 right-hand sides of beam_particle >= 15 million per second (criterion, `--bench throughput`).
# Medians throughout; exits 1 when a goal is missed. Needs python3 with sympy (pip install sympy).
# Usage: sh benches/goals.sh [calls] [repeats]   (the C harness's, defaults 10000000 5)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
criterion="--warm-up-time 1 --measurement-time 3"
results="${CARGO_TARGET_DIR:-$root/target}/criterion"
# No figure of an earlier run may stand in for a bench that did not run.
rm -rf "$results/beam_particle/generated" "$results/beam_particle/handwritten" \
    "$results/beam_particle/accel" "$results/beam_particle_generated/rk4_1000_steps"
# shellcheck disable=SC2086
cargo bench -q --bench kernels -- $criterion "beam_particle/(generated|handwritten|accel)$" >&2
# shellcheck disable=SC2086
cargo bench -q --bench throughput -- $criterion "beam_particle/generated/rk4_1000_steps" >&2
harness=$(sh benches/sympy_baseline/run.sh "${1:-10000000}" "${2:-5}")
printf '%s\n' "$harness" >&2
HARNESS="$harness" python3 - "$results" <<'EOF'
import json, os, re, sys

root = sys.argv[1]

def median(bench):
    path = os.path.join(root, *bench.split("/"), "new", "estimates.json")
    with open(path) as f:
        return json.load(f)["median"]["point_estimate"]

def harness(name):
    m = re.search(rf"^{name}\s+\d+ calls x \d+: median ([0-9.]+) ns/call", os.environ["HARNESS"], re.M)
    if not m:
        sys.exit(f"no `{name}` line in the C harness's output")
    return float(m.group(1))

generated, hand, accel = (median(f"beam_particle/{b}") for b in ("generated", "handwritten", "accel"))
rk4 = median("beam_particle_generated/rk4_1000_steps")
rust, sympy = harness("rust"), harness("expanded")
rate = 4 * 1000 / rk4 * 1e3  # million right-hand sides per second: four a step, time in ns
goals = [
    ("generated / hand-written M + r", f"{generated:.1f} / {hand:.1f} ns", generated / hand, "<=", 1.0),
    ("accel / generated", f"{accel:.1f} / {generated:.1f} ns", accel / generated, "<=", 1.5),
    ("generated Rust / SymPy-C (one C harness)", f"{rust:.1f} / {sympy:.1f} ns", rust / sympy, "<=", 0.33),
    ("RK4 right-hand sides, million per second", f"1000 steps in {rk4 / 1e3:.1f} us", rate, ">=", 15.0),
]
missed = 0
for what, figures, value, op, goal in goals:
    met = value <= goal if op == "<=" else value >= goal
    missed += not met
    print(f"{what}: {figures} = {value:.2f} (goal {op} {goal}): {'met' if met else 'MISSED'}")
sys.exit(1 if missed else 0)
EOF
