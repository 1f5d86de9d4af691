add_executable(spectrad_cli
  spectrad/main.cpp
  spectrad/cli_common.cpp
  spectrad/cmd_color.cpp
  spectrad/cmd_diverge.cpp
  spectrad/cmd_radiometry.cpp
  spectrad/cmd_optics.cpp
  spectrad/cmd_brdf.cpp
  spectrad/cmd_shade.cpp
  spectrad/cmd_render.cpp
  spectrad/cmd_compare.cpp
  spectrad/cmd_bench.cpp
  spectrad/cmd_bench_render.cpp
  spectrad/cmd_stress.cpp)
set_target_properties(spectrad_cli PROPERTIES OUTPUT_NAME spectrad)
target_link_libraries(spectrad_cli PRIVATE spectrad::spectrad CLI11::CLI11 nlohmann_json::nlohmann_json spectrad::warnings)
install(TARGETS spectrad_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The project's OCIO config, written by the tool itself from the library's definitions.
set(_ocio_cfg ${CMAKE_CURRENT_BINARY_DIR}/ocio/config.ocio)
add_custom_command(OUTPUT ${_ocio_cfg}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/ocio
  COMMAND spectrad_cli color ocio-config -o ${_ocio_cfg} --force
  DEPENDS spectrad_cli COMMENT "Writing the built-in OCIO config" VERBATIM)
add_custom_target(spectrad_ocio_config ALL DEPENDS ${_ocio_cfg})
install(FILES ${_ocio_cfg} DESTINATION ${CMAKE_INSTALL_DATADIR}/spectrad/ocio)
