# `cmake --install BUILD --prefix P`: bin/bvhlab-render, the libraries bvhlab, bvhlab_io,
# bvhlab_traversals (and bvhlab_embree where Embree is built) with their headers under
# include/bvhlab/ and include/embree/ (the source's folders), and a CMake package, so that another
# project does find_package(bvhlab) and links bvhlab::bvhlab (and bvhlab::io, bvhlab::traversals).
include(CMakePackageConfigHelpers)
set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/bvhlab)

install(TARGETS bvhlab-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(installed_libraries bvhlab bvhlab_io bvhlab_traversals)
if(BVHLAB_WITH_EMBREE)
  list(APPEND installed_libraries bvhlab_embree)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/cpp/embree/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/embree
          FILES_MATCHING PATTERN "*.h")
endif()
install(TARGETS ${installed_libraries} EXPORT bvhlabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cpp/bvhlab/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bvhlab
        FILES_MATCHING PATTERN "*.h" PATTERN "testing" EXCLUDE)
install(EXPORT bvhlabTargets NAMESPACE bvhlab:: DESTINATION ${package_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bvhlabConfig.cmake.in
  ${PROJECT_BINARY_DIR}/bvhlabConfig.cmake INSTALL_DESTINATION ${package_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bvhlabConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/bvhlabConfig.cmake ${PROJECT_BINARY_DIR}/bvhlabConfigVersion.cmake
        DESTINATION ${package_dir})

# The package works from another project: install into the build tree, then configure, build
# and run cmake/consumer/ against it, with this build's compiler and flags.
add_test(NAME installed_package_builds_a_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DPREFIX=${PROJECT_BINARY_DIR}/test-install
          -DCONSUMER_SOURCE=${PROJECT_SOURCE_DIR}/cmake/consumer
          -DCONSUMER_BUILD=${PROJECT_BINARY_DIR}/test-consumer
          -DCXX=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
          -P ${PROJECT_SOURCE_DIR}/cmake/test_consumer.cmake)
