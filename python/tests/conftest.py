"""Shared fixtures: the repository root, the `granshear` command line (built by cargo if
needed, or $GRANSHEAR_BIN), and the hashes tests/golden.rs pins (read through tests/golden-hash.sh, so that the
tests compare with the pinned constants themselves, not with copies)."""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def golden_hash(name: str) -> int:
    """The hash tests/golden.rs pins for its test `name`."""
    out = subprocess.run(
        ["bash", str(ROOT / "tests" / "golden-hash.sh"), name],
        check=True,
        capture_output=True,
        text=True,
    )
    return int(out.stdout.strip(), 16)


@pytest.fixture(scope="session")
def cli() -> Path:
    """The release `granshear` binary of this checkout (cargo builds it if it is stale), or
    the one the environment variable GRANSHEAR_BIN names."""
    if "GRANSHEAR_BIN" in os.environ:
        return Path(os.environ["GRANSHEAR_BIN"])
    subprocess.run(
        ["cargo", "build", "--release", "-p", "granshear", "--quiet"], cwd=ROOT, check=True
    )
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    if not target.is_absolute():
        target = ROOT / target
    return target / "release" / "granshear"


def run(cli: Path, *args: str) -> str:
    """Runs the command line; fails the test with its stderr if it fails."""
    p = subprocess.run([str(cli), *map(str, args)], capture_output=True, text=True)
    assert p.returncode == 0, f"granshear {' '.join(map(str, args))}: {p.stderr}"
    return p.stdout
