import pytest


@pytest.fixture(scope="session")
def engine():
    from relnav.bridge import get_engine
    return get_engine()
