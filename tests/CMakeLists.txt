find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(spectrad_tests
  main.cpp
  support/reference_data.cpp
  spectrum/wavelength_grid_test.cpp
  spectrum/sampled_test.cpp
  spectrum/bispectral_test.cpp
  color/bispectral_colour_test.cpp
  spectrum/visible_test.cpp
  spectrum/spectrum_test.cpp
  spectrum/integrate_test.cpp
  spectrum/analytic_test.cpp
  spectrum/cgats_test.cpp
  spectrum/csv_test.cpp
  spectrum/catalog_test.cpp
  spectrum/cie_tables_test.cpp
  spectrum/instrument_files_test.cpp
  color/coordinates_test.cpp
  color/sigmoid_test.cpp
  texture/texture_test.cpp
  color/tristimulus_test.cpp
  color/batch_test.cpp
  color/color_kernels_test.cpp
  color/delta_e_test.cpp
  color/difference_test.cpp
  color/adaptation_test.cpp
  color/cct_test.cpp
  color/astm_e2022_test.cpp
  color/cri_test.cpp
  color/color_space_test.cpp
  color/diverge_test.cpp
  io/numeric_csv_test.cpp
  io/exr_test.cpp
  render/phong_shade_test.cpp
  render/raster_test.cpp
  color/upsample_test.cpp
  radiometry/blackbody_test.cpp
  radiometry/solid_angle_test.cpp
  radiometry/sources_test.cpp
  radiometry/flux_test.cpp
  optics/optics_test.cpp
  optics/metals_test.cpp
  optics/fresnel_kernels_test.cpp
  api/jobs_test.cpp
  api/color_jobs_test.cpp
  api/vocabulary_test.cpp
  api/brdf_jobs_test.cpp
  api/flux_jobs_test.cpp
  api/spectrum_jobs_test.cpp
  api/render_request_test.cpp
  api/render_job_test.cpp
  api/compare_job_test.cpp
  api/shade_job_test.cpp
  api/sweep_test.cpp
  brdf/brdf_test.cpp
  integrate/reflected_test.cpp
  integrate/incident_albedo_test.cpp
  integrate/error_estimates_test.cpp
  light/light_test.cpp
  brdf/merl_test.cpp
  brdf/table_test.cpp
  brdf/rgb_model_test.cpp
  geometry/shape_test.cpp
  geometry/embree_test.cpp
  scene/scene_test.cpp
  scene/light_types_test.cpp
  render/renderer_test.cpp
  render/wavelengths_test.cpp
  validate/bench_suite_test.cpp
  validate/stress_test.cpp
  numeric/statistics_test.cpp
  numeric/sampler_test.cpp
  numeric/quadrature_test.cpp
  numeric/simd_test.cpp
  numeric/cubature_test.cpp
  render/adaptive_test.cpp
  render/compare_test.cpp
  render/shard_test.cpp
  render/film_test.cpp
  render/fluorescence_test.cpp
  scene/pbrt_parser_test.cpp
  scene/pbrt_import_test.cpp
  scene/mitsuba_import_test.cpp
  api/shard_jobs_test.cpp)
target_link_libraries(spectrad_tests PRIVATE spectrad::spectrad Catch2::Catch2 PkgConfig::OIIO spectrad::warnings)
target_include_directories(spectrad_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(spectrad_tests PRIVATE
  SPECTRAD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/validation/data"
  SPECTRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPECTRAD_COLORD_DIR="${SPECTRAD_COLORD_DIR}")
catch_discover_tests(spectrad_tests PROPERTIES LABELS unit)

if(SPECTRAD_BUILD_APPS)
  # Every ```sh block of docs/ run mechanically, and every ```check block's numbers checked.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME docs COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_docs.py
           --bin $<TARGET_FILE:spectrad_cli> --docs ${PROJECT_SOURCE_DIR}/docs)
  set_tests_properties(docs PROPERTIES LABELS docs TIMEOUT 1200 COST 5000)
  # The docs' BRDF tables and the schema's material definitions equal the registry's.
  add_test(NAME registry-docs COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/registry_docs.py
           $<TARGET_FILE:spectrad_cli> ${PROJECT_SOURCE_DIR}/docs --check)
  set_tests_properties(registry-docs PROPERTIES LABELS docs)
  # The layer order of docs/architecture.md holds for every include of lib/, and the library
  # names no command-line flag; the self-test plants each kind of violation and must see it.
  add_test(NAME layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py
           --root ${PROJECT_SOURCE_DIR})
  add_test(NAME layers-self-test COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py
           --self-test)
  set_tests_properties(layers layers-self-test PROPERTIES LABELS unit)
  # The bench's scipy side-by-side integrates what it says (closed forms on both sides). Not
  # under the sanitizers: Python would load the instrumented module without their runtime.
  if(SPECTRAD_SCIPY_PYTHON AND NOT SPECTRAD_SANITIZE)
    add_test(NAME bench-scipy COMMAND ${SPECTRAD_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench/scipy_side_by_side_test.py
             ${PROJECT_SOURCE_DIR}/bench/scipy_side_by_side.py $<TARGET_FILE:spectrad_scipy_integrand>)
    set_tests_properties(bench-scipy PROPERTIES LABELS unit)
  elseif(NOT SPECTRAD_SCIPY_PYTHON)
    message(WARNING "no Python 3 with scipy (Debian python3-scipy): the bench-scipy test is not built")
  endif()
  add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:spectrad_cli>
           ${CMAKE_CURRENT_SOURCE_DIR}/cli/data)
  # The longest single test (minutes under the sanitizers): started first, so that the rest of
  # the suite runs beside it instead of after it on a clean checkout with no cost data.
  set_tests_properties(cli PROPERTIES LABELS cli COST 10000)
endif()

# The Python module's pytest suite (tests/python, one ctest test per file so they run in
# parallel) against the build tree's package, and the notebooks of docs/notebooks executed
# with nbclient, their checks asserted in cells.
if(SPECTRAD_HAVE_PYTHON)
  file(GLOB _py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(t IN LISTS _py_tests)
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python-${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    # SPECTRAD_BIN: the command line, for the parity test's side of each request (empty when the
    # apps are not built: that test then skips).
    set(_bin "")
    if(TARGET spectrad_cli)
      set(_bin "$<TARGET_FILE:spectrad_cli>")
    endif()
    set_tests_properties(python-${name} PROPERTIES LABELS python
                         ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR};SPECTRAD_BIN=${_bin}")
    if(name STREQUAL "test_jobs_parity")  # minutes: started first (see the cli test's COST)
      set_tests_properties(python-${name} PROPERTIES COST 10000)
    endif()
  endforeach()
  # The bench's numpy side-by-side computes what it says (its numpy formulas against spectrad's).
  add_test(NAME bench-numpy COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/python_batch_test.py
           ${PROJECT_SOURCE_DIR}/bench/python_batch.py)
  set_tests_properties(bench-numpy PROPERTIES LABELS python ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}")
  add_test(NAME notebooks COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/notebooks/run_notebooks.py
           --notebooks ${PROJECT_SOURCE_DIR}/docs/notebooks --work ${CMAKE_CURRENT_BINARY_DIR}/notebooks-run)
  set_tests_properties(notebooks PROPERTIES LABELS python TIMEOUT 900 COST 5000
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR};MPLBACKEND=Agg")
endif()

# Consumer test: install the tree into a scratch prefix, then build a tiny program
# against it with find_package(spectrad). (Not in sanitizer builds: the installed static
# library would need the sanitizer runtimes in the consumer's link.)
if(NOT SPECTRAD_SANITIZE)
add_test(NAME consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DCXX=${CMAKE_CXX_COMPILER} "-DPYTHON=$<$<BOOL:${SPECTRAD_HAVE_PYTHON}>:${Python3_EXECUTABLE}>"
          "-DPYTHON_DIR=${SPECTRAD_PYTHON_INSTALL_DIR}"
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(consumer PROPERTIES LABELS install)
endif()

# Distributed runs (issue 29): a single-node Slurm cluster (munged, slurmctld, slurmd started and
# stopped by the test) running a job array of shards and a merge, and a Dask LocalCluster of
# worker processes for the Python path. Label `distributed`.
if(SPECTRAD_HAVE_PYTHON AND TARGET spectrad_cli)
  foreach(name slurm dask)
    add_test(NAME distributed-${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/distributed/test_${name}.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/distributed)
    set_tests_properties(distributed-${name} PROPERTIES LABELS distributed TIMEOUT 900
                         ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR};SPECTRAD_BIN=$<TARGET_FILE:spectrad_cli>")
  endforeach()
endif()
