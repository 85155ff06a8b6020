#!/usr/bin/env bash
# Packages the HMMWV FMU and checks it with FMPy (a real FMI 2.0 importer) against the
# native simulation. Run from anywhere; .ci/run calls it. Writes into target/fmu-check/
# and keeps FMPy in the virtual environment target/fmpy-venv/ (created on first use).
set -euo pipefail
cd "$(dirname "$0")/../../.."

out=target/fmu-check
venv=target/fmpy-venv
fmpy_version=0.3.32

# the FMU library (libhmmwv_fmu.so), its packager and the native program
cargo build -p hmmwv-fmu -p vehicle --lib --bins
mkdir -p "$out"
target/debug/hmmwv-fmu --out "$out"

# native run: a -45 degree handwheel step held from t = 0, coasting from 120 km/h, RK4 at 1 ms
printf 'time_s,handwheel_deg\n0,-45\n3,-45\n' > "$out/steer.csv"
target/debug/hmmwv run steer-file --steer-file "$out/steer.csv" --speed 120 \
    --speed-control coast --duration 3 --dt 0.001 --out "$out/native.csv"

if ! "$venv/bin/python" -c "import fmpy" 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet --disable-pip-version-check "fmpy==$fmpy_version"
fi
"$venv/bin/python" embed/fmu/tests/test_fmu.py "$out/Hmmwv14Published.fmu" "$out/native.csv"
