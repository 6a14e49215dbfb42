# shadebook::cache: the results cache (content-addressed entries: check's cells, validate's units).
# xxhash (Debian's libxxhash-dev) is used header-only (XXH_INLINE_ALL) in cache.cpp: its XXH3-128
# digests the keys and every entry, and nothing is left for a user of the package to link.
find_path(SHADEBOOK_XXHASH_INCLUDE xxhash.h REQUIRED)
add_library(shadebook_cache STATIC src/cache.cpp)
add_library(shadebook::cache ALIAS shadebook_cache)
shadebook_warnings(shadebook_cache)
target_include_directories(shadebook_cache PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(shadebook_cache SYSTEM PRIVATE ${SHADEBOOK_XXHASH_INCLUDE})
target_link_libraries(shadebook_cache PUBLIC shadebook::io)
set_target_properties(shadebook_cache PROPERTIES EXPORT_NAME cache POSITION_INDEPENDENT_CODE ON)
if(SHADEBOOK_INSTALL)
  install(TARGETS shadebook_cache EXPORT shadebookTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
