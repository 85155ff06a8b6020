#!/usr/bin/env bash
# Every exported model's FMU checked with FMPy (a real FMI 2.0 importer) and its C
# library tested from C, all against native reference runs, in one Python process, then
# its source-code FMU compiled by FMPy against the binary FMU and the reference: the
# published HMMWV (hmmwv-fmu, hmmwv-capi), the coupled HMMWV, the bicycle, the 7-DOF ride
# car (embed/models/*) and the template's model (templates/my-vehicle, built with this
# workspace's target directory so that its registry dependencies are not built twice;
# its command line's run is compared with the reference too).
# Run from anywhere; .ci/run calls it. Writes into target/fmu-check/ and keeps FMPy in
# the virtual environment target/fmpy-venv/ (created on first use).
set -euo pipefail
cd "$(dirname "$0")/../../.."
root=$PWD
out=target/fmu-check
venv=target/fmpy-venv
fmpy_version=0.3.32
bin=target/debug

# One dev-profile build, shared with the test step's artifacts: the libraries, the
# packager, the header writer and the reference runs.
cargo build -p hmmwv-fmu -p hmmwv-capi -p hmmwv14-embed -p bicycle-embed -p ride7-embed \
    -p model-fmu -p model-capi -p embed-check
CARGO_TARGET_DIR="$root/target" cargo build --manifest-path templates/my-vehicle/Cargo.toml

rm -rf "$out"
mkdir -p "$out"
"$bin/embed-reference" --out "$out"
# the template's model through its generic command line, RK4 at the reference's step
step=$(sed 's/.*"internal_step": \([^,]*\),.*/\1/' "$out/MyQuarterCar.json")
"$bin/my-vehicle" run --initial zero --input zr=0.05 --duration 2 --sample 0.01 \
    --integrator rk4 --dt "$step" --out "$out/my-vehicle-run.csv"

cases=()
source_cases=()
# library for the FMU, library for C, C prefix, C type prefix
while read -r fmu_lib c_lib prefix camel; do
    fmu=$("$bin/fmu-package" --library "$bin/lib$fmu_lib.so" --out "$out")
    source_fmu=$("$bin/fmu-package" --library "$bin/lib$fmu_lib.so" --out "$out" --source)
    source_cases+=("$source_fmu:$fmu")
    "$bin/c-header" --library "$bin/lib$c_lib.so" --prefix "$prefix" --out "$out/$prefix.h"
    upper=$(echo "$prefix" | tr '[:lower:]' '[:upper:]')
    cc -std=c99 -Wall -Wextra -Werror -pedantic -I "$out" \
        -DMODEL_HEADER="\"$prefix.h\"" -DPREFIX="$prefix" -DUPPER="$upper" -DCAMEL="$camel" \
        embed/model-capi/tests/any_model.c "$bin/lib$c_lib.a" -lm -lpthread -ldl \
        -o "$out/$prefix-c-check"
    case="$fmu:$out/$prefix-c-check"
    [ "$prefix" = my_vehicle ] && case="$case:$out/my-vehicle-run.csv"
    cases+=("$case")
done <<'MODELS'
hmmwv_fmu hmmwv_capi hmmwv Hmmwv
hmmwv14_embed hmmwv14_embed hmmwv14 Hmmwv14
bicycle_embed bicycle_embed bicycle Bicycle
ride7_embed ride7_embed ride7 Ride7
my_vehicle my_vehicle my_vehicle MyVehicle
MODELS

if ! "$venv/bin/python" -c "import fmpy" 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet --disable-pip-version-check "fmpy==$fmpy_version"
fi
"$venv/bin/python" embed/fmu/tests/test_fmu.py "$out" "${cases[@]}"
# the source-code FMUs' C (the FMI functions with the model) compiles with -Werror by gcc
# and clang (when installed: .ci/run installs it) against FMPy's FMI 2.0 headers
fmi_headers=$("$venv/bin/python" -c "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))")
for case in "${source_cases[@]}"; do
    source_fmu=${case%%:*}
    sources="$out/$(basename "$source_fmu" .source.fmu)-sources"
    rm -rf "$sources"
    "$venv/bin/python" -c "import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])" "$source_fmu" "$sources"
    for cc in gcc clang; do
        if command -v "$cc" >/dev/null; then
            "$cc" -std=c99 -Wall -Wextra -Wpedantic -Werror -O2 -fPIC -shared -I "$sources/sources" \
                -I "$fmi_headers" "$sources"/sources/*.c -lm -o "$sources/$cc.so"
        fi
    done
done
# the source-code FMUs, compiled by FMPy (CMake and cc), against the binaries and the
# references
"$venv/bin/python" embed/fmu/tests/test_source_fmu.py "$out" "${source_cases[@]}"
