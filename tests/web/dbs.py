"""The databases the game's tests run on: a SQLite file, and a real PostgreSQL server where
BALLTHROW_TEST_POSTGRES names one (.ci/run starts one with .ci/postgres.sh and always sets it; in
CI its absence is a failure, never a skip). Each PostgreSQL test gets a database of its own,
dropped after it."""

import os
import secrets

import pytest

PG_ENV = "BALLTHROW_TEST_POSTGRES"
NO_PG = (f"{PG_ENV} is unset: no PostgreSQL server to test against (bash .ci/postgres.sh starts one and prints "
         f"the URL to export; .ci/run always does)")  # fmt: skip


def postgres_url() -> str:
    """The server's URL, or a skip with the reason (a failure in CI, where .ci/run sets it)."""
    url = os.environ.get(PG_ENV)
    if not url:
        if os.environ.get("CI"):
            pytest.fail(f"{PG_ENV} is unset in CI: .ci/run must start PostgreSQL and export it")
        pytest.skip(NO_PG)
    return url


@pytest.fixture
def pg_db():
    """A fresh database on the test server: its URL; dropped after the test."""
    import psycopg

    base = postgres_url()
    name = f"bt_{secrets.token_hex(6)}"
    with psycopg.connect(base, autocommit=True) as con:
        con.execute(f"CREATE DATABASE {name}")
    head, _, tail = base.rpartition("/")
    query = tail.partition("?")[2]
    yield f"{head}/{name}" + (f"?{query}" if query else "")
    with psycopg.connect(base, autocommit=True) as con:
        con.execute(f"DROP DATABASE IF EXISTS {name} WITH (FORCE)")


@pytest.fixture(params=["sqlite", "postgresql"])
def any_db(request, tmp_path):
    """Each test twice: on a SQLite file, and on a PostgreSQL database of its own."""
    if request.param == "sqlite":
        return str(tmp_path / "scores.sqlite3")
    return request.getfixturevalue("pg_db")
