# Installs the build tree to WORK_DIR/prefix and builds + runs the consumer against it, once
# through the CMake package and once through the pkg-config file (CXX: the compiler).
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
# Only public headers are installed, and none of them reaches for a detail/ one (not installed).
file(GLOB_RECURSE installed "${WORK_DIR}/prefix/include/spectrad/*")
foreach(h IN LISTS installed)
  if(h MATCHES "/detail/")
    message(FATAL_ERROR "an internal header was installed: ${h}")
  endif()
  file(STRINGS "${h}" bad REGEX "#include \"spectrad/.*detail/")
  if(bad)
    message(FATAL_ERROR "${h} includes an internal header: ${bad}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G Ninja
                        "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "consumer configure failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "consumer build failed: ${rc}")
endif()
execute_process(COMMAND "${WORK_DIR}/build/consumer" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "consumer run failed: ${rc}")
endif()

# The same program through pkg-config alone: its flags from the installed spectrad.pc.
file(GLOB_RECURSE pc "${WORK_DIR}/prefix/*/spectrad.pc")
if(NOT pc)
  message(FATAL_ERROR "no spectrad.pc installed")
endif()
list(GET pc 0 pc)
get_filename_component(pcdir "${pc}" DIRECTORY)
set(ENV{PKG_CONFIG_PATH} "${pcdir}")
execute_process(COMMAND pkg-config --cflags --libs spectrad OUTPUT_VARIABLE flags RESULT_VARIABLE rc
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(rc)
  message(FATAL_ERROR "pkg-config --cflags --libs spectrad failed: ${rc}")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
execute_process(COMMAND ${CXX} "${SOURCE_DIR}/main.cpp" ${flags} -o "${WORK_DIR}/consumer-pc" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the pkg-config consumer did not build: ${CXX} main.cpp ${flags}")
endif()
execute_process(COMMAND "${WORK_DIR}/consumer-pc" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the pkg-config consumer run failed: ${rc}")
endif()

# The installed Python package imports from the prefix alone (not the build tree) and works.
if(PYTHON)
  set(ENV{PYTHONPATH} "${WORK_DIR}/prefix/${PYTHON_DIR}")
  execute_process(COMMAND ${PYTHON} -c
                          "import spectrad, sys; assert spectrad.__file__.startswith(sys.argv[1]), spectrad.__file__; \
w = spectrad.white_point('D65'); assert abs(w[1] - 100) < 1e-12; print('python', spectrad.__file__)"
                          "${WORK_DIR}/prefix" WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "the installed Python package did not import from ${WORK_DIR}/prefix/${PYTHON_DIR}")
  endif()
endif()
