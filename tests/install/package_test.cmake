# The installed package on its own: installs shadebook into WORK/prefix, then runs the installed
# program's check, export, docs and render from WORK (not the source tree) and fails on any
# warning, any "not found" and any file of the source tree named in their output: everything they
# read must have been installed and be found from the prefix.
#   cmake -DBUILD_DIR=<shadebook build> -DSOURCE_DIR=<the source tree> -DWORK=<scratch> -P package_test.cmake
cmake_minimum_required(VERSION 3.25)
foreach(v BUILD_DIR SOURCE_DIR WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "package_test: -D${v}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK}/prefix"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "package_test: install failed (${rc}):\n${out}${err}")
endif()
set(exe "${WORK}/prefix/bin/shadebook")

# run(NAME ARGS...): the installed program in WORK, with nothing pointing it at a library; its
# output must hold no warning and no missing file, and name no path of the source tree.
function(run name)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=SHADEBOOK_GLSL_DIR "${exe}" ${ARGN}
                  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "package_test: shadebook ${name} from the install failed (${rc}):\n${out}${err}")
  endif()
  string(TOLOWER "${err}" lower)
  foreach(bad IN ITEMS "warning" "not found" "no such file" "cannot read" "cannot open")
    string(FIND "${lower}" "${bad}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "package_test: shadebook ${name} from the install says '${bad}':\n${err}")
    endif()
  endforeach()
  # (WORK itself may be inside the source tree: the build folder's scratch.)
  foreach(part IN ITEMS glsl harness tools)
    string(FIND "${out}${err}" "${SOURCE_DIR}/${part}/" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "package_test: shadebook ${name} from the install names the source tree's ${part}/:\n${out}${err}")
    endif()
  endforeach()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run(check check --backend osmesa --driver llvmpipe --samples 64 --filter sb_blinnPhong --targets gl330 --stages frag -q)
if(NOT out MATCHES "sb_blinnPhong")
  message(FATAL_ERROR "package_test: the installed check did not run sb_blinnPhong:\n${out}")
endif()

run(export export sb_blinnPhong --target gl330 -o "${WORK}/blinn_phong.glsl")
file(READ "${WORK}/blinn_phong.glsl" exported)
if(NOT exported MATCHES "float sb_blinnPhong\\(" OR exported MATCHES "no proof record")
  message(FATAL_ERROR "package_test: the installed export is not sb_blinnPhong with its proof:\n${exported}")
endif()

run(docs docs -o "${WORK}/site")
file(READ "${WORK}/site/lighting/blinn_phong.html" page)
# The CPU mirror beside the GLSL: read from the installed harness/reference/.
if(NOT page MATCHES "blinnPhong\\(" OR NOT page MATCHES "template")
  message(FATAL_ERROR "package_test: the installed docs' page lacks the CPU mirror")
endif()

run(render render -o "${WORK}/render")
file(GLOB pictures "${WORK}/render/*.png")
list(LENGTH pictures n)
if(n LESS 5)
  message(FATAL_ERROR "package_test: the installed render wrote ${n} pictures")
endif()
message(STATUS "package_test: check, export, docs and render ran from ${WORK}/prefix without a warning")
