"""Shared fixtures: where the test data and the mhs command are (set by CTest, see
tests/CMakeLists.txt), and the package under test, imported from the build tree."""

import os
import pathlib

import pytest

HERE = pathlib.Path(__file__).resolve().parent


@pytest.fixture(scope="session")
def data():
    return pathlib.Path(os.environ.get("MHS_TEST_DATA", HERE.parent / "data"))


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("MHS_CLI")
    if not path:
        pytest.skip("MHS_CLI is not set (CTest sets it to the mhs command)")
    return path
