# ---- embedded CIE tables (generated from colord-data at build time) -------------
set(_colord_tables
  cmf/CIE1931-2deg-XYZ.cmf cmf/CIE1964-10deg-XYZ.cmf
  ref/CIE-TCS.sp ref/CIE-1986-daylight-SPD.cmf
  illuminant/CIE-A.sp illuminant/CIE-C.sp illuminant/CIE-D50.sp illuminant/CIE-D55.sp
  illuminant/CIE-D65.sp illuminant/CIE-E.sp
  illuminant/CIE-F1.sp illuminant/CIE-F2.sp illuminant/CIE-F3.sp illuminant/CIE-F4.sp
  illuminant/CIE-F5.sp illuminant/CIE-F6.sp illuminant/CIE-F7.sp illuminant/CIE-F8.sp
  illuminant/CIE-F9.sp illuminant/CIE-F10.sp illuminant/CIE-F11.sp illuminant/CIE-F12.sp)
set(_embed_sources "")
set(_embed_deps "")
foreach(t IN LISTS _colord_tables)
  string(REGEX REPLACE "\\.[a-z]+$" "" name "${t}")
  set(path "${SPECTRAD_COLORD_DIR}/${t}")
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "CIE table ${path} is missing: install colord-data (make deps) "
                        "or set SPECTRAD_COLORD_DIR")
  endif()
  list(APPEND _embed_sources "${name}=${path}")
  list(APPEND _embed_deps "${path}")
endforeach()
# The project's own tables from spectra/.
foreach(t glasses_sellmeier.csv metals_rakic1998.csv smits1999_basis.csv
         cie13.3_tcs.csv colorchecker_n_ohta1997.csv bispectral_postit_yellow.csv bispectral_postit_pink.csv cie15_fl.csv cie15_2018_illuminants.csv cie1931_2deg_1nm.csv
         cie1964_10deg_1nm.csv cie2015_2deg_1nm.csv cie2015_10deg_1nm.csv)
  string(REGEX REPLACE "\\.[a-z]+$" "" name "${t}")
  list(APPEND _embed_sources "spectrad/${name}=${PROJECT_SOURCE_DIR}/spectra/${t}")
  list(APPEND _embed_deps "${PROJECT_SOURCE_DIR}/spectra/${t}")
endforeach()
# The built-in default scene (scenes/default.json).
list(APPEND _embed_sources "spectrad/scene_default=${PROJECT_SOURCE_DIR}/scenes/default.json")
list(APPEND _embed_deps "${PROJECT_SOURCE_DIR}/scenes/default.json")
# The Cornell box of scenes/examples (spectrad bench's second scene).
list(APPEND _embed_sources "spectrad/scene_cornell_box=${PROJECT_SOURCE_DIR}/scenes/examples/cornell-box.json")
list(APPEND _embed_deps "${PROJECT_SOURCE_DIR}/scenes/examples/cornell-box.json")
set(_embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_tables.cpp)
add_custom_command(OUTPUT ${_embedded_cpp}
  COMMAND ${CMAKE_COMMAND} "-DOUT=${_embedded_cpp}" "-DSOURCES=${_embed_sources}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_tables.cmake
  DEPENDS ${_embed_deps} ${PROJECT_SOURCE_DIR}/cmake/embed_tables.cmake
  COMMENT "Embedding CIE tables from ${SPECTRAD_COLORD_DIR}" VERBATIM)

# The hot kernels' paths for wider vector units, picked at run time (numeric/simd.h): each
# file is the portable one's code compiled for its instruction set.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(_simd_avx2 spectrad/color/color_kernels_avx2.cpp spectrad/numeric/simd_probe_avx2.cpp
                 spectrad/optics/fresnel_kernels_avx2.cpp)
  set(_simd_avx512 spectrad/color/color_kernels_avx512.cpp spectrad/numeric/simd_probe_avx512.cpp
                   spectrad/optics/fresnel_kernels_avx512.cpp)
  set(_simd_sources ${_simd_avx2} ${_simd_avx512})
  set_source_files_properties(${_simd_avx2} PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(${_simd_avx512} PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512dq")
else()
  set(_simd_sources "")
endif()

set(_embree_sources "")
if(SPECTRAD_HAVE_EMBREE)  # geometry/detail/embree_bvh.h
  set(_embree_sources spectrad/geometry/embree_bvh.cpp)
endif()

# The library's code as objects: the static library below adds the embedded sigmoid tables;
# the table generator (tools/rgb2spec) links the same objects without them.
add_library(spectrad_objects OBJECT
  spectrad/error.cpp
  spectrad/vocabulary.cpp
  spectrad/numeric/quadrature.cpp
  spectrad/numeric/cubature.cpp
  spectrad/spectrum/wavelength_grid.cpp
  spectrad/spectrum/sampled.cpp
  spectrad/spectrum/param.cpp
  spectrad/spectrum/spectrum.cpp
  spectrad/spectrum/integrate.cpp
  spectrad/spectrum/analytic.cpp
  spectrad/spectrum/cgats.cpp
  spectrad/spectrum/csv.cpp
  spectrad/spectrum/bispectral.cpp
  spectrad/spectrum/catalog.cpp
  spectrad/color/observer.cpp
  spectrad/color/tristimulus.cpp
  spectrad/color/bispectral.cpp
  spectrad/color/astm_e2022.cpp
  spectrad/color/coordinates.cpp
  spectrad/color/delta_e.cpp
  spectrad/color/adaptation.cpp
  spectrad/color/cct.cpp
  spectrad/color/cri.cpp
  spectrad/color/color_space.cpp
  spectrad/color/ocio_pipeline.cpp
  spectrad/color/rgb_model.cpp
  spectrad/color/diverge.cpp
  spectrad/color/difference.cpp
  spectrad/color/upsample.cpp
  spectrad/color/sigmoid.cpp
  spectrad/texture/image.cpp
  spectrad/texture/footprint.cpp
  spectrad/texture/procedural.cpp
  spectrad/texture/texture.cpp
  spectrad/render/phong_shade.cpp
  spectrad/render/shade_mesh.cpp
  spectrad/render/raster.cpp
  spectrad/io/text.cpp
  spectrad/io/atomic_file.cpp
  spectrad/io/exr.cpp
  spectrad/radiometry/photometry.cpp
  spectrad/radiometry/blackbody.cpp
  spectrad/radiometry/solid_angle.cpp
  spectrad/radiometry/analytic_sources.cpp
  spectrad/radiometry/config_factors.cpp
  spectrad/radiometry/flux.cpp
  spectrad/optics/optics.cpp
  spectrad/optics/fresnel.cpp
  spectrad/optics/fresnel_kernels.cpp
  spectrad/optics/fresnel_kernels_portable.cpp
  spectrad/optics/dispersion.cpp
  spectrad/optics/metals.cpp
  spectrad/numeric/warp.cpp
  spectrad/brdf/brdf.cpp
  spectrad/brdf/lobed.cpp
  spectrad/brdf/lambert.cpp
  spectrad/brdf/oren_nayar.cpp
  spectrad/brdf/phong_classic.cpp
  spectrad/brdf/phong_normalized.cpp
  spectrad/brdf/blinn_phong.cpp
  spectrad/brdf/ward.cpp
  spectrad/brdf/mirror.cpp
  spectrad/brdf/dielectric.cpp
  spectrad/brdf/registry.cpp
  spectrad/brdf/fresnel.cpp
  spectrad/brdf/microfacet.cpp
  spectrad/brdf/merl.cpp
  spectrad/brdf/table.cpp
  spectrad/brdf/rgb_projected.cpp
  spectrad/numeric/sequences.cpp
  spectrad/integrate/albedo.cpp
  spectrad/integrate/sampled_estimators.cpp
  spectrad/integrate/nested_rule.cpp
  spectrad/integrate/incident_albedo.cpp
  spectrad/integrate/peak_rule.cpp
  spectrad/light/light.cpp
  spectrad/light/delta.cpp
  spectrad/light/infinite.cpp
  spectrad/light/shape_light.cpp
  spectrad/integrate/reflected.cpp
  spectrad/validate/brdf_check.cpp
  spectrad/numeric/statistics.cpp
  spectrad/io/numeric_csv.cpp
  spectrad/io/mesh.cpp
  spectrad/geometry/shape.cpp
  spectrad/geometry/bvh.cpp
  spectrad/scene/scene.cpp
  spectrad/scene/fluorescent.cpp
  spectrad/scene/pbrt_parser.cpp
  spectrad/scene/scene_json.cpp
  spectrad/scene/light_types.cpp
  spectrad/scene/lights/point.cpp
  spectrad/scene/lights/spot.cpp
  spectrad/scene/lights/directional.cpp
  spectrad/scene/lights/environment.cpp
  spectrad/scene/json_values.cpp
  spectrad/scene/textures.cpp
  spectrad/scene/mesh_json.cpp
  spectrad/scene/import/import.cpp
  spectrad/scene/import/pbrt_import.cpp
  spectrad/scene/import/pbrt_values.cpp
  spectrad/scene/import/mitsuba_import.cpp
  spectrad/scene/import/mitsuba_values.cpp
  spectrad/render/options.cpp
  spectrad/render/wavelengths.cpp
  spectrad/render/path.cpp
  spectrad/render/film.cpp
  spectrad/render/tools.cpp
  spectrad/render/renderer.cpp
  spectrad/render/plan.cpp
  spectrad/render/compare.cpp
  spectrad/render/adaptive.cpp
  spectrad/render/shard.cpp
  spectrad/render/preview.cpp
  spectrad/render/output.cpp
  spectrad/io/png.cpp
  spectrad/color/xyz_kernel.cpp
  spectrad/color/color_kernels.cpp
  spectrad/color/color_kernels_portable.cpp
  spectrad/color/batch.cpp
  spectrad/numeric/parallel.cpp
  spectrad/numeric/simd.cpp
  spectrad/numeric/simd_probe_portable.cpp
  spectrad/validate/bench_suite.cpp
  spectrad/validate/simd_bench.cpp
  spectrad/validate/stress.cpp
  spectrad/api/params.cpp
  spectrad/api/job.cpp
  spectrad/api/optics_jobs.cpp
  spectrad/api/photons_job.cpp
  spectrad/api/solid_angle_job.cpp
  spectrad/api/blackbody_job.cpp
  spectrad/api/vocabularies.cpp
  spectrad/api/color_jobs.cpp
  spectrad/api/brdf_model.cpp
  spectrad/api/brdf_jobs.cpp
  spectrad/api/flux_jobs.cpp
  spectrad/api/spectrum_jobs.cpp
  spectrad/api/diverge_image.cpp
  spectrad/api/render_request.cpp
  spectrad/api/render_job.cpp
  spectrad/api/render_report.cpp
  spectrad/api/part_file.cpp
  spectrad/api/shard_jobs.cpp
  spectrad/api/comparison_report.cpp
  spectrad/api/compare_job.cpp
  spectrad/api/convert_job.cpp
  spectrad/api/shade_job.cpp
  spectrad/api/shade_language.cpp
  spectrad/api/sweep.cpp
  ${_simd_sources}
  ${_embree_sources}
  ${_embedded_cpp})

# ---- the Jakob-Hanika sigmoid tables (color/sigmoid.h), fitted at build time ----------------
set(SPECTRAD_SIGMOID_TABLES_DIR "" CACHE PATH
    "Folder of sigmoid tables made by another build of this version (empty: fit them here); the sanitizer builds reuse the release build's")
set(_library_targets spectrad_objects spectrad)
if(NOT SPECTRAD_SIGMOID_TABLES_DIR)  # the generator, unless the tables come from another build
  add_executable(spectrad-rgb2spec ${PROJECT_SOURCE_DIR}/tools/rgb2spec/main.cpp
    ${PROJECT_SOURCE_DIR}/tools/rgb2spec/no_tables.cpp $<TARGET_OBJECTS:spectrad_objects>)
  list(APPEND _library_targets spectrad-rgb2spec)
endif()
set(_sigmoid_spaces lin_rec709 acescg lin_rec2020 lin_p3d65)
# A table depends on the code of the fit and the data it integrates, not on every object of the
# generator (which would refit all four after any edit of the library); the generator is built
# first by the target dependency below.
set(_sigmoid_inputs ${PROJECT_SOURCE_DIR}/tools/rgb2spec/main.cpp)
foreach(src color/sigmoid.cpp color/sigmoid.h color/rgb_model.cpp color/color_space.cpp color/observer.cpp
            color/coordinates.cpp spectrum/analytic.cpp spectrum/catalog.cpp spectrum/spectrum.cpp)
  list(APPEND _sigmoid_inputs ${CMAKE_CURRENT_SOURCE_DIR}/spectrad/${src})
endforeach()
list(APPEND _sigmoid_inputs ${_embed_deps})
set(_sigmoid_files "")
set(_sigmoid_defs "")
foreach(sp IN LISTS _sigmoid_spaces)
  string(TOUPPER "${sp}" SP)
  if(SPECTRAD_SIGMOID_TABLES_DIR)
    set(f "${SPECTRAD_SIGMOID_TABLES_DIR}/${sp}.sigmoid")
    if(NOT EXISTS "${f}")
      message(FATAL_ERROR "SPECTRAD_SIGMOID_TABLES_DIR: ${f} is missing (build the release tree first, or leave it empty)")
    endif()
  else()
    set(f "${CMAKE_CURRENT_BINARY_DIR}/sigmoid/${sp}.sigmoid")
    add_custom_command(OUTPUT ${f}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/sigmoid
      COMMAND spectrad-rgb2spec ${sp} ${f}
      DEPENDS ${_sigmoid_inputs} COMMENT "Fitting the sigmoid table of ${sp}" VERBATIM)
  endif()
  list(APPEND _sigmoid_files ${f})
  list(APPEND _sigmoid_defs "SPECTRAD_SIGMOID_${SP}=\"${f}\"")
endforeach()
add_custom_target(spectrad_sigmoid_tables DEPENDS ${_sigmoid_files})
if(TARGET spectrad-rgb2spec)
  add_dependencies(spectrad_sigmoid_tables spectrad-rgb2spec)
endif()
set_source_files_properties(spectrad/color/sigmoid_tables_builtin.cpp PROPERTIES
  OBJECT_DEPENDS "${_sigmoid_files}" COMPILE_DEFINITIONS "${_sigmoid_defs}")

add_library(spectrad STATIC $<TARGET_OBJECTS:spectrad_objects> spectrad/color/sigmoid_tables_builtin.cpp)
add_dependencies(spectrad spectrad_sigmoid_tables)
add_library(spectrad::spectrad ALIAS spectrad)
set_target_properties(spectrad PROPERTIES EXPORT_NAME spectrad POSITION_INDEPENDENT_CODE ON)
set_target_properties(spectrad_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(t IN LISTS _library_targets)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${t} PUBLIC cxx_std_20)
  if(SPECTRAD_NATIVE)
    target_compile_definitions(${t} PUBLIC EIGEN_MAX_STATIC_ALIGN_BYTES=16)
  endif()
  # nlohmann_json is public: the jobs' reports (api/job.h) are its ordered_json.
  target_link_libraries(${t} PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
    PRIVATE PkgConfig::OCIO PkgConfig::OPENEXR PkgConfig::PNG PkgConfig::OIIO PkgConfig::PUGIXML
            $<BUILD_INTERFACE:spectrad::warnings>)
  if(SPECTRAD_HAVE_EMBREE)
    target_link_libraries(${t} PRIVATE embree)
    target_compile_definitions(${t} PRIVATE SPECTRAD_HAVE_EMBREE)
  endif()
endforeach()
# Fuzzing (tests/fuzz): libFuzzer's coverage instrumentation for the sources the fuzz targets
# exercise, the readers and their parsing of values, so that fuzzing is guided there. The rest
# (the renderer's loops, which the sanitized tests run for minutes in the same build) is left
# uninstrumented: with everything instrumented the sanitized cli test took 1150 s, against 485 s
# without coverage (measured on this machine).
if(SPECTRAD_FUZZ)
  set(_fuzzed io/text.cpp io/numeric_csv.cpp io/mesh.cpp spectrum/cgats.cpp spectrum/csv.cpp spectrum/catalog.cpp spectrum/bispectral.cpp scene/pbrt_parser.cpp
      scene/scene_json.cpp scene/json_values.cpp scene/light_types.cpp scene/lights/point.cpp scene/lights/spot.cpp
      scene/lights/directional.cpp scene/lights/environment.cpp scene/textures.cpp scene/mesh_json.cpp scene/import/import.cpp scene/import/pbrt_import.cpp scene/import/pbrt_values.cpp scene/import/mitsuba_import.cpp scene/import/mitsuba_values.cpp render/shade_mesh.cpp
      color/sigmoid.cpp brdf/merl.cpp brdf/table.cpp texture/image.cpp texture/texture.cpp)
  list(TRANSFORM _fuzzed PREPEND spectrad/)
  set_source_files_properties(${_fuzzed} PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()

# The version (CHANGELOG.md's newest release; `spectrad --version`, spectrad.__version__).
set_source_files_properties(spectrad/api/job.cpp PROPERTIES COMPILE_DEFINITIONS "SPECTRAD_VERSION=\"${PROJECT_VERSION}\"")

install(TARGETS spectrad EXPORT spectradTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Public headers only: detail/ folders are internal.
install(DIRECTORY spectrad DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h" PATTERN "detail" EXCLUDE PATTERN "lights" EXCLUDE)
