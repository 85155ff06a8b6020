#!/usr/bin/env bash
# The C99 source of every checked model, written by each model's own command line
# (`export-c`: the HMMWV's both forms through `hmmwv generic`, the bicycle and the 7-DOF
# ride car examples, the template's program), compiled by gcc and by clang at
# -std=c99 -Wall -Wextra -Wpedantic -Werror (and its header as C++ by g++ where
# installed, for the extern "C" guards); then gcc's -fstack-usage of every function,
# the table docs/c-source.md records. clang is installed by .ci/run when absent.
# Run from anywhere; writes into target/c-source-check/.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
out=target/c-source-check
bin=target/debug
flags=(-std=c99 -Wall -Wextra -Wpedantic -Werror -O2)

cargo build -p vehicle --bin hmmwv
cargo build -p vehicle-dynamics --example bicycle --example ride7_car
CARGO_TARGET_DIR="$root/target" cargo build --manifest-path templates/my-vehicle/Cargo.toml

rm -rf "$out"
mkdir -p "$out"
"$bin/hmmwv" generic --model published export-c "$out" >/dev/null
"$bin/hmmwv" generic --model coupled export-c "$out" >/dev/null
"$bin/examples/bicycle" export-c "$out" >/dev/null
"$bin/examples/ride7_car" export-c "$out" >/dev/null
"$bin/my-vehicle" export-c "$out" >/dev/null

compilers=(gcc clang)
for cc in "${compilers[@]}"; do
    command -v "$cc" >/dev/null || { echo "error: $cc is not installed (.ci/run installs clang)" >&2; exit 1; }
done
for source in "$out"/*.c; do
    stem=$(basename "$source" .c)
    for cc in "${compilers[@]}"; do
        "$cc" "${flags[@]}" -c "$source" -o "$out/$stem.$cc.o"
    done
    if command -v g++ >/dev/null; then
        g++ -std=c++11 -Wall -Wextra -Werror -fsyntax-only -x c++ "$out/$stem.h"
    fi
    (cd "$out" && gcc "${flags[@]}" -fstack-usage -c "$stem.c" -o "$stem.stack.o")
    echo "$stem: gcc and clang accept it at ${flags[*]}; stack per function (bytes, gcc -O2 x86-64):"
    # gcc writes FILE:LINE:COLUMN:FUNCTION BYTES KIND per function
    sed 's/^[^:]*:[0-9]*:[0-9]*:/    /' "$out/$stem.stack.su"
done
