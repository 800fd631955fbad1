#!/bin/sh
# Trunk's post-build hook. Trunk starts the hooks of a stage together, so the
# steps that depend on one another run here, one after the other: the
# Content-Security-Policy into index.html (csp.sh), each language's page
# catalogue (page-catalogue.sh), and last the service worker's file list,
# which hashes what the others wrote (offline.sh).
set -eu
dir=$(dirname "$0")
sh "$dir/csp.sh"
sh "$dir/page-catalogue.sh"
sh "$dir/offline.sh"
