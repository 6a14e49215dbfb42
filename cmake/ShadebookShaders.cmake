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
