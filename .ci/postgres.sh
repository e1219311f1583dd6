#!/usr/bin/env bash
# A throw-away PostgreSQL server for the tests (issue 13), run as the `postgres` user on a
# free local port with its own socket folder. Installs Debian's `postgresql` if missing.
#
#   source .ci/postgres.sh && teachbot_pg_start   # exports TEACHBOT_TEST_PG=postgresql://...
#   ...run the tests...
#   teachbot_pg_stop
#
# or as a command:  .ci/postgres.sh start   (prints `export TEACHBOT_TEST_PG=...` and the
# data folder)  /  .ci/postgres.sh stop DATADIR

teachbot_pg_bindir() {
    local dir
    for dir in /usr/lib/postgresql/*/bin; do
        if [ -x "$dir/initdb" ]; then echo "$dir"; return 0; fi
    done
    if command -v pg_config >/dev/null && [ -x "$(pg_config --bindir)/initdb" ]; then
        pg_config --bindir; return 0
    fi
    return 1
}

teachbot_pg_install() {
    if teachbot_pg_bindir >/dev/null; then return 0; fi
    local sudo=""
    [ "$(id -u)" = 0 ] || sudo=sudo
    $sudo apt-get update -q >/dev/null
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q postgresql >/dev/null
    # Debian's package starts a cluster of its own on 5432; the tests use their own server
    $sudo service postgresql stop >/dev/null 2>&1 || true
}

teachbot_pg_free_port() {
    python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# as_postgres CMD...: run a command as the postgres user (or as ourselves when not root)
teachbot_pg_as() {
    if [ "$(id -u)" = 0 ]; then runuser -u postgres -- "$@"; else "$@"; fi
}

teachbot_pg_start() {
    teachbot_pg_install
    local bin port base
    bin=$(teachbot_pg_bindir)
    port=$(teachbot_pg_free_port)
    base=$(mktemp -d /tmp/teachbot-pg.XXXXXX)
    chmod 755 "$base"
    [ "$(id -u)" = 0 ] && chown postgres "$base"
    teachbot_pg_as "$bin/initdb" -D "$base/data" -A trust -U postgres --no-sync >"$base/initdb.log"
    # the same settings in the cluster's own config, so that a restart (the tests restart
    # the server under load) comes back on the same port and socket folder
    printf "port = %s\nunix_socket_directories = '%s'\nlisten_addresses = '127.0.0.1'\n" \
        "$port" "$base" | teachbot_pg_as tee -a "$base/data/postgresql.auto.conf" >/dev/null
    teachbot_pg_as "$bin/pg_ctl" -D "$base/data" -l "$base/server.log" -w \
        -o "-p $port -k $base -c listen_addresses=127.0.0.1" start >/dev/null
    export TEACHBOT_TEST_PG="postgresql://postgres@127.0.0.1:$port/postgres"
    export TEACHBOT_PG_DIR="$base"
    echo "export TEACHBOT_TEST_PG=$TEACHBOT_TEST_PG"
    echo "export TEACHBOT_PG_DIR=$TEACHBOT_PG_DIR"
}

teachbot_pg_stop() {
    local base=${1:-${TEACHBOT_PG_DIR:-}}
    [ -n "$base" ] && [ -d "$base/data" ] || return 0
    teachbot_pg_as "$(teachbot_pg_bindir)/pg_ctl" -D "$base/data" -m fast -w stop >/dev/null || true
    rm -rf "$base"
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
    set -euo pipefail
    case "${1:-}" in
        start) teachbot_pg_start ;;
        stop) teachbot_pg_stop "${2:-}" ;;
        *) echo "usage: $0 start | stop DATADIR" >&2; exit 2 ;;
    esac
fi
