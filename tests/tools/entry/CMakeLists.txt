# tools/shadebook, the entry script: as a user who is not root, a missing Debian package stops it
# with the exact apt-get line and exit status 1, before anything is configured or built.
set(list ${CMAKE_CURRENT_BINARY_DIR}/packages.txt)
file(WRITE ${list} "# a package no Debian release has\nshadebook-test-no-such-package\ncmake\n")
add_test(NAME entry.missing_package_as_user
  COMMAND sh -c "out=$(setpriv --reuid=65534 --regid=65534 --clear-groups env SHADEBOOK_PACKAGE_LIST='${list}' \
      '${PROJECT_SOURCE_DIR}/tools/shadebook' include --help 2>&1); status=$?; echo \"$out\"; \
    [ $status -eq 1 ] && echo \"$out\" | grep -qx 'sudo apt-get install -y --no-install-recommends shadebook-test-no-such-package'")
set_tests_properties(entry.missing_package_as_user PROPERTIES LABELS entry)
