#!/bin/sh
# Regenerates tests/app/library_certificates.sha256 from the current build (BUILD,
# default build): run it only after a deliberate change to the bundled library's
# certificates or verdicts, and say why in the commit.
set -eu
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$BUILD/pushcert" batch cases/library -o "$out/lib" >/dev/null 2>"$out/err" || { cat "$out/err" >&2; exit 1; }
{
  sed -n '/^#/p' tests/app/library_certificates.sha256
  (cd "$out/lib" && sha256sum */*.cert.json */summary.json | LC_ALL=C sort -k2)
} > "$out/digests"
mv "$out/digests" tests/app/library_certificates.sha256
echo "tests/app/library_certificates.sha256: $(grep -vc '^#' tests/app/library_certificates.sha256) files"
