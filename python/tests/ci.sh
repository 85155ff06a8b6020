#!/usr/bin/env bash
# The Python package's CI step (.ci/run calls it): a virtual environment with the
# package's test dependencies (target/python-venv, created on first use), the crate's
# formatting and lints, `pip install ./python` as README says (one release build, in
# the workspace's target directory so registry dependencies are shared), then pytest:
# the package's tests, the reduced Dask study on a LocalCluster with 2 workers.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
venv=target/python-venv
export CARGO_TARGET_DIR="$root/target"

if ! "$venv/bin/python" -c "import maturin, numpy, pytest, distributed, fmpy, pandas, matplotlib" 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet --disable-pip-version-check "maturin>=1.5,<2" numpy pytest \
        "dask[distributed]" "fmpy==0.3.32" pandas matplotlib
fi
export PYO3_PYTHON="$root/$venv/bin/python"
# the build backend (maturin) runs from the environment's bin
export PATH="$root/$venv/bin:$PATH"

cargo fmt --manifest-path python/Cargo.toml --check
cargo clippy --manifest-path python/Cargo.toml --all-targets -- -D warnings

start=$SECONDS
"$venv/bin/pip" install --quiet --disable-pip-version-check --no-build-isolation \
    --force-reinstall --no-deps ./python
echo "pip install ./python: $((SECONDS - start)) s"

# the Rust programs and libraries the tests compare with (built already by the steps before)
cargo build -p vehicle --bin hmmwv -p hmmwv-capi -p bicycle-embed
cargo build --manifest-path templates/my-vehicle/Cargo.toml
# from the root, so that the installed package is tested, not the source directory
"$venv/bin/python" -m pytest -q python/tests
