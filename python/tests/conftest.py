"""Shared fixtures: the FastFiz reference data beside the repository (../shared/fixtures/fastfiz),
or where GHOSTBALL_FIXTURES points."""

import json
import os
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
FIXTURES = pathlib.Path(os.environ.get("GHOSTBALL_FIXTURES",
                                       REPO.parent / "shared" / "fixtures" / "fastfiz"))


def _load(name):
    path = FIXTURES / name
    if not path.exists():
        pytest.fail(f"FastFiz fixture {path} is missing (../shared beside the repository)")
    with open(path, encoding="utf-8") as f:
        return json.load(f)["cases"]


@pytest.fixture(scope="session")
def physics_cases():
    return _load("physics.json")


@pytest.fixture(scope="session")
def rules_cases():
    return _load("rules.json")
