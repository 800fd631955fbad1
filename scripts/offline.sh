#!/bin/sh
# Trunk post-build hook: writes the build's file list and its version into
# sw.js (static/sw.js says what the service worker does with them). The
# version is a hash of every file's content, so each build with a change is a
# new version and replaces the cache of the last one. Runs after the other
# hooks (it lists the files they write). Uses coreutils only.
set -eu
dir="${TRUNK_STAGING_DIR:?run by trunk}"
sw="$dir/sw.js"
if [ ! -f "$sw" ]; then
  echo "offline.sh: no sw.js in $dir" >&2
  exit 1
fi
cd "$dir"
# Every file but the worker itself, as URLs relative to it ("./" for the page).
files=$(find . -type f ! -name sw.js | LC_ALL=C sort)
version=$(for f in $files; do sha256sum "$f"; done | sha256sum | cut -c1-16)
list=$(for f in $files; do
  case "$f" in
    ./index.html) printf "'./', " ;;
    *) printf "'%s', " "${f#./}" ;;
  esac
done)
tmp=$(mktemp)
sed -e "s|^const VERSION = .*|const VERSION = 'rl-lab-$version';|" \
    -e "s|^const FILES = \[\];|const FILES = [$list];|" "$sw" > "$tmp"
cat "$tmp" > "$sw"
rm -f "$tmp"
