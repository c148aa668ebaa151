#!/usr/bin/env bash
# A PostgreSQL server for the tests of `ballthrow play --db postgresql://...`: Debian's `postgresql`,
# installed when missing, its cluster started when down, a role and a database for the tests made
# when absent. Idempotent: run it as often as you like. Prints the URL the tests read from
# BALLTHROW_TEST_POSTGRES (.ci/run exports it).
set -euo pipefail
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
if ! command -v pg_lsclusters >/dev/null 2>&1 || [ -z "$(ls /usr/lib/postgresql 2>/dev/null)" ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq >&2
  $SUDO apt-get install -y -qq postgresql >/dev/null
fi
VERSION=$(ls /usr/lib/postgresql | sort -n | tail -1)
if ! pg_lsclusters -h | awk -v v="$VERSION" '$1 == v' | grep -q .; then
  $SUDO pg_createcluster "$VERSION" main >&2
fi
CLUSTER=$(pg_lsclusters -h | awk -v v="$VERSION" '$1 == v {print $2; exit}')
PORT=$(pg_lsclusters -h | awk -v v="$VERSION" '$1 == v {print $3; exit}')
if ! pg_lsclusters -h | awk -v v="$VERSION" '$1 == v {print $4; exit}' | grep -q online; then
  $SUDO pg_ctlcluster "$VERSION" "$CLUSTER" start >&2
fi
for _ in $(seq 1 60); do  # wait on the server itself, not on time
  pg_isready -q -h 127.0.0.1 -p "$PORT" && break
  sleep 0.5
done
pg_isready -q -h 127.0.0.1 -p "$PORT"
if [ "$(id -u)" -eq 0 ]; then
  psql_() { su postgres -s /bin/sh -c "psql -p $PORT -v ON_ERROR_STOP=1 -qtAc \"$1\""; }
else
  psql_() { sudo -u postgres psql -p "$PORT" -v ON_ERROR_STOP=1 -qtAc "$1"; }
fi
if [ "$(psql_ "SELECT 1 FROM pg_roles WHERE rolname = 'ballthrow'")" != "1" ]; then
  psql_ "CREATE ROLE ballthrow LOGIN CREATEDB PASSWORD 'ballthrow'" >/dev/null
fi
if [ "$(psql_ "SELECT 1 FROM pg_database WHERE datname = 'ballthrow_test'")" != "1" ]; then
  psql_ "CREATE DATABASE ballthrow_test OWNER ballthrow" >/dev/null
fi
echo "postgresql://ballthrow:ballthrow@127.0.0.1:${PORT}/ballthrow_test"
