import math
import os

import pytest
from hypothesis import settings

import tetherwing as tw

def pytest_sessionstart(session):
    """Under pytest-xdist, the workers share out the compilation of the engine's paths (tests/warm_cache.py)."""
    worker = os.environ.get("PYTEST_XDIST_WORKER", "")
    if worker.startswith("gw"):
        from warm_cache import warm

        warm(int(worker[2:]))


# reproducible property tests: the same examples on every run, no timing-based failures
settings.register_profile("tetherwing", deadline=None, derandomize=True, database=None)
settings.load_profile("tetherwing")


@pytest.fixture(scope="session")
def polar():
    return tw.builtin_polar()


@pytest.fixture(scope="session")
def rrs_one_set():
    """RRS of Tables 4.3/4.4, one set, default tolerances."""
    return tw.run(tw.load_preset("rrs").with_updates({"sets": 1}))


def rad(x):
    return math.radians(x)


def require_ocp():
    """Skip a test of the optimal-control extra when CasADi is missing, except where the environment variable
    TETHERWING_REQUIRE_OCP is set (.ci/run's step that installs the extra), where that is a failure.

    Not CI: .ci/run's first test run has no extra installed and must pass; its OCP step sets this variable.
    """
    from tetherwing.ocp import casadi_available

    if casadi_available():
        return
    if os.environ.get("TETHERWING_REQUIRE_OCP"):
        pytest.fail("casadi (the extra tetherwing[ocp]) is missing where TETHERWING_REQUIRE_OCP is set")
    pytest.skip("casadi (the extra tetherwing[ocp]) is not installed")


def require(available, what):
    """Skip when an optional dependency is missing, except in CI (``CI`` set), where that is a failure.

    CI installs every dependency (.ci/run), so a skip there would hide a broken install step.
    """
    if available:
        return
    if os.environ.get("CI"):
        pytest.fail(f"{what} is missing in CI (the environment variable CI is set)")
    pytest.skip(f"{what} is not installed")
