# The installed package, used by a consumer project (tests/install/consumer):
#   cmake -DBUILD_DIR=<shadebook build> -DWORK=<scratch folder> -P consumer_test.cmake
# installs shadebook into WORK/prefix, builds the consumer against it (find_package(shadebook),
# shadebook::glsl, shadebook::preprocess, shadebook_add_shaders with EMBED and TESTS), runs it and
# its per-shader tests, checks that touching an included file rebuilds exactly its dependents,
# then breaks that included file and checks that the build fails naming the file and line.
cmake_minimum_required(VERSION 3.25)
foreach(v BUILD_DIR WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "consumer_test: -D${v}=... is required")
  endif()
endforeach()
get_filename_component(here "${CMAKE_CURRENT_LIST_FILE}" DIRECTORY)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(rc "${rc}" PARENT_SCOPE)
  set(out "${out}${err}" PARENT_SCOPE)
  if(NOT what STREQUAL "may-fail" AND NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer_test: ${what} failed (${rc}):\n${out}${err}")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
run("install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK}/prefix")
# The bash completion is installed where bash-completion loads it on demand, and is what the
# installed program generates.
set(completion "${WORK}/prefix/share/bash-completion/completions/shadebook")
if(NOT EXISTS "${completion}")
  message(FATAL_ERROR "consumer_test: no bash completion at ${completion}")
endif()
run("shadebook completion bash" "${WORK}/prefix/bin/shadebook" completion bash)
file(READ "${completion}" installed)
if(NOT installed STREQUAL out)
  message(FATAL_ERROR "consumer_test: the installed bash completion is not what 'shadebook completion bash' prints")
endif()
file(COPY "${here}/consumer/" DESTINATION "${WORK}/src")

run("configure the consumer" "${CMAKE_COMMAND}" -S "${WORK}/src" -B "${WORK}/build" -G Ninja
    "-DCMAKE_PREFIX_PATH=${WORK}/prefix" -DCMAKE_BUILD_TYPE=Release)
run("build the consumer" "${CMAKE_COMMAND}" --build "${WORK}/build")
run("run the consumer" "${WORK}/build/consumer")
if(NOT out MATCHES "lit [0-9]+ bytes, sky [0-9]+ bytes, has_main 1" OR NOT out MATCHES "sky library [0-9]+ bytes, has TWO_PI 1")
  message(FATAL_ERROR "consumer_test: unexpected consumer output: ${out}")
endif()
# Its flatten (which the consumer itself checks: it succeeded, holds constants.glsl's text) used
# the installed library, not the source tree the package was built from.
file(REAL_PATH "${WORK}/prefix" prefix)
string(REGEX MATCH "library ([^;]*); read ([^\n]*)" m "${out}")
if(NOT m)
  message(FATAL_ERROR "consumer_test: the consumer does not say which library folder it flattened from: ${out}")
endif()
foreach(p IN ITEMS "${CMAKE_MATCH_1}" "${CMAKE_MATCH_2}")
  file(REAL_PATH "${p}" real)
  string(FIND "${real}" "${prefix}/share/shadebook/glsl/" at)
  if(NOT real STREQUAL "${prefix}/share/shadebook/glsl" AND NOT at EQUAL 0)
    message(FATAL_ERROR "consumer_test: the consumer flattened from ${real}, outside the install prefix ${prefix}: ${out}")
  endif()
endforeach()

# shadebook_export: the renamed copy is there, for GL 3.30, with only what sb_blinnPhong reaches.
file(READ "${WORK}/build/export/eng_lighting.glsl" lighting)
if(NOT lighting MATCHES "^#version 330 core\n" OR NOT lighting MATCHES "float eng_blinnPhong\\(vec3 N"
   OR NOT lighting MATCHES "#ifndef ENG_LIGHTING_GLSL" OR lighting MATCHES "eng_phong\\(" OR lighting MATCHES "[^_]sb_safePow\\(")
  message(FATAL_ERROR "consumer_test: export/eng_lighting.glsl is not the renamed export:\n${lighting}")
endif()
# Its banner's proof comes from the record installed beside the library (share/shadebook).
if(lighting MATCHES "no proof record" OR NOT lighting MATCHES "export_proof\\.json")
  message(FATAL_ERROR "consumer_test: the export's banner does not read the installed proof record:\n${lighting}")
endif()
# The same roots as HLSL for shader model 6.0 (LANG, SHADER_MODEL).
file(READ "${WORK}/build/export/eng_lighting.hlsl" lighting_hlsl)
if(NOT lighting_hlsl MATCHES "float eng_blinnPhong\\(float3 N" OR NOT lighting_hlsl MATCHES "HLSL for shader model 6\\.0"
   OR NOT lighting_hlsl MATCHES "#ifndef ENG_LIGHTING_HLSL" OR lighting_hlsl MATCHES "vec3 N")
  message(FATAL_ERROR "consumer_test: export/eng_lighting.hlsl is not the HLSL export:\n${lighting_hlsl}")
endif()
# And as WGSL (LANG wgsl): fn, the overload's own name, the engine's prefix.
file(READ "${WORK}/build/export/eng_lighting.wgsl" lighting_wgsl)
if(NOT lighting_wgsl MATCHES "fn eng_blinnPhong\\(N: vec3f" OR NOT lighting_wgsl MATCHES "fn eng_safeNormalize3\\("
   OR lighting_wgsl MATCHES "fn sb_" OR lighting_wgsl MATCHES "vec3 N")
  message(FATAL_ERROR "consumer_test: export/eng_lighting.wgsl is not the WGSL export:\n${lighting_wgsl}")
endif()
# Touching a library file the export uses replans it (its depfile).
file(TOUCH "${WORK}/prefix/share/shadebook/glsl/shadebook/lighting/blinn_phong.glsl")
run("ninja -n" ninja -C "${WORK}/build" -n)
if(NOT out MATCHES "eng_lighting\\.glsl" OR NOT out MATCHES "eng_lighting\\.hlsl" OR NOT out MATCHES "eng_lighting\\.wgsl")
  message(FATAL_ERROR "consumer_test: touching blinn_phong.glsl should regenerate export/eng_lighting.glsl and .hlsl:\n${out}")
endif()
run("rebuild after the library changed" "${CMAKE_COMMAND}" --build "${WORK}/build")
run("ninja -n" ninja -C "${WORK}/build" -n)
if(out MATCHES "shadebook export")
  message(FATAL_ERROR "consumer_test: an up-to-date export is planned again (a depfile naming a file that is not there?):\n${out}")
endif()
run("the consumer's per-shader tests" "${CMAKE_CTEST_COMMAND}" --test-dir "${WORK}/build" --output-on-failure)
if(NOT out MATCHES "shadebook_validate.consumer_shaders.shaders/lit.frag.gl330")
  message(FATAL_ERROR "consumer_test: no per-shader test ran:\n${out}")
endif()

# Touch a file only lit.frag includes: ninja must plan lit.frag's steps and none of sky.frag's.
file(TOUCH "${WORK}/src/shaders/inc/tint.glsl")
run("ninja -n" ninja -C "${WORK}/build" -n)
if(NOT out MATCHES "lit\\.frag" OR out MATCHES "sky\\.frag")
  message(FATAL_ERROR "consumer_test: touching inc/tint.glsl should rebuild lit.frag only:\n${out}")
endif()
# And a file both include: both.
file(TOUCH "${WORK}/src/shaders/inc/common.glsl")
run("ninja -n" ninja -C "${WORK}/build" -n)
if(NOT out MATCHES "lit\\.frag" OR NOT out MATCHES "sky\\.frag")
  message(FATAL_ERROR "consumer_test: touching inc/common.glsl should rebuild both shaders:\n${out}")
endif()
run("rebuild" "${CMAKE_COMMAND}" --build "${WORK}/build")

# Break the included file on line 5: the build fails and names that file and line, with the chain.
file(WRITE "${WORK}/src/shaders/inc/tint.glsl"
  "#ifndef SB_CONSUMER_TINT\n#define SB_CONSUMER_TINT\n#include \"common.glsl\"\nvec3 sb_consumerTint(vec3 c, float t) {\n    return c * sb_consumerWav(t);\n}\n#endif\n")
run(may-fail "${CMAKE_COMMAND}" --build "${WORK}/build")
if(rc EQUAL 0)
  message(FATAL_ERROR "consumer_test: the build passed with a broken include:\n${out}")
endif()
if(NOT out MATCHES "shaders/inc/tint\\.glsl:5:16: error: 'sb_consumerWav' : no matching overloaded function found"
   OR NOT out MATCHES "note: included from shaders/lit\\.frag:2")
  message(FATAL_ERROR "consumer_test: the failure does not name shaders/inc/tint.glsl:5 and its chain:\n${out}")
endif()
message(STATUS "consumer_test: passed")
