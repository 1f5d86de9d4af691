add_executable(spectrad_cli
  spectrad/main.cpp
  spectrad/cli_common.cpp
  spectrad/cmd_color.cpp
  spectrad/cmd_diverge.cpp
  spectrad/cmd_radiometry.cpp
  spectrad/cmd_optics.cpp
  spectrad/job_command.cpp
  spectrad/brdf_options.cpp
  spectrad/cmd_brdf.cpp
  spectrad/cmd_shade.cpp
  spectrad/cmd_render.cpp
  spectrad/cmd_compare.cpp
  spectrad/cmd_convert.cpp
  spectrad/cmd_bench.cpp
  spectrad/cmd_bench_mip.cpp
  spectrad/cmd_bench_render.cpp
  spectrad/cmd_bench_scipy.cpp
  spectrad/cmd_spectrum.cpp
  spectrad/cmd_stress.cpp
  spectrad/cmd_list.cpp
  spectrad/svg_png.cpp
  spectrad/plot.cpp)
set_target_properties(spectrad_cli PROPERTIES OUTPUT_NAME spectrad)
target_link_libraries(spectrad_cli PRIVATE spectrad::spectrad CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::RSVG PkgConfig::OIIO
                      spectrad::warnings)
install(TARGETS spectrad_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Embree 3 (Debian libembree-dev) for the bench's ray-casting side-by-side (`spectrad bench --only
# embree`); optional: without it the section reports itself skipped.
target_sources(spectrad_cli PRIVATE spectrad/cmd_bench_embree.cpp)
if(SPECTRAD_HAVE_EMBREE)
  target_link_libraries(spectrad_cli PRIVATE embree)
  target_compile_definitions(spectrad_cli PRIVATE SPECTRAD_HAVE_EMBREE)
endif()

# The project's OCIO config, written by the tool itself from the library's definitions.
set(_ocio_cfg ${CMAKE_CURRENT_BINARY_DIR}/ocio/config.ocio)
add_custom_command(OUTPUT ${_ocio_cfg}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/ocio
  COMMAND spectrad_cli color ocio-config -o ${_ocio_cfg} --force
  DEPENDS spectrad_cli COMMENT "Writing the built-in OCIO config" VERBATIM)
add_custom_target(spectrad_ocio_config ALL DEPENDS ${_ocio_cfg})
install(FILES ${_ocio_cfg} DESTINATION ${CMAKE_INSTALL_DATADIR}/spectrad/ocio)

# The C interface to the bench's albedo cases for bench/scipy_side_by_side.py (`spectrad bench
# --only scipy`), and the Python that has scipy: Debian's (the pyenv python3 first on PATH
# lacks Debian's python3-* packages). Without one the bench reports the section as skipped.
add_library(spectrad_scipy_integrand MODULE ${PROJECT_SOURCE_DIR}/bench/scipy_integrand.cpp)
target_link_libraries(spectrad_scipy_integrand PRIVATE spectrad::spectrad spectrad::warnings)
set(SPECTRAD_SCIPY_PYTHON "" CACHE FILEPATH "A Python 3 with scipy for the bench's side-by-side (empty: search)")
if(NOT SPECTRAD_SCIPY_PYTHON)
  foreach(_py /usr/bin/python3 ${Python3_EXECUTABLE})
    if(EXISTS ${_py})
      execute_process(COMMAND ${_py} -c "import scipy.integrate" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(SPECTRAD_SCIPY_PYTHON ${_py} CACHE FILEPATH "A Python 3 with scipy for the bench's side-by-side" FORCE)
        break()
      endif()
    endif()
  endforeach()
endif()
target_compile_definitions(spectrad_cli PRIVATE
  SPECTRAD_SCIPY_PYTHON="${SPECTRAD_SCIPY_PYTHON}"
  SPECTRAD_SCIPY_SCRIPT="${PROJECT_SOURCE_DIR}/bench/scipy_side_by_side.py"
  SPECTRAD_SCIPY_LIB="$<TARGET_FILE:spectrad_scipy_integrand>")
add_dependencies(spectrad_cli spectrad_scipy_integrand)
