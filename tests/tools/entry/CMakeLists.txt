# tools/shadebook, the entry script: as a user who is not root, a missing Debian package stops it
# with the exact apt-get line and exit status 1, before anything is configured or built. The
# script runs as a real non-root user whoever runs the suite (the runner itself, or nobody when
# the runner is root), and needs neither root nor a checkout others can read.
add_test(NAME entry.missing_package_as_user
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/missing_package_as_user.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(entry.missing_package_as_user PROPERTIES LABELS entry)
# As root it installs what its package list names and is missing (apt-get update, then one
# apt-get install line), before it configures; a failing apt-get stops it. apt-get and cmake are
# recording stubs: nothing is installed or built.
add_test(NAME entry.installs_packages_as_root
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installs_packages_as_root.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(entry.installs_packages_as_root PROPERTIES LABELS entry)
