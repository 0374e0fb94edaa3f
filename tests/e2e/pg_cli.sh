#!/usr/bin/env bash
# End-to-end test of the command line on a PostgreSQL library (issue 26):
# the 174 Bandai Namco clips imported into the server, `library info`,
# `retrieve` and `search` ranking exactly as on an SQLite library of the same
# clips, two imports at once, a read-only role, passwords never printed, and a
# stopped server (exit 2, a clear message).
# Usage: pg_cli.sh MOTIONSKETCH SHARED_DIR TESTS_DIR   ($MS_PG_DIR: the pg_cluster fixture's folder)
set -uo pipefail
exe=$1 shared=$2 tests=$3
data="$shared/data/bandai-namco-1/data"
sketch="$tests/ui/data/wave.msketch.json"
if [ -z "${MS_PG_DIR:-}" ] || [ ! -f "$MS_PG_DIR/uri" ]; then
  echo "SKIP: no PostgreSQL test cluster: $(cat "${MS_PG_DIR:-/nonexistent}/skip" 2>/dev/null || echo 'MS_PG_DIR not set')"
  exit 77
fi
if [ ! -d "$data" ]; then echo "SKIP: no shared data at $data"; exit 77; fi
if $exe library info --db postgresql://127.0.0.1:1/x 2>&1 | grep -q "built without PostgreSQL"; then
  echo "SKIP: this motionsketch was built without PostgreSQL"; exit 77
fi
tmp=$(mktemp -d)
second="$tmp/second"
cleanup() { bash "$(dirname "$0")/pg_cluster.sh" stop "$second" >/dev/null 2>&1; rm -rf "$tmp"; }
trap cleanup EXIT
export MOTIONSKETCH_CACHE_DIR="$tmp/cache"
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
bin=$(cat "$MS_PG_DIR/bin")
admin=$(cat "$MS_PG_DIR/uri")
sql() { PGOPTIONS="-c client_min_messages=warning" "$bin/psql" -X -At -v ON_ERROR_STOP=1 "${admin/\/motionsketch\?//$1?}" -c "$2"; }
dburi() { echo "${admin/\/motionsketch\?//$1?}"; }
port=$(cat "$MS_PG_DIR/port")
json() { python3 -c "import json,sys; j=json.loads(sys.stdin.read()); print($1)"; }

for d in ms_cli ms_cli_twice; do
  sql postgres "DROP DATABASE IF EXISTS $d WITH (FORCE)" >/dev/null
  sql postgres "CREATE DATABASE $d" >/dev/null
done
db=$(dburi ms_cli)

# The whole folder into the server and into a file.
$exe library import "$data" --db "$db" --json >"$tmp/imp.json" 2>"$tmp/imp.err"; rc=$?
check "import into the server exits 0 ($rc)" "[ $rc -eq 0 ]"
check "import: 174 imported" "[ \"\$(json 'j[\"imported\"]' <"$tmp/imp.json")\" = 174 ]"
$exe library import "$data" --db "$tmp/lib.sqlite" --json >/dev/null 2>&1
check "the rows are in the server" "[ \"\$(sql ms_cli 'SELECT count(*), sum(frames) FROM clips')\" = '174|31914' ]"
check "the search data is in the server (positions + 4 histogram kinds per clip)" \
  "[ \"\$(sql ms_cli 'SELECT count(*) FROM clip_data')\" = 870 ]"
$exe library info --db "$db" --json >"$tmp/info.json" 2>"$tmp/info.err"; rc=$?
check "library info exits 0 ($rc)" "[ $rc -eq 0 ]"
check "library info: 174 clips, 31914 frames" \
  "[ \"\$(json 'j[\"clips\"], j[\"frames\"]' <"$tmp/info.json")\" = '174 31914' ]"
envinfo=$(MOTIONSKETCH_DB="$db" $exe library info --json 2>/dev/null | json 'j["clips"]')
check "\$MOTIONSKETCH_DB=postgresql://... is the default library ($envinfo clips)" "[ \"$envinfo\" = 174 ]"
again=$($exe library import "$data" --db "$db" --json 2>/dev/null | json 'j["imported"], j["skipped"]')
check "import again: 0 imported, 174 skipped ($again)" "[ \"$again\" = '0 174' ]"

# The same rankings as the file library (results without the timing).
rank() { python3 -c "import json,sys; j=json.loads(sys.stdin.read()); j.pop('timing_ms', None); print(json.dumps(j.get('results', j.get('hits')), sort_keys=True))"; }
$exe retrieve "$sketch" --db "$tmp/lib.sqlite" --top 10 --json 2>/dev/null | rank >"$tmp/r_file"
$exe retrieve "$sketch" --db "$db" --top 10 --json 2>"$tmp/r.err" | rank >"$tmp/r_pg"
$exe retrieve "$sketch" --db "$db" --top 10 --json 2>/dev/null | rank >"$tmp/r_pg2"
check "retrieve found results" "[ -s $tmp/r_file ] && [ \"\$(cat $tmp/r_file)\" != '[]' ] && [ \"\$(cat $tmp/r_file)\" != 'null' ]"
check "retrieve ranks as on the file library" "cmp -s $tmp/r_file $tmp/r_pg"
check "retrieve again (local copy) ranks the same" "cmp -s $tmp/r_file $tmp/r_pg2"
q=dataset-1_walk_normal_001
$exe search --query $q --db "$tmp/lib.sqlite" --top 10 --json 2>/dev/null >"$tmp/s_file.json"
$exe search --query $q --db "$db" --top 10 --json 2>"$tmp/s.err" >"$tmp/s_pg.json"
hits() { python3 -c "import json,sys; j=json.loads(sys.stdin.read()); print(json.dumps([(h['clip'], h['dissimilarity']) for h in j['results']]))"; }
check "search ranks as on the file library" \
  "[ -s $tmp/s_pg.json ] && [ \"\$(hits <$tmp/s_file.json)\" = \"\$(hits <$tmp/s_pg.json)\" ]"

# Two imports at once: each clip exactly once.
twice=$(dburi ms_cli_twice)
$exe library init --db "$twice" >/dev/null 2>&1
$exe library import "$data" --db "$twice" --no-histograms --json >"$tmp/a.json" 2>/dev/null &
pa=$!
$exe library import "$data" --db "$twice" --no-histograms --json >"$tmp/b.json" 2>/dev/null &
pb=$!
wait $pa; ra=$?
wait $pb; rb=$?
check "two imports at once both exit 0 ($ra $rb)" "[ $ra -eq 0 ] && [ $rb -eq 0 ]"
sum=$(python3 -c "import json; a=json.load(open('$tmp/a.json')); b=json.load(open('$tmp/b.json')); print(a['imported']+b['imported'], a['imported']+a['skipped'], b['imported']+b['skipped'])")
check "two imports at once: 174 imported between them, each saw all ($sum)" "[ \"$sum\" = '174 174 174' ]"
check "two imports at once: each clip exactly once" \
  "[ \"\$(sql ms_cli_twice 'SELECT count(*), count(DISTINCT name) FROM clips')\" = '174|174' ]"

# A read-only role: reads, cannot import; its password never printed.
sql ms_cli "DROP ROLE IF EXISTS ms_cli_reader; CREATE ROLE ms_cli_reader LOGIN PASSWORD 'cli-Reader-Pw' IN ROLE motionsketch_reader" >/dev/null
reader="postgresql://ms_cli_reader:cli-Reader-Pw@127.0.0.1:$port/ms_cli"
$exe library info --db "$reader" --json >"$tmp/ri.json" 2>"$tmp/ri.err"; rc=$?
check "a reader reads the library ($rc)" "[ $rc -eq 0 ] && [ \"\$(json 'j[\"clips\"]' <$tmp/ri.json)\" = 174 ]"
check "info --json shows the URI without the password" "grep -q 'ms_cli_reader@127.0.0.1' $tmp/ri.json && ! grep -q 'cli-Reader-Pw' $tmp/ri.json"
mkdir -p "$tmp/one"
cp "$data/dataset-1_walk_normal_001.bvh" "$tmp/one/x_new.bvh"
$exe library import "$tmp/one" --db "$reader" --json >"$tmp/ro.json" 2>"$tmp/ro.err"; rc=$?
check "a reader cannot import (exit $rc)" "[ $rc -ne 0 ] && grep -q 'may only read' $tmp/ro.err"
check "nothing was written by the reader" "[ \"\$(sql ms_cli 'SELECT count(*) FROM clips')\" = 174 ]"
check "no password in the reader's messages" "! grep -q 'cli-Reader-Pw' $tmp/ro.err $tmp/ro.json"
$exe library info --db "postgresql://ms_cli_reader:Wrong-Pw-1@127.0.0.1:$port/ms_cli" >/dev/null 2>"$tmp/wp.err"; rc=$?
check "a wrong password exits 2 without repeating it ($rc)" "[ $rc -eq 2 ] && ! grep -q 'Wrong-Pw-1' $tmp/wp.err"

# A server that stops answering (a table held by another session): the statement timeout ends the wait, exit 2.
PGOPTIONS="-c client_min_messages=warning" "$bin/psql" -X -q "$(dburi ms_cli)" \
  -c "BEGIN; LOCK TABLE clips IN ACCESS EXCLUSIVE MODE; SELECT pg_sleep(25); COMMIT;" >/dev/null 2>&1 &
locker=$!
sleep 1
PGOPTIONS="-c statement_timeout=2s" timeout 60 $exe library info --db "$db" >/dev/null 2>"$tmp/hang.err"; rc=$?
check "a server that stops answering: exit 2, not a hang ($rc: $(head -c 200 $tmp/hang.err))" \
  "[ $rc -eq 2 ] && grep -q 'no answer within the statement timeout' $tmp/hang.err"
sql postgres "SELECT pg_terminate_backend(pid) FROM pg_stat_activity WHERE datname = 'ms_cli' AND query LIKE '%pg_sleep%' AND pid <> pg_backend_pid()" >/dev/null
wait $locker 2>/dev/null

# A stopped server: exit 2 with a clear message, never a hang.
if bash "$(dirname "$0")/pg_cluster.sh" start "$second" >/dev/null; then
  s2=$(cat "$second/uri")
  $exe library import "$data/dataset-1_walk_normal_001.bvh" --db "$s2" >/dev/null 2>&1
  c2=$(cat "$second/cluster")
  if [ "$(id -u)" -eq 0 ]; then runuser -u postgres -- "$bin/pg_ctl" -D "$c2/data" -m fast -w stop >/dev/null
  else "$bin/pg_ctl" -D "$c2/data" -m fast -w stop >/dev/null; fi
  for cmd in "library info" "retrieve $sketch" "search --query dataset-1_walk_normal_001" "library import $data/dataset-1_bow_normal_001.bvh"; do
    timeout 60 $exe $cmd --db "$s2" >/dev/null 2>"$tmp/down.err"; rc=$?
    check "$cmd on a stopped server exits 2 ($rc)" "[ $rc -eq 2 ] && grep -q 'the library server is unreachable' $tmp/down.err"
  done
else
  echo "FAIL: could not start a second cluster for the stopped-server case"; fail=1
fi
exit $fail
