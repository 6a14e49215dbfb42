#!/usr/bin/env bash
# tests/tools/entry/missing_package_as_user.sh SOURCE_DIR: tools/shadebook, run by a user who is
# not root, stops at a missing Debian package with the exact apt-get line and exit status 1,
# before anything is configured or built.
#
# The test runs the real script as a real non-root user whoever runs the suite:
# - an ordinary user: as themselves, on the checkout where it is (their own, maybe 0700, home);
# - root: as the unprivileged user nobody (setpriv), on a copy of the script in a fresh folder
#   nobody can read, so the checkout itself may stay private to root.
# Nothing is written outside a mktemp -d folder (under $TMPDIR when set), removed at the end.
set -u
src=${1:?usage: missing_package_as_user.sh SOURCE_DIR}
fail() {
  echo "FAIL: $*"
  exit 1
}

script=$src/tools/shadebook
as_user=()
if [[ $(id -u) -eq 0 ]]; then
  command -v setpriv >/dev/null || fail "setpriv (util-linux) is needed to run the script as nobody"
  as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  # A folder nobody can reach: $TMPDIR may be private to root, /tmp and /var/tmp are not.
  base=
  for b in "${TMPDIR:-}" /tmp /var/tmp; do
    [[ -n $b && -d $b ]] && "${as_user[@]}" test -x "$b" && base=$b && break
  done
  [[ -n $base ]] || fail "no temporary folder the user nobody can reach (tried \$TMPDIR, /tmp, /var/tmp)"
  scratch=$(mktemp -d -p "$base") || fail "mktemp -d -p $base"
else
  scratch=$(mktemp -d) || fail "mktemp -d"
fi
trap 'rm -rf "$scratch"' EXIT
printf '# a package no Debian release has\nshadebook-test-no-such-package\ncmake\n' >"$scratch/packages.txt"
if [[ $(id -u) -eq 0 ]]; then
  mkdir -p "$scratch/checkout/tools"
  cp "$script" "$scratch/checkout/tools/shadebook"
  script=$scratch/checkout/tools/shadebook
  chmod -R a+rX "$scratch"
fi

out=$("${as_user[@]}" env HOME="$scratch" SHADEBOOK_PACKAGE_LIST="$scratch/packages.txt" \
  SHADEBOOK_BUILD_DIR="$scratch/build" bash "$script" include --help 2>&1)
status=$?
echo "$out"
[[ $status -eq 1 ]] || fail "exit status $status, not 1"
grep -qx 'shadebook: missing Debian packages; install them with:' <<<"$out" || fail "no 'missing Debian packages' line"
grep -qx 'sudo apt-get install -y --no-install-recommends shadebook-test-no-such-package' <<<"$out" ||
  fail "not the exact apt-get line (only the missing package, cmake is installed)"
[[ ! -e $scratch/build ]] || fail "it configured or built something before stopping"
echo "ok: as $("${as_user[@]}" id -un), exit 1 with the apt-get line, nothing built"
