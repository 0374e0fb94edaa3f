#!/usr/bin/env bash
# A throwaway PostgreSQL cluster for the server-library tests.
#   pg_cluster.sh start DIR   initdb in a fresh /tmp folder (as the postgres user when run as root), a server on a
#                             unix socket there and a free loopback port; writes DIR/uri (superuser URI, socket),
#                             DIR/tcp_uri (the same over 127.0.0.1) and DIR/port. No server installed: writes
#                             DIR/skip with the reason and exits 0 (the tests then skip).
#   pg_cluster.sh stop DIR    stops the server and removes its folder and DIR.
# Authentication: trust on the socket, scram-sha-256 (passwords) on loopback.
set -euo pipefail
cmd=${1:?start|stop}
dir=${2:?folder}
bin=""
for d in /usr/lib/postgresql/*/bin; do [ -x "$d/initdb" ] && bin=$d; done
as_owner() {
  if [ "$(id -u)" -eq 0 ]; then runuser -u postgres -- "$@"; else "$@"; fi
}
case "$cmd" in
start)
  rm -rf "$dir"
  mkdir -p "$dir"
  if [ -z "$bin" ]; then
    echo "no PostgreSQL server installed (/usr/lib/postgresql/*/bin/initdb): server-library tests skip" | tee "$dir/skip"
    exit 0
  fi
  if [ "$(id -u)" -eq 0 ] && ! id postgres >/dev/null 2>&1; then
    echo "running as root and there is no 'postgres' user to run the server: server-library tests skip" | tee "$dir/skip"
    exit 0
  fi
  pgdir=$(mktemp -d /tmp/motionsketch-pg.XXXXXX)
  echo "$pgdir" >"$dir/cluster"
  if [ "$(id -u)" -eq 0 ]; then chown postgres "$pgdir"; fi
  chmod 755 "$pgdir"
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  as_owner "$bin/initdb" -D "$pgdir/data" -U postgres --auth-local=trust --auth-host=scram-sha-256 -E UTF8 \
    --no-sync >"$pgdir/initdb.log" 2>&1 || { cat "$pgdir/initdb.log" >&2; exit 1; }
  as_owner "$bin/pg_ctl" -D "$pgdir/data" -l "$pgdir/server.log" -w -t 30 start \
    -o "-k $pgdir -p $port -c listen_addresses=127.0.0.1 -c fsync=off -c max_connections=40" >/dev/null ||
    { cat "$pgdir/server.log" >&2; exit 1; }
  as_owner "$bin/psql" -h "$pgdir" -p "$port" -U postgres -d postgres -qc "CREATE DATABASE motionsketch" >/dev/null
  enc=$(python3 -c 'import sys, urllib.parse; print(urllib.parse.quote(sys.argv[1], safe=""))' "$pgdir")
  echo "postgresql://postgres@/motionsketch?host=$enc&port=$port" >"$dir/uri"
  echo "postgresql://127.0.0.1:$port/motionsketch" >"$dir/tcp_uri"
  echo "$port" >"$dir/port"
  echo "$bin" >"$dir/bin"
  echo "$pgdir" >"$dir/socket_dir"
  echo "PostgreSQL cluster in $pgdir (socket and 127.0.0.1:$port)"
  ;;
stop)
  pgdir=$(cat "$dir/cluster" 2>/dev/null || true)
  if [ -n "$bin" ] && [ -n "$pgdir" ] && [ -f "$pgdir/data/postmaster.pid" ]; then
    as_owner "$bin/pg_ctl" -D "$pgdir/data" -m immediate -w stop >/dev/null 2>&1 || true
  fi
  case "$pgdir" in /tmp/motionsketch-pg.*) rm -rf "$pgdir" ;; esac
  rm -rf "$dir"
  ;;
*)
  echo "usage: pg_cluster.sh start|stop DIR" >&2
  exit 2
  ;;
esac
