"""Fixtures: the CLI binary to compare with and the Princeton benchmark.

The CLI is ``$BFG_CLI``, else ``target/release/bfg`` of this repository
(``cargo build --release -p bfg-cli``); tests that compare with it skip,
saying so, when it is missing. The benchmark is ``$BFG_PSB``, else
``../shared/data/psb`` next to the repository, else ``target/psb`` (the
order of ``bfg_eval::data::locate_psb``); its tests skip when it is absent.
"""

import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]


def _cli():
    p = Path(os.environ.get("BFG_CLI", REPO / "target" / "release" / "bfg"))
    return p if p.is_file() else None


def _psb():
    candidates = [os.environ.get("BFG_PSB"), REPO.parent / "shared" / "data" / "psb", REPO / "target" / "psb"]
    for c in candidates:
        if c and (Path(c) / "off" / "1.off").is_file():
            return Path(c)
    return None


@pytest.fixture(scope="session")
def cli():
    p = _cli()
    if p is None:
        pytest.skip("no CLI binary: build it with `cargo build --release -p bfg-cli` or set BFG_CLI")
    return p


@pytest.fixture(scope="session")
def psb():
    p = _psb()
    if p is None:
        pytest.skip("Princeton benchmark not found (BFG_PSB, ../shared/data/psb, target/psb)")
    return p


def run(cli, *args):
    """Runs the CLI, returning (exit code, stdout, stderr)."""
    r = subprocess.run([str(cli), *map(str, args)], capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr
