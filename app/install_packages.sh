#!/bin/sh
# Installs the Debian packages named on the command line that are not installed yet
# (apt-get, through sudo when not root); prints what it installs. Used by the set-up
# (app/quickstart.sh) and by the fuzzing stage (tests/fuzz/run.sh).
set -eu
missing=""
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $missing
fi
