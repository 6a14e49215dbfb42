# shadebook_add_shaders: validate shaders at build time and, with EMBED, embed them in C++.
#
#   find_package(shadebook REQUIRED)
#   shadebook_add_shaders(TARGET app_shaders
#     SOURCES shaders/lit.frag shaders/sky.vert
#     TARGETS gl330 es300            # default: what each file claims (--targets auto)
#     EMBED                          # generate <OUTPUT_DIR>/<source>.hpp for each shader
#     NAMESPACE app::shaders         # C++ namespace of the embedded symbols (default: shaders)
#     INCLUDE_DIRS shaders/include   # -I for shadebook's preprocessor (the library's glsl/ is always one)
#     DEFINES QUALITY=2              # -D
#     TESTS)                         # one ctest test per shader and target
#   target_link_libraries(app PRIVATE app_shaders)
#
# shadebook_export: an engine's own copy of library functions, regenerated when the library changes.
#
#   shadebook_export(TARGET engine_lighting
#     ROOTS sb_blinnPhong "sb_safeNormalize(vec3,vec3)" shadebook/lighting/phong.glsl
#     FROM shaders/lit.frag          # instead of ROOTS: what that shader uses
#     PREFIX eng_                    # sb_ -> eng_, SB_ -> ENG_ (PREFIX "" drops it; default: keep sb_)
#     LANG glsl                      # the language (default glsl; hlsl: docs/hlsl.md; wgsl: docs/wgsl.md)
#     SHADER_MODEL 6.0               # LANG hlsl: the shader model (default 5.0)
#     GLSL_TARGET es300              # #version and precision for that GLSL (default: a block without #version)
#     GUARD ENG_LIGHTING_GLSL        # wrap it in an include guard
#     EMIT cpp SYMBOL eng::lighting  # a C++ header holding the text instead
#     INCLUDE_DIRS shaders/include   # -I for FROM
#     OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/lighting.glsl)
#
# TARGET is a custom target that builds OUTPUT (part of ALL); `shadebook export` writes a depfile,
# so editing a library file (or the FROM shader, or what it includes) regenerates it.
#
# TARGET is an INTERFACE library: linking it makes the build validate every shader first (a
# failure fails the build, with diagnostics naming the file and line you wrote) and, with EMBED,
# adds the folder of the generated headers: lit.frag becomes #include "shaders/lit.frag.hpp" with
# `inline constexpr std::string_view app::shaders::lit_frag`. Validation and embedding write
# depfiles, so editing an included file rebuilds exactly the shaders that include it.
include_guard(GLOBAL)

function(_shadebook_program out)
  if(TARGET shadebook::shadebook)
    set(${out} "$<TARGET_FILE:shadebook::shadebook>" PARENT_SCOPE)
  elseif(TARGET shadebook)
    set(${out} "$<TARGET_FILE:shadebook>" PARENT_SCOPE)
  else()
    message(FATAL_ERROR "shadebook_add_shaders: no shadebook program (find_package(shadebook) first)")
  endif()
endfunction()

function(shadebook_add_shaders)
  cmake_parse_arguments(SB "EMBED;TESTS" "TARGET;NAMESPACE;OUTPUT_DIR" "SOURCES;TARGETS;INCLUDE_DIRS;DEFINES" ${ARGN})
  if(NOT SB_TARGET)
    message(FATAL_ERROR "shadebook_add_shaders: TARGET name is required")
  endif()
  if(NOT SB_SOURCES)
    message(FATAL_ERROR "shadebook_add_shaders(${SB_TARGET}): no SOURCES")
  endif()
  if(SB_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "shadebook_add_shaders(${SB_TARGET}): unknown arguments ${SB_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT SB_NAMESPACE)
    set(SB_NAMESPACE shaders)
  endif()
  if(NOT SB_OUTPUT_DIR)
    set(SB_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/${SB_TARGET}")
  endif()
  _shadebook_program(exe)

  set(common)
  foreach(dir IN LISTS SB_INCLUDE_DIRS)
    get_filename_component(dir "${dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND common -I "${dir}")
  endforeach()
  foreach(def IN LISTS SB_DEFINES)
    list(APPEND common -D "${def}")
  endforeach()
  if(SB_TARGETS)
    list(JOIN SB_TARGETS "," target_list)
  else()
    set(target_list auto)
  endif()

  set(outputs)
  foreach(src IN LISTS SB_SOURCES)
    get_filename_component(abs "${src}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    file(RELATIVE_PATH rel "${CMAKE_CURRENT_SOURCE_DIR}" "${abs}")
    if(rel MATCHES "^\\.\\./")
      get_filename_component(rel "${abs}" NAME)
    endif()
    string(MAKE_C_IDENTIFIER "${rel}" id)

    # Validate: diagnostics name the sources relative to this folder, as the user wrote them.
    set(stamp "${SB_OUTPUT_DIR}/.validated/${rel}.stamp")
    add_custom_command(OUTPUT "${stamp}"
      COMMAND "${exe}" validate --targets ${target_list} ${common} -MT "${stamp}" -MF "${stamp}.d" "${rel}"
      COMMAND "${CMAKE_COMMAND}" -E touch "${stamp}"
      WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
      DEPENDS "${abs}"
      DEPFILE "${stamp}.d"
      COMMENT "shadebook validate ${rel}"
      VERBATIM COMMAND_EXPAND_LISTS)
    list(APPEND outputs "${stamp}")

    if(SB_EMBED)
      get_filename_component(stem "${abs}" NAME)
      string(MAKE_C_IDENTIFIER "${stem}" symbol)
      set(header "${SB_OUTPUT_DIR}/${rel}.hpp")
      get_filename_component(header_dir "${header}" DIRECTORY)
      set(embed_target)
      list(LENGTH SB_TARGETS n)
      if(n EQUAL 1)
        set(embed_target --target ${SB_TARGETS})
      endif()
      add_custom_command(OUTPUT "${header}"
        COMMAND "${CMAKE_COMMAND}" -E make_directory "${header_dir}"
        COMMAND "${exe}" include ${embed_target} ${common} --emit cpp --symbol "${SB_NAMESPACE}::${symbol}"
                -MD -MF "${header}.d" -MT "${header}" -o "${header}" "${abs}"
        # run from the build folder with absolute paths, so the depfile names every file absolutely
        WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
        DEPENDS "${abs}" "${stamp}"
        DEPFILE "${header}.d"
        COMMENT "shadebook include --emit cpp ${rel}"
        VERBATIM COMMAND_EXPAND_LISTS)
      list(APPEND outputs "${header}")
    endif()

    if(SB_TESTS)
      set(test_targets ${SB_TARGETS})
      if(NOT test_targets)
        set(test_targets auto)
      endif()
      foreach(t IN LISTS test_targets)
        add_test(NAME "shadebook_validate.${SB_TARGET}.${rel}.${t}"
          COMMAND "${exe}" validate --targets ${t} ${common} "${rel}"
          WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
          COMMAND_EXPAND_LISTS)
      endforeach()
    endif()
  endforeach()

  add_custom_target(${SB_TARGET}_shadebook ALL DEPENDS ${outputs})
  add_library(${SB_TARGET} INTERFACE)
  add_dependencies(${SB_TARGET} ${SB_TARGET}_shadebook)
  if(SB_EMBED)
    target_include_directories(${SB_TARGET} INTERFACE "${SB_OUTPUT_DIR}")
  endif()
endfunction()

function(shadebook_export)
  cmake_parse_arguments(SB "" "TARGET;FROM;PREFIX;LANG;SHADER_MODEL;GLSL_TARGET;GUARD;EMIT;SYMBOL;OUTPUT"
    "ROOTS;INCLUDE_DIRS" ${ARGN})
  if(NOT SB_TARGET)
    message(FATAL_ERROR "shadebook_export: TARGET name is required")
  endif()
  if(NOT SB_OUTPUT)
    message(FATAL_ERROR "shadebook_export(${SB_TARGET}): OUTPUT file is required")
  endif()
  if(NOT SB_ROOTS AND NOT SB_FROM)
    message(FATAL_ERROR "shadebook_export(${SB_TARGET}): give ROOTS or FROM")
  endif()
  if(SB_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "shadebook_export(${SB_TARGET}): unknown arguments ${SB_UNPARSED_ARGUMENTS}")
  endif()
  _shadebook_program(exe)
  get_filename_component(out "${SB_OUTPUT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  set(args)
  if(SB_FROM)
    get_filename_component(from "${SB_FROM}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND args --from "${from}")
  endif()
  foreach(dir IN LISTS SB_INCLUDE_DIRS)
    get_filename_component(dir "${dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND args -I "${dir}")
  endforeach()
  if(DEFINED SB_PREFIX OR "PREFIX" IN_LIST SB_KEYWORDS_MISSING_VALUES)
    list(APPEND args "--prefix=${SB_PREFIX}")
  endif()
  foreach(opt LANG SHADER_MODEL GLSL_TARGET GUARD EMIT SYMBOL)
    if(SB_${opt})
      string(TOLOWER "${opt}" flag)
      if(opt STREQUAL "GLSL_TARGET")
        set(flag target)
      elseif(opt STREQUAL "SHADER_MODEL")
        set(flag shader-model)
      endif()
      list(APPEND args "--${flag}=${SB_${opt}}")
    endif()
  endforeach()
  get_filename_component(out_dir "${out}" DIRECTORY)
  add_custom_command(OUTPUT "${out}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${out_dir}"
    COMMAND "${exe}" export ${args} -o "${out}" -MD -MF "${out}.d" -MT "${out}" -- ${SB_ROOTS}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    DEPFILE "${out}.d"
    COMMENT "shadebook export ${SB_OUTPUT}"
    VERBATIM COMMAND_EXPAND_LISTS)
  add_custom_target(${SB_TARGET} ALL DEPENDS "${out}")
endfunction()
