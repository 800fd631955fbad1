#!/bin/sh
# Trunk post-build hook: adds a Content-Security-Policy <meta> to the built
# index.html. Scripts come only from the site itself, WebAssembly may be
# compiled ('wasm-unsafe-eval'), and trunk's one inline loader script is
# allowed by its SHA-256 hash, not by 'unsafe-inline'. Styles allow inline
# style attributes ('unsafe-inline' in style-src only): the views set CSS
# variables such as --rows and --cols through the style attribute; no inline
# script can run. frame-ancestors cannot be set from a <meta> (a server
# header would have to): the app is meant to be framed by slide decks.
# Uses coreutils and awk only, so `make serve` needs nothing more.
set -eu
html="${TRUNK_STAGING_DIR:?run by trunk}/index.html"
script=$(mktemp)
trap 'rm -f "$script"' EXIT
# The loader's text: everything between <script type="module"> and
# </script>, each on its own line as trunk writes them.
awk '/<script type="module">$/ { inside = 1; printf "\n"; next }
     inside && /^<\/script>/ { exit }
     inside { print }' "$html" > "$script"
if [ ! -s "$script" ]; then
  echo "csp.sh: no inline loader script found in $html" >&2
  exit 1
fi
hash=$(sha256sum "$script" | cut -d' ' -f1 | tr a-f A-F | basenc --base16 -d | base64 -w0)
policy="default-src 'none'; script-src 'self' 'wasm-unsafe-eval' 'sha256-$hash'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; connect-src 'self'; font-src 'self'; manifest-src 'self'; base-uri 'none'; form-action 'none'; object-src 'none'"
meta="<meta http-equiv=\"Content-Security-Policy\" content=\"$policy\" />"
tmp=$(mktemp)
awk -v meta="$meta" '{ print } /<meta charset="utf-8" \/>/ && !done { print "  " meta; done = 1 }' "$html" > "$tmp"
cat "$tmp" > "$html"
rm -f "$tmp"
