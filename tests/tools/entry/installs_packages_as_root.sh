#!/usr/bin/env bash
# tests/tools/entry/installs_packages_as_root.sh SOURCE_DIR: tools/shadebook, run as root, installs
# exactly the packages of its list (SHADEBOOK_PACKAGE_LIST, tools/debian-packages.txt by default)
# that are missing, with `apt-get update` and then one `apt-get install -y -qq
# --no-install-recommends` line, before it configures anything; and a failing apt-get stops it
# with apt-get's exit status, before anything is configured.
#
# The real script runs; apt-get and cmake are recording stubs on PATH in a mktemp -d folder, so
# nothing is installed and nothing is built; dpkg-query is the real one (cmake, installed, must
# not be asked for). Run by root (as CI runs it), the script's own `id -u` answers 0; run by an
# ordinary user, a stub `id` answers 0 for `-u` (the script asks nothing else of it), so the root
# path is what runs either way.
set -u
src=${1:?usage: installs_packages_as_root.sh SOURCE_DIR}
fail() {
  echo "FAIL: $*"
  exit 1
}
scratch=$(mktemp -d) || fail "mktemp -d"
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/bin"
command -v dpkg-query >/dev/null || fail "dpkg-query is needed (a Debian system)"
dpkg-query -W -f='${Status}' cmake 2>/dev/null | grep -qx 'install ok installed' || fail "cmake must be installed for this test"
printf '# a package no Debian release has\nshadebook-test-no-such-package\n\ncmake\nshadebook-test-no-such-package-2\n' >"$scratch/packages.txt"
# apt-get: records its arguments; `install` exits $APT_INSTALL_STATUS.
cat >"$scratch/bin/apt-get" <<'STUB'
#!/bin/sh
echo "apt-get $* [DEBIAN_FRONTEND=${DEBIAN_FRONTEND:-}]" >>"$RECORD"
[ "$1" = install ] && exit "${APT_INSTALL_STATUS:-0}"
exit 0
STUB
# cmake: records that the script went on to configure, and stops it there.
cat >"$scratch/bin/cmake" <<'STUB'
#!/bin/sh
echo "cmake $*" >>"$RECORD"
exit 42
STUB
if [[ $(id -u) -ne 0 ]]; then
  printf '#!/bin/sh\n[ "$1" = -u ] && { echo 0; exit 0; }\nexec /usr/bin/id "$@"\n' >"$scratch/bin/id"
fi
chmod +x "$scratch/bin/"*

run() {  # run APT_INSTALL_STATUS: the script's install step, then whatever it does next
  : >"$scratch/record"
  env PATH="$scratch/bin:$PATH" RECORD="$scratch/record" APT_INSTALL_STATUS="$1" HOME="$scratch" \
    SHADEBOOK_PACKAGE_LIST="$scratch/packages.txt" SHADEBOOK_BUILD_DIR="$scratch/build" \
    bash "$src/tools/shadebook" include --help >"$scratch/out" 2>&1
}

run 0
status=$?
cat "$scratch/out" "$scratch/record"
expected="apt-get update -qq [DEBIAN_FRONTEND=noninteractive]
apt-get install -y -qq --no-install-recommends shadebook-test-no-such-package shadebook-test-no-such-package-2 [DEBIAN_FRONTEND=noninteractive]
cmake -S $src -B $scratch/build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo"
[[ $(cat "$scratch/record") == "$expected" ]] || fail "not the expected apt-get lines, then the configure; expected:
$expected"
grep -qx 'shadebook: installing shadebook-test-no-such-package shadebook-test-no-such-package-2' "$scratch/out" ||
  fail "no 'installing' line naming the missing packages"
[[ $status -eq 42 ]] || fail "exit status $status, not the stub cmake's 42 (the script went past the configure?)"

run 100
status=$?
cat "$scratch/out" "$scratch/record"
[[ $status -eq 100 ]] || fail "a failing apt-get install: exit status $status, not apt-get's 100"
grep -q '^cmake' "$scratch/record" && fail "it configured after apt-get install failed"

# The default list is tools/debian-packages.txt: every package it names that is missing is asked for.
: >"$scratch/record"
env PATH="$scratch/bin:$PATH" RECORD="$scratch/record" HOME="$scratch" SHADEBOOK_BUILD_DIR="$scratch/build" \
  bash "$src/tools/shadebook" include --help >"$scratch/out" 2>&1
missing=()
while read -r p; do
  [[ -z $p || $p == \#* ]] && continue
  [[ $(dpkg-query -W -f='${Status}' "$p" 2>&1) == "install ok installed" ]] || missing+=("$p")
done <"$src/tools/debian-packages.txt"
if [[ ${#missing[@]} -eq 0 ]]; then
  grep -q '^apt-get' "$scratch/record" && fail "every listed package is installed, yet apt-get ran"
else
  grep -qxF "apt-get install -y -qq --no-install-recommends ${missing[*]} [DEBIAN_FRONTEND=noninteractive]" "$scratch/record" ||
    fail "the default list's missing packages (${missing[*]}) were not asked for"
fi
echo "ok: as root it runs apt-get update, then installs exactly the missing listed packages, then configures; a failing apt-get stops it"
