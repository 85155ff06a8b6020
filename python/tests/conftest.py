"""Shared fixtures: the repository's Rust programs and libraries the tests compare
with (built by ``cargo`` when missing), and CSV reading."""

import csv
import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))


def cargo_artifact(name: str, *build_args: str) -> pathlib.Path:
    """``target/debug/NAME``, built with ``cargo build BUILD_ARGS`` if it is missing."""
    path = TARGET / "debug" / name
    if not path.exists():
        subprocess.run(["cargo", "build", *build_args], cwd=ROOT, check=True)
    return path


@pytest.fixture(scope="session")
def hmmwv_cli() -> pathlib.Path:
    return cargo_artifact("hmmwv", "-p", "vehicle", "--bin", "hmmwv")


@pytest.fixture(scope="session")
def hmmwv_capi() -> pathlib.Path:
    return cargo_artifact("libhmmwv_capi.so", "-p", "hmmwv-capi")


@pytest.fixture(scope="session")
def bicycle_library() -> pathlib.Path:
    return cargo_artifact("libbicycle_embed.so", "-p", "bicycle-embed")


def read_csv(path) -> dict:
    """Columns of a CSV by header name, as float arrays (names without ``[unit]``)."""
    with open(path, newline="") as file:
        rows = list(csv.reader(file))
    header = [name.split("[")[0] for name in rows[0]]
    values = np.array([[float(v) for v in row] for row in rows[1:]])
    return {name: values[:, k] for k, name in enumerate(header)}


def assert_close(actual, expected, rtol=1e-12, name=""):
    """Equal to ``rtol`` of the larger magnitude of the two (or of 1 near zero)."""
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, name
    scale = np.maximum(np.maximum(np.abs(actual), np.abs(expected)), 1.0)
    worst = np.max(np.abs(actual - expected) / scale) if actual.size else 0.0
    assert worst <= rtol, f"{name}: relative difference {worst:e}"


def template_artifact(name: str) -> pathlib.Path:
    """The template crate's ``target/debug/NAME``, built (with this workspace's
    target directory, as check-fmu.sh builds it) if it is missing."""
    path = TARGET / "debug" / name
    if not path.exists():
        subprocess.run(["cargo", "build", "--manifest-path",
                        str(ROOT / "templates/my-vehicle/Cargo.toml")], cwd=ROOT, check=True,
                       env={**os.environ, "CARGO_TARGET_DIR": str(TARGET)})
    return path


@pytest.fixture(scope="session")
def template_library() -> pathlib.Path:
    return template_artifact("libmy_vehicle.so")


@pytest.fixture(scope="session")
def template_cli() -> pathlib.Path:
    return template_artifact("my-vehicle")
