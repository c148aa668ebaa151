"""The web tests' shared fixtures: the databases (dbs.py: SQLite, and PostgreSQL where one is set up)."""

from dbs import any_db, pg_db  # noqa: F401 - fixtures
