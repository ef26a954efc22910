#!/usr/bin/env bash
# Serves a benchmark database (ompl_benchmark_statistics -d DB) with Debian's Planner Arena, the
# R/Shiny app of package ompl-plannerarena, on 127.0.0.1 (docs/ompl-benchmark.md#planner-arena).
#   scripts/plannerarena.sh [--port 8888] [--install-only] DB
# Installs what is missing with apt-get (no recommends): R and the R packages the app loads, but
# not r-cran-v8 (the app does not need it, and it conflicts with a nodejs from outside Debian).
# The app's files come from the installed ompl-plannerarena, or else from its .deb unpacked into
# the cache folder. Debian 12 has no R package `pool`, which the app loads for one call
# (dbPool); unless R has it, a two-line stand-in built into the cache folder takes its place, on R_LIBS.
# Cache folder: ${XDG_CACHE_HOME:-$HOME/.cache}/ompl_aatsipp/plannerarena (OMPL_AATSIPP_CACHE_DIR
# replaces ${XDG_CACHE_HOME:-$HOME/.cache}/ompl_aatsipp).
# Exit codes: 0 stopped by a signal after serving, 2 bad option or unreadable database,
# 3 R or the app cannot be installed (not root, no apt-get, apt-get failed), 1 other failures.
set -euo pipefail

port=8888
install_only=0
db=""
usage() { echo "usage: $0 [--port N] [--install-only] DB" >&2; exit 2; }
die() { echo "plannerarena.sh: error: $1" >&2; exit "${2:-1}"; }
while [ $# -gt 0 ]; do
  case "$1" in
    --port) [ $# -ge 2 ] || usage; port=$2; shift 2 ;;
    --port=*) port=${1#--port=}; shift ;;
    --install-only) install_only=1; shift ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "plannerarena.sh: unknown option $1" >&2; usage ;;
    *) [ -z "$db" ] || usage; db=$1; shift ;;
  esac
done
[[ "$port" =~ ^[0-9]+$ ]] && [ "$port" -ge 1 ] && [ "$port" -le 65535 ] || die "--port $port: not a port number (1 to 65535)" 2
if [ "$install_only" -eq 0 ]; then
  [ -n "$db" ] || usage
  [ -f "$db" ] && [ -r "$db" ] || die "$db: cannot read the database" 2
  [ "$(head -c 15 "$db")" = "SQLite format 3" ] || die "$db: not an SQLite database (make one with ompl_benchmark_statistics LOGS -d $db)" 2
  db=$(realpath "$db")
fi

cache=${OMPL_AATSIPP_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/ompl_aatsipp}/plannerarena
r_packages=(r-base-core r-cran-shiny r-cran-shinyjs r-cran-dplyr r-cran-dbplyr r-cran-tidyr r-cran-ggplot2
  r-cran-hmisc r-cran-rsqlite r-cran-markdown)
r_libraries=(shiny shinyjs dplyr dbplyr tidyr ggplot2 Hmisc RSQLite markdown rlang DBI)

apt_install() {
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null && sudo -n true 2>/dev/null || die "cannot install $*: not root and no password-less sudo" 3
    sudo="sudo -n"
  fi
  command -v apt-get >/dev/null || die "cannot install $*: no apt-get on this machine" 3
  echo "Installing: $*"
  { $sudo apt-get update -q && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "$@"; } \
    || die "apt-get install $* failed" 3
}

missing=()
for p in "${r_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] || apt_install "${missing[@]}"

# The app: the installed package's, else the .deb's files unpacked into the cache.
app=/usr/share/ompl/plannerarena
if [ ! -f "$app/server.R" ]; then
  app=$cache/ompl-plannerarena/usr/share/ompl/plannerarena
  if [ ! -f "$app/server.R" ]; then
    command -v apt-get >/dev/null || die "cannot fetch ompl-plannerarena: no apt-get on this machine" 3
    mkdir -p "$cache/deb"
    (cd "$cache/deb" && rm -f ompl-plannerarena_*.deb && apt-get download -q ompl-plannerarena) \
      || die "apt-get download ompl-plannerarena failed" 3
    rm -rf "$cache/ompl-plannerarena.tmp"
    dpkg-deb -x "$cache"/deb/ompl-plannerarena_*.deb "$cache/ompl-plannerarena.tmp"
    rm -rf "$cache/ompl-plannerarena"
    mv "$cache/ompl-plannerarena.tmp" "$cache/ompl-plannerarena"
    [ -f "$app/server.R" ] || die "the ompl-plannerarena package has no $app/server.R"
  fi
fi

# The stand-in for the R package pool, unless R has the real one: dbPool() opens a plain DBI connection.
r_libs=$cache/R-library
if [ ! -f "$r_libs/pool/DESCRIPTION" ] && ! Rscript -e 'quit(status = !requireNamespace("pool", quietly = TRUE))' 2>/dev/null; then
  src=$cache/pool-src
  rm -rf "$src" && mkdir -p "$src/R" "$r_libs"
  printf 'Package: pool\nVersion: 0.0.0.9000\nTitle: Stand-in for pool: dbPool() is DBI::dbConnect()\nDescription: Planner Arena calls pool::dbPool() once; this opens a plain DBI connection.\nLicense: BSD_3_clause\nImports: DBI\n' > "$src/DESCRIPTION"
  echo 'export(dbPool)' > "$src/NAMESPACE"
  echo 'dbPool <- function(drv, ...) DBI::dbConnect(drv, ...)' > "$src/R/pool.R"
  R CMD INSTALL --no-test-load --library="$r_libs" "$src" >"$cache/pool-install.log" 2>&1 \
    || die "cannot build the pool stand-in (log: $cache/pool-install.log)"
fi
[ ! -d "$r_libs" ] || export R_LIBS="$r_libs${R_LIBS:+:$R_LIBS}"

libs_csv=$(printf '"%s",' "${r_libraries[@]}" pool)
Rscript -e "m <- Filter(function(p) !requireNamespace(p, quietly = TRUE), c(${libs_csv%,})); if (length(m)) { cat('missing R packages:', m, '\n'); quit(status = 1) }" \
  || die "R cannot load what Planner Arena needs"
if [ "$install_only" -eq 1 ]; then
  echo "Planner Arena is ready: app $app, R library $r_libs"
  exit 0
fi

# A folder of its own for this database: the app's files linked, www/benchmark.db its default database.
run_dir=$(mktemp -d "${TMPDIR:-/tmp}/plannerarena.XXXXXX")
trap 'rm -rf "$run_dir"' EXIT
mkdir "$run_dir/www"
for f in "$app"/*.R; do ln -s "$f" "$run_dir/"; done
for f in "$app"/www/*; do ln -s "$f" "$run_dir/www/"; done
ln -s "$db" "$run_dir/www/benchmark.db"

echo "Planner Arena on http://127.0.0.1:$port/ serving $db (Ctrl-C stops it)"
# Not exec: the EXIT trap removes the run folder when R ends.
Rscript -e "shiny::runApp('$run_dir', host = '127.0.0.1', port = $port, launch.browser = FALSE)" &
child=$!
stopped=0
trap 'stopped=1; kill -TERM "$child" 2>/dev/null || true' INT TERM HUP
rc=0
wait "$child" || rc=$?
while kill -0 "$child" 2>/dev/null; do wait "$child" || rc=$?; done
[ "$stopped" -eq 1 ] && exit 0
[ "$rc" -eq 0 ] || die "Planner Arena (R) ended with exit code $rc"
